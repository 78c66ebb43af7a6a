// What a front end asks for: a p2 solve, study, sweep or tune, a solve of the
// series-hybrid benchmark, a controller's fit or run, as typed fields with
// their defaults. The CLI
// binds its options to these fields, Python sets them from keyword arguments
// (the field's name is the keyword) and MATLAB/Octave from name-value pairs;
// app/p2_setup.cpp and app/shev_solve.cpp check them once, for every front
// end, and their errors name a field by its id, the name below ({soc_init}),
// which each front end words as it calls it (the CLI: --soc-init).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "host/backend.hpp"
#include "host/dp_grid.hpp"
#include "model/cycles/cycle.hpp"
#include "model/p2/p2_params.hpp"
#include "model/studies/p2_study.hpp"
#include "model/vehicles/vehicle.hpp"

namespace hevdp::app {

// The vehicle, mission, grids, constraints and backend of any p2 run.
struct P2Request {
  std::string vehicle;                  // a built-in's name or a JSON file; empty: the default built-in
  std::optional<Vehicle> vehicle_given;  // a vehicle object instead (Python); wins over `vehicle`
  std::vector<std::string> cycle;        // built-in cycle names or CSV files, driven back to back
  std::optional<std::vector<Cycle>> cycle_given;  // cycle objects instead (Python), back to back
  std::string mission;                   // a built-in mission; excludes `cycle`; empty: the paper's
  dp::UniformRange soc_grid{0.4, 0.001, 0.8};
  dp::UniformRange alpha_grid{0, 0.05, 2};
  double soc_init = 0.6;
  std::optional<double> soc_final_min;  // unset: charge-sustaining (soc_init)
  std::optional<double> soc_final_max;  // unset: top of the grid
  int initial_gear = 1;                 // 1-based
  std::optional<double> final_soc_penalty;  // g per unit soc outside the window; unset: a constraint
  bool brake_blending = true;
  bool clip_infeasible = false;
  std::optional<double> memory_limit_mib;  // unset: what is available
  bool stored_policy = false;
  // The cost-to-go, violation and policy of every stage as HDF5
  // (app/dp_export_files.hpp): study FILE_<strategy>, sweep FILE_point<i>; unset: none.
  std::optional<std::string> export_dp;
  dp::BackendChoice backend;  // fields backend, device, work_group_size, work_item_lanes, opencl_cache
};

struct SolveRequest {
  P2Request p2;
  Penalties penalties;  // fields gear_penalty, start_penalty, reserve_penalty (g)
  std::string name = "solve";
};

struct StudyRequest {
  P2Request p2;
  // Strategies b-d's factors (fields study_gear_penalty, ...); each unset one
  // is the factor stored for the vehicle.
  std::optional<double> study_gear_penalty, study_start_penalty, study_reserve_penalty;
  bool tune_penalties = false;  // tune b-d to their targets first
  StudyTargets targets;          // fields target_b, target_c, target_d
};

struct SweepRequest {
  P2Request p2;
  // Every combination is solved; an empty list is the single value 0.
  std::vector<double> gear_penalty, start_penalty, reserve_penalty;
};

struct TuneRequest {
  P2Request p2;
  std::vector<std::string> target;  // at least one (model/studies/p2_tuning.hpp's syntax)
};

// Causal controllers fitted on DP solutions (docs/controllers.md): the rules
// and ECMS factors of each strategy of the given result folders.
struct ControllerFitRequest {
  std::vector<std::string> from_dirs;  // solve or study result folders, pooled per strategy (at least one)
};

// A fitted controller simulated forward on a mission.
struct ControllerRunRequest {
  P2Request p2;
  std::string rules;           // rules.json of a fit
  std::string kind = "rules";  // rules, ecms (constant factor) or a-ecms (soc feedback)
  std::string strategy;        // empty: the first in the file
  std::optional<double> s0, kp;  // overrides of the fitted ECMS factor and A-ECMS gain
};

// The series-hybrid benchmark (docs/shev.md); each grid unset is the
// experiment's published one.
struct ShevSolveRequest {
  std::string experiment = "base";  // base, small-battery, two-state
  std::string shev_data;            // a folder laid out as ../shared/data/shev; empty: the built-in data
  // The cycle driven instead of the data's WLTP class 3 (P2Request's fields;
  // app/mission_cycles.hpp): all empty, the data's.
  std::vector<std::string> cycle;
  std::optional<std::vector<Cycle>> cycle_given;
  std::string mission;
  std::optional<dp::UniformRange> soc_grid, temperature_grid, u_grid;
  // The initial state, final soc window and environment in place of the
  // data's (scalars.json's problem.SOC_init, SOC_final_window and
  // Tinit_twoState_degC; Tenv_base_degC in the one-state experiments,
  // batt.envTemp_degC_twoState in two-state); unset: the data's. A window
  // edge left unset follows the ones given: the low edge is soc_init, the
  // high edge the low one plus the data's window width (DynaProg's 0.001).
  std::optional<double> soc_init, soc_final_min, soc_final_max;
  std::optional<double> temperature_init;     // two-state: the battery's at the start, degC
  std::optional<double> ambient_temperature;  // degC: the one-state battery's fixed one, two-state's heat exchange's
  bool battery_current_limits = false;
  bool published_ocv_quirk = false;
  std::optional<double> memory_limit_mib;
  std::optional<std::string> export_dp;
  dp::BackendChoice backend;
  std::string name = "solve";
};

}  // namespace hevdp::app
