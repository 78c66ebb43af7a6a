// The hevdp subcommands, one function each; cli/app.cpp parses the command
// line and dispatches. Exit codes: 0 success, 2 bad input, 1 anything else.
// The solving commands' results, as the files they write into --out, come
// from the *_files functions (also the Python module's); on ranks other than
// the root those return no files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/mission_options.hpp"
#include "model/p2_study.hpp"

namespace hevdp::cli {

int cmd_solve(const MissionOptions& options, const Penalties& penalties, const std::string& name, ProcessGroup& group);
ResultFiles solve_files(const MissionOptions& options, const Setup& setup, const Penalties& penalties,
                        const std::string& name, ProcessGroup& group);

// hevdp solve --model shev (cli/shev_solve_command.cpp): the series-hybrid
// benchmark's experiments; the grids unset are the published ones.
struct ShevRequest {
  std::string experiment = "base";
  std::string data_dir;  // empty: the built-in data
  bool soc_grid_given = false;  // MissionOptions::soc_grid holds it
  std::optional<std::string> temperature_grid, u_grid;
  bool current_limits = false;
  bool published_ocv_quirk = false;
};
int cmd_solve_shev(const MissionOptions& options, const ShevRequest& request, const std::string& name,
                   ProcessGroup& group);
ResultFiles shev_solve_files(const MissionOptions& options, const ShevRequest& request, const std::string& name,
                             ProcessGroup& group);

struct StudyRequest {
  StudyFactors factors;                  // those given on the command line; the others are the vehicle's
  struct Given {
    bool gear = false, start = false, reserve = false;
  } given;
  StudyTargets targets;
  bool tune = false;                     // tune b-d to their targets first
  std::optional<std::string> report_dir;  // unset: no report
  std::vector<std::string> sweep_dirs;   // sweep folders for the report's trade-off figure
};
int cmd_study(const MissionOptions& options, const StudyRequest& request, ProcessGroup& group);
ResultFiles study_files(const MissionOptions& options, const Setup& setup, const StudyRequest& request,
                        ProcessGroup& group);  // the report aside

int cmd_sweep(const MissionOptions& options, const std::vector<double>& gear_g, const std::vector<double>& start_g,
              const std::vector<double>& reserve_g, ProcessGroup& group);
ResultFiles sweep_files(const MissionOptions& options, const Setup& setup, const std::vector<double>& gear_g,
                        const std::vector<double>& start_g, const std::vector<double>& reserve_g, ProcessGroup& group);
int cmd_tune(const MissionOptions& options, const std::vector<std::string>& targets, ProcessGroup& group);
ResultFiles tune_files(const MissionOptions& options, const Setup& setup, const std::vector<std::string>& targets,
                       ProcessGroup& group);

// hevdp controller fit | run (cli/controller_command.cpp).
int cmd_controller_fit(const std::vector<std::string>& from_dirs, const std::string& out_dir, bool quiet);
struct ControllerRequest {
  std::string rules_file;
  std::string kind = "rules";  // rules, ecms, a-ecms
  std::string strategy;        // empty: the first in the file
  std::optional<double> s0, kp;  // overrides of the fitted ECMS factors
};
int cmd_controller_run(const MissionOptions& options, const ControllerRequest& request, ProcessGroup& group);
ResultFiles controller_files(const MissionOptions& options, const Setup& setup, const ControllerRequest& request);

int cmd_plot(const std::vector<std::string>& from_dirs, const std::string& out_dir);

int cmd_vehicle_list();
int cmd_vehicle_export(const std::string& vehicle, const std::string& out_dir);
// vehicle.json and maps/ (export_vehicle_maps_csv) in out_dir; `source` names the vehicle in messages.
void export_vehicle(const Vehicle& vehicle, const std::string& source, const std::string& out_dir);
int cmd_devices();
int cmd_cycle_info(const MissionOptions& options);
int cmd_cycle_list();

}  // namespace hevdp::cli
