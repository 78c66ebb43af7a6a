// The hevdp subcommands, one function each; cli/app.cpp parses the command
// line and dispatches. Exit codes: 0 success, 2 bad input, 1 anything else.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/mission_options.hpp"
#include "model/p2_study.hpp"

namespace hevdp::cli {

int cmd_solve(const MissionOptions& options, const Penalties& penalties, const std::string& name, ProcessGroup& group);

struct StudyRequest {
  StudyFactors factors;
  StudyTargets targets;
  bool tune = false;                     // tune b-d to their targets first
  std::optional<std::string> report_dir;  // unset: no report
  std::vector<std::string> sweep_dirs;   // sweep folders for the report's trade-off figure
};
int cmd_study(const MissionOptions& options, const StudyRequest& request, ProcessGroup& group);

int cmd_sweep(const MissionOptions& options, const std::vector<double>& gear_g, const std::vector<double>& start_g,
              const std::vector<double>& reserve_g, ProcessGroup& group);
int cmd_tune(const MissionOptions& options, const std::vector<std::string>& targets, ProcessGroup& group);

int cmd_plot(const std::vector<std::string>& from_dirs, const std::string& out_dir);

int cmd_vehicle_export(const std::string& vehicle_file, const std::string& out_dir);
int cmd_devices();
int cmd_cycle_info(const std::vector<std::string>& files);

}  // namespace hevdp::cli
