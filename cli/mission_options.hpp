// What every solving command (solve, study, sweep, tune) shares: the options
// that name a vehicle, a mission, grids and a backend, and one solve with a
// progress bar and the checks a user should hear about.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/output_dir.hpp"
#include "cli/process_group.hpp"
#include "model/p2_solve.hpp"

namespace hevdp::cli {

struct MissionOptions {
  std::string vehicle_file;
  std::vector<std::string> cycle_files;
  std::string soc_grid = "0.4:0.001:0.8";
  std::string alpha_grid = "0:0.05:2";
  double soc_init = 0.6;
  std::optional<double> soc_final_min;  // unset: charge-sustaining (soc_init)
  std::optional<double> soc_final_max;  // unset: top of the grid
  int initial_gear = 1;
  std::optional<double> memory_limit_mib;  // unset: what is available
  bool stored_policy = false;
  dp::BackendChoice backend;
  bool quiet = false;
  std::string out;
};

void add_mission_options(CLI::App* command, MissionOptions& options);

// The mission alone (also used by `hevdp cycle`): the cycles back to back, or the NEDC.
Cycle load_mission(const MissionOptions& options);

// Vehicle, mission and options, loaded and checked.
struct Setup {
  Vehicle vehicle;
  Cycle cycle;
  P2Options options;
};
Setup load_setup(const MissionOptions& options, const ProcessGroup& group);

// A solver for the setup; notices print on the root, warnings on every rank.
SolveSettings solve_settings(const MissionOptions& options, const ProcessGroup& group);

// One solve with a progress bar (root only); throws when no strategy is
// feasible, warns when the final soc misses its window.
P2Run run_one(P2Solver& solver, const Penalties& penalties, const MissionOptions& options, const ProcessGroup& group,
              const std::string& name);

// The result folder, with the vehicle.json it was solved for, so that it can be
// re-run and plotted (engine map) on its own.
OutputDir result_folder(const MissionOptions& options, const Setup& setup);

}  // namespace hevdp::cli
