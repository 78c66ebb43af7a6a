#include "model/controllers/p2_controller_sim.hpp"

#include <fmt/format.h>

#include <chrono>

#include "host/input_error.hpp"
#include "model/p2/p2_impossible_stages.hpp"

namespace hevdp {

void p2_prepare_stage_controls(const dp::Problem& problem, const std::vector<dp_real>& u, int stage, dp_real* inter) {
  const int nu = problem.controls.n_dims();
  const long long n = problem.controls.n_controls();
  for (long long i = 0; i < n; ++i)
    p2_prepare_control(problem.params.data(), problem.exo_at(stage), &u[static_cast<size_t>(i) * nu],
                       &inter[static_cast<size_t>(i) * P2_N_INTERMEDIATE]);
}

void p2_stage_choices(const dp::Problem& problem, const std::vector<dp_real>& u, int stage, const dp_real* x,
                      double soc_lo, double soc_hi, P2StageChoices& c) {
  std::vector<dp_real> inter(static_cast<size_t>(problem.controls.n_controls()) * P2_N_INTERMEDIATE);
  p2_prepare_stage_controls(problem, u, stage, inter.data());
  p2_stage_choices(problem, u, inter.data(), stage, x, soc_lo, soc_hi, c);
}

void p2_stage_choices(const dp::Problem& problem, const std::vector<dp_real>& u, const dp_real* stage_inter, int stage,
                      const dp_real* x, double soc_lo, double soc_hi, P2StageChoices& c) {
  const dp_real* p = problem.params.data();
  const dp_real* exo = problem.exo_at(stage);
  const int nu = problem.controls.n_dims();
  c.n_controls = static_cast<int>(problem.controls.n_controls());
  c.n_gears = problem.controls.dims()[P2_U_GEAR].values.size();
  c.alpha.assign(c.n_controls, 0);
  c.gear.assign(c.n_controls, 0);
  c.line_cost.assign(c.n_controls, INFINITY);
  c.soc_next.assign(c.n_controls, INFINITY);
  c.memory_g.assign(c.n_controls, 0);
  c.engine_on.assign(c.n_controls, 0);
  c.outside.assign(c.n_controls, INFINITY);
  dp_real sinter[P2_N_STATE_INTERMEDIATE];
  p2_prepare_state(p, x, sinter);
  for (int i = 0; i < c.n_controls; ++i) {
    const dp_real* ui = &u[static_cast<size_t>(i) * nu];
    const dp_real* inter = &stage_inter[static_cast<size_t>(i) * P2_N_INTERMEDIATE];
    c.alpha[i] = ui[P2_U_ALPHA];
    c.gear[i] = (int)ui[P2_U_GEAR];
    c.engine_on[i] = (int)inter[P2_INTER_ENGINE_ON];
    dp_real x_next[3] = {x[0], x[1], x[2]};
    // The transition of the DP itself (fuel + reserve penalty, next soc and
    // memory values), then the memory penalty as the DP adds it.
    const dp_real cost = p2_transition(p, exo, inter, sinter, x, ui, x_next);
    if (!(cost < INFINITY)) continue;
    c.line_cost[i] = cost;
    c.soc_next[i] = x_next[P2_X_SOC];
    c.memory_g[i] = p2_memory_penalty(p, x, x_next);
    const dp_real below = soc_lo - x_next[P2_X_SOC];
    const dp_real above = x_next[P2_X_SOC] - soc_hi;
    c.outside[i] = below > above ? below : above;
  }
}

int p2_best_control(const P2StageChoices& c, const std::function<double(int u)>& key) {
  int best = -1;
  double best_key = INFINITY, best_outside = INFINITY;
  bool best_admissible = false;
  for (int u = 0; u < c.n_controls; ++u) {
    if (!c.feasible(u)) continue;
    const bool adm = c.admissible(u);
    const double k = key(u);
    const double out = adm ? 0.0 : c.outside[u];
    bool better;
    if (best < 0) better = true;
    else if (adm != best_admissible) better = adm;
    else if (out != best_outside) better = out < best_outside;
    else better = k < best_key;  // strict: the lowest index keeps a tie
    if (better) {
      best = u;
      best_key = k;
      best_outside = out;
      best_admissible = adm;
    }
  }
  return best;
}

P2ControllerMission prepare_p2_controller_mission(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options) {
  P2ControllerMission m{vehicle, cycle, options, build_p2_problem(vehicle, cycle, options), {}, {}, {}};
  m.clipped = refuse_or_clip_impossible_stages(m.problem, P2Model(), cycle.name, options.clip_impossible_stages);
  m.flat_controls = m.problem.controls.flat_values();
  const size_t per_stage = static_cast<size_t>(m.problem.controls.n_controls()) * P2_N_INTERMEDIATE;
  m.control_intermediates.resize(per_stage * static_cast<size_t>(m.problem.n_stages));
  for (int k = 0; k < m.problem.n_stages; ++k)
    p2_prepare_stage_controls(m.problem, m.flat_controls, k, &m.control_intermediates[per_stage * k]);
  return m;
}

P2Run simulate_p2_controller(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                             const P2Controller& controller, const P2SimulationSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  P2Run run = simulate_p2_controller(prepare_p2_controller_mission(vehicle, cycle, options), controller, settings);
  run.summary.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

P2Run simulate_p2_controller(const P2ControllerMission& mission, const P2Controller& controller,
                             const P2SimulationSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const Vehicle& vehicle = mission.vehicle;
  const Cycle& cycle = mission.cycle;
  const P2Options& options = mission.options;
  const dp::Problem& problem = mission.problem;
  const ClippedStages& clipped = mission.clipped;
  const std::vector<dp_real>& flat_controls = mission.flat_controls;

  const double soc_lo = options.soc_grid.lo;
  const double soc_hi = options.soc_grid.values().back();
  const dp_real* p = problem.params.data();
  dp::ForwardResult f;
  f.n_dims = 3;
  f.states = p2_initial_state(options);
  P2StageChoices choices;
  for (int k = 0; k < problem.n_stages; ++k) {
    const dp_real x[3] = {f.states[3 * k], f.states[3 * k + 1], f.states[3 * k + 2]};
    p2_stage_choices(problem, flat_controls, mission.stage_intermediates(k), k, x, soc_lo, soc_hi, choices);
    P2ControllerInput in;
    in.stage = k;
    in.speed_mps = problem.exo_at(k)[P2_EXO_SPEED_MPS];
    in.accel_mps2 = problem.exo_at(k)[P2_EXO_ACCEL_MPS2];
    in.wheel_power_W = p2_tractive_force_N(p, in.speed_mps, in.accel_mps2) * in.speed_mps;
    in.soc = x[P2_X_SOC];
    in.previous_gear = (int)x[P2_X_PREV_GEAR];
    in.previous_engine_on = (int)x[P2_X_PREV_ENGINE_ON];
    int u = controller(in, choices);
    dp_real next[3] = {x[0], x[1], x[2]};
    double cost = INFINITY;
    if (u >= 0 && u < choices.n_controls && choices.feasible(u)) {
      next[P2_X_SOC] = choices.soc_next[u];
      next[P2_X_PREV_GEAR] = choices.gear[u];
      next[P2_X_PREV_ENGINE_ON] = choices.engine_on[u];
      cost = choices.line_cost[u] + choices.memory_g[u];
      if (choices.outside[u] > f.max_outside_grid) {
        f.max_outside_grid = choices.outside[u];
        if (choices.outside[u] > 0 && f.first_outside_stage < 0) f.first_outside_stage = k;
      }
    } else {
      // No feasible control at this soc: the run is infeasible from here; the
      // soc is held so that the description stays defined.
      if (u < 0 || u >= choices.n_controls) u = 0;
      if (f.feasible) {
        f.feasible = false;
        f.first_infeasible_stage = k;
      }
    }
    f.controls.push_back(u);
    f.stage_costs.push_back(cost);
    f.total_cost += cost;
    f.states.insert(f.states.end(), next, next + 3);
  }
  if (!(f.max_outside_grid > 0)) f.first_outside_stage = -1;
  P2Run run = describe_p2_run(vehicle, cycle, options, problem, f);
  run.summary.name = settings.name;
  run.summary.backend = settings.backend;
  run.summary.device = settings.device;
  run.summary.clipped_steps = clipped.count;
  run.summary.wheel_energy_missed_kJ = clipped.wheel_energy_missed_J / 1000.0;
  run.summary.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace hevdp
