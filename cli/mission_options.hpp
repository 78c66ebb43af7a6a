// What every solving command (solve, study, sweep, tune) shares: the options
// that name a vehicle, a mission, grids and a backend, and one solve with a
// progress bar and the checks a user should hear about.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/output_dir.hpp"
#include "cli/process_group.hpp"
#include "model/p2_solve.hpp"

namespace hevdp::cli {

struct MissionOptions {
  std::string vehicle;               // a built-in's name or a JSON file; empty: the default built-in
  std::vector<std::string> cycles;  // built-in cycle names or CSV files, driven back to back
  std::string mission;              // a built-in mission; excludes `cycles`
  std::string soc_grid = "0.4:0.001:0.8";
  std::string alpha_grid = "0:0.05:2";
  double soc_init = 0.6;
  std::optional<double> soc_final_min;  // unset: charge-sustaining (soc_init)
  std::optional<double> soc_final_max;  // unset: top of the grid
  int initial_gear = 1;
  std::optional<double> final_soc_penalty_g;
  bool brake_blending = true;
  bool clip_infeasible = false;
  std::optional<double> memory_limit_mib;  // unset: what is available
  bool stored_policy = false;
  // The cost-to-go, violation and policy of every stage as HDF5 (cli/dp_export_files.hpp); unset: none.
  std::optional<std::string> export_dp;
  dp::BackendChoice backend;
  bool quiet = false;
  std::string out;
  // Not an option: told of every solve's start (0 stages done) and finished
  // backward stages (the Python module's progress callback). It may throw to
  // stop the run, but only where omp_in_parallel() is false.
  std::function<void(const std::string& solve, int stages_done, int stages_total)> progress;
  // Not an option: once set, every solve of the run throws dp::Stopped within a
  // stage or so (the Python module's Ctrl-C); null: never.
  const dp::StopFlag* stop = nullptr;
};

void add_mission_options(CLI::App* command, MissionOptions& options);
// A grid option's range LO:STEP:HI; its errors are about the field id (soc_grid).
dp::UniformRange grid_option(const std::string& text, const std::string& field);
// --vehicle NAME|FILE alone (also used by `hevdp vehicle export`).
void add_vehicle_option(CLI::App* command, std::string& vehicle);

// The --cycle and --mission options alone (`hevdp cycle` has no others).
void add_cycle_options(CLI::App* command, MissionOptions& options);
// The vehicle of --vehicle: a built-in's name or a file, or the default built-in.
Vehicle load_vehicle(const MissionOptions& options);
// The mission alone (also used by `hevdp cycle`): the --cycle cycles back to
// back, the --mission, or by default the paper's mission (kPaperMission).
Cycle load_mission(const MissionOptions& options);
// Cycles driven back to back, named by their names joined with '+'.
Cycle join_mission(const std::vector<Cycle>& parts);

// Vehicle, mission and options, loaded and checked.
struct Setup {
  Vehicle vehicle;
  Cycle cycle;
  P2Options options;
};
Setup load_setup(const MissionOptions& options, const ProcessGroup& group);
// The same from a vehicle and a mission already loaded (the options' files unused).
Setup make_setup(const MissionOptions& options, Vehicle vehicle, Cycle mission, const ProcessGroup& group);

// A solver for the setup; notices print on the root, warnings on every rank.
SolveSettings solve_settings(const MissionOptions& options, const ProcessGroup& group);

// One solve with a progress bar (root only); throws when no strategy is
// feasible, warns when the final soc misses its window.
// `sink` sees the solution before it is released (the --export-dp file).
P2Run run_one(P2Solver& solver, const Penalties& penalties, const MissionOptions& options, const ProcessGroup& group,
              const std::string& name, const SolutionSink& sink = {});

// A result folder's first file, the vehicle.json it was solved for, so that it
// can be re-run and plotted (engine map) on its own.
ResultFiles result_files(const Setup& setup);

}  // namespace hevdp::cli
