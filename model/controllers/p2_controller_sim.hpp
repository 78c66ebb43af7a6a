// Forward simulation of a causal controller on the p2 model: the controller
// picks one of the DP's controls (alpha grid x gears) each second from what
// it knows then (the stage's speed and acceleration, soc, previous gear and
// engine state), and the step is evaluated through the shared physics header
// exactly as the DP's forward pass evaluates it. The result is described by
// describe_p2_run, so it has the trajectory.csv and summary.json of a solve.
#pragma once

#include <functional>
#include <string>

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

// Throws InputError when some stage cannot be driven at any soc, unless
// options.clip_impossible_stages (as a solve does).
P2Run simulate_p2_controller(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                             const P2Controller& controller, const P2SimulationSettings& settings);

// The stage's choices at a state, through the shared header (p2_prepare_control,
// p2_prepare_state, p2_line_cost, p2_line_next, p2_line_memory, p2_memory_penalty);
// flat_controls is problem.controls.flat_values(), made once per run.
void p2_stage_choices(const dp::Problem& problem, const std::vector<dp_real>& flat_controls, int stage,
                      const dp_real* x, double soc_lo, double soc_hi, P2StageChoices& out);

// Of the admissible controls, the one minimizing key(u); ties to the lowest
// index. Without an admissible one, the feasible one least outside the soc
// window (ties by key, then index); -1 when none is feasible.
int p2_best_control(const P2StageChoices& c, const std::function<double(int u)>& key);

}  // namespace hevdp
