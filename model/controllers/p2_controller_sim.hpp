// Forward simulation of a causal controller on the p2 model: the controller
// picks one of the DP's controls (alpha grid x gears) each second from what
// it knows then (the stage's speed and acceleration, soc, previous gear and
// engine state), and the step is evaluated through the shared physics header
// exactly as the DP's forward pass evaluates it. The result is described by
// describe_p2_run, so it has the trajectory.csv and summary.json of a solve.
#pragma once

#include <functional>
#include <string>

#include "model/p2/p2_impossible_stages.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/p2/p2_results.hpp"

namespace hevdp {

// The controls of one stage, evaluated at the controller's state: what an
// instantaneous controller weighs. Index = flat control index of
// problem.controls (alpha-major, gear-minor).
struct P2StageChoices {
  int n_controls = 0;
  int n_gears = 0;
  std::vector<dp_real> alpha;        // per control
  std::vector<int> gear;             // per control, 0-based
  std::vector<dp_real> line_cost;    // fuel + reserve penalty (g), INFINITY when infeasible
  std::vector<dp_real> soc_next;     // INFINITY when infeasible
  std::vector<dp_real> memory_g;     // gear shift and engine start penalties from the previous state
  std::vector<int> engine_on;
  // Distance of soc_next outside [soc_lo, soc_hi] (<= 0 inside): the
  // battery's window, which a controller must not leave.
  std::vector<dp_real> outside;
  bool feasible(int u) const { return line_cost[u] < INFINITY && soc_next[u] < INFINITY; }
  bool admissible(int u) const { return feasible(u) && outside[u] <= 0; }
};

// What a controller sees at step k.
struct P2ControllerInput {
  int stage = 0;
  double speed_mps = 0, accel_mps2 = 0;
  double wheel_power_W = 0;  // tractive force x speed, from the shared header
  double soc = 0;
  int previous_gear = 0;  // 0-based
  int previous_engine_on = 0;
};

// Returns a flat control index.
using P2Controller = std::function<int(const P2ControllerInput& in, const P2StageChoices& choices)>;

struct P2SimulationSettings {
  std::string name;     // the summary's name
  std::string backend;  // recorded as the summary's backend, e.g. "controller"
  std::string device;   // recorded as the summary's device, e.g. the controller kind
};

// A mission made ready for controller runs: its problem built and its
// impossible stages refused or clipped once (that check took a third of a
// calibration's many runs on the same missions). Read-only afterwards, so
// runs on it may go side by side.
struct P2ControllerMission {
  const Vehicle& vehicle;
  Cycle cycle;
  P2Options options;
  dp::Problem problem;
  ClippedStages clipped;
  std::vector<dp_real> flat_controls;  // problem.controls.flat_values()
  // p2_prepare_control of every (stage, control): it depends on neither the
  // state nor the penalties, and was most of every run's time.
  std::vector<dp_real> control_intermediates;  // n_stages x n_controls x P2_N_INTERMEDIATE
  const dp_real* stage_intermediates(int stage) const {
    return &control_intermediates[static_cast<size_t>(stage) * problem.controls.n_controls() * P2_N_INTERMEDIATE];
  }
};
// Throws InputError when some stage cannot be driven at any soc, unless
// options.clip_impossible_stages (as a solve does). The mission keeps a
// reference to the vehicle.
P2ControllerMission prepare_p2_controller_mission(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options);

P2Run simulate_p2_controller(const P2ControllerMission& mission, const P2Controller& controller,
                             const P2SimulationSettings& settings);
// prepare_p2_controller_mission, then one run.
P2Run simulate_p2_controller(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                             const P2Controller& controller, const P2SimulationSettings& settings);

// The stage's choices at a state, through the shared header (p2_prepare_control,
// p2_prepare_state, p2_line_cost, p2_line_next, p2_line_memory, p2_memory_penalty);
// flat_controls is problem.controls.flat_values(), made once per run.
void p2_stage_choices(const dp::Problem& problem, const std::vector<dp_real>& flat_controls, int stage,
                      const dp_real* x, double soc_lo, double soc_hi, P2StageChoices& out);
// The same from the stage's p2_prepare_control intermediates, made once
// (P2_N_INTERMEDIATE per control, p2_prepare_stage_controls).
void p2_stage_choices(const dp::Problem& problem, const std::vector<dp_real>& flat_controls,
                      const dp_real* stage_intermediates, int stage, const dp_real* x, double soc_lo, double soc_hi,
                      P2StageChoices& out);
void p2_prepare_stage_controls(const dp::Problem& problem, const std::vector<dp_real>& flat_controls, int stage,
                               dp_real* intermediates);

// Of the admissible controls, the one minimizing key(u); ties to the lowest
// index. Without an admissible one, the feasible one least outside the soc
// window (ties by key, then index); -1 when none is feasible.
int p2_best_control(const P2StageChoices& c, const std::function<double(int u)>& key);

}  // namespace hevdp
