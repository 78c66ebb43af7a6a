#include "model/p2/p2_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "host/input_error.hpp"
#include "model/p2/p2_physics.h"

namespace hevdp {

std::vector<dp_real> p2_stage_inputs(const Cycle& cycle) {
  std::vector<dp_real> exo(static_cast<size_t>(cycle.n_intervals()) * P2_N_EXO);
  for (int k = 0; k < cycle.n_intervals(); ++k) {
    const double v0 = cycle.speed_mps[k];
    const double v1 = cycle.speed_mps[k + 1];
    exo[k * P2_N_EXO + P2_EXO_SPEED_MPS] = (v0 + v1) / 2.0;
    exo[k * P2_N_EXO + P2_EXO_ACCEL_MPS2] = (v1 - v0) / cycle.dt_s;
  }
  return exo;
}

namespace {

void check_options(const Vehicle& vehicle, const P2Options& o) {
  const double soc_hi = o.soc_grid.values().back();
  if (o.soc_grid.lo < 0 || soc_hi > 1)
    throw InputError(about_field("soc_grid"),
                     fmt::format("{{soc_grid}} {}: soc must lie within [0, 1]", o.soc_grid.to_string()));
  if (o.alpha_grid.lo != 0)
    throw InputError(about_field("alpha_grid"),
                     fmt::format("{{alpha_grid}} {}: LO must be 0 (pure electric, and the only split while braking)",
                                 o.alpha_grid.to_string()));
  if (!(o.soc_init >= o.soc_grid.lo && o.soc_init <= soc_hi))
    throw InputError({{"soc_init", "soc_grid"}, {}, 0},
                     fmt::format("{{soc_init}} {} lies outside {{soc_grid}} {}", o.soc_init, o.soc_grid.to_string()));
  if (!(o.final_soc_min() <= o.final_soc_max()))
    throw InputError(fmt::format("final soc window [{}, {}] is empty", o.final_soc_min(), o.final_soc_max()));
  // As a constraint the window is a level set on the nodes (build_p2_problem):
  // without a node inside, every final state violates it.
  if (!o.final_soc_penalty_g && !o.soc_grid.has_node_in(o.final_soc_min(), o.final_soc_max()))
    throw InputError({{"soc_grid", "soc_final_min", "soc_final_max"}, {}, 0},
                     fmt::format("the final soc window [{}, {}] holds no node of {{soc_grid}} {}: the DP meets the "
                                 "window at the grid's nodes only; make {{soc_grid}} finer or widen the window "
                                 "({{soc_final_min}}, {{soc_final_max}})",
                                 o.final_soc_min(), o.final_soc_max(), o.soc_grid.to_string()));
  if (o.initial_gear < 0 || o.initial_gear >= vehicle.n_gears())
    throw InputError(fmt::format("initial gear {} outside 1..{}", o.initial_gear + 1, vehicle.n_gears()));
}

}  // namespace

dp::Problem build_p2_problem(const Vehicle& vehicle, const Cycle& cycle, const P2Options& o) {
  check_options(vehicle, o);
  dp::Problem p;
  p.states.add_continuous("soc", o.soc_grid);
  p.states.add_discrete("previous_gear", vehicle.n_gears(), /*memory=*/true);
  p.states.add_discrete("previous_engine_on", 2, /*memory=*/true);
  p.controls.add("alpha", o.alpha_grid.values());
  std::vector<double> gears(vehicle.n_gears());
  for (int g = 0; g < vehicle.n_gears(); ++g) gears[g] = g;
  p.controls.add("gear", gears);
  p.n_stages = cycle.n_intervals();
  p.n_exo = P2_N_EXO;
  p.exo = p2_stage_inputs(cycle);
  p.params = pack_p2_params(vehicle, o.penalties, cycle.dt_s, o.brake_blending);

  // Final-state window on soc; a node counts as inside when within a
  // billionth of a step, so a window edge on a node is not lost to rounding.
  // As a constraint: its signed distance in soc, the level-set function
  // (<= 0 inside), zero terminal cost. As a penalty: the distance outside
  // times the factor, no terminal constraint.
  const dp_state_grid g = p.states.to_shared();
  const double tol = o.soc_grid.node_tolerance();
  const double final_min = o.final_soc_min() - tol;
  const double final_max = o.final_soc_max() + tol;
  if (o.final_soc_penalty_g && !(*o.final_soc_penalty_g > 0 && std::isfinite(*o.final_soc_penalty_g)))
    throw InputError(about_field("final_soc_penalty"),
                     fmt::format("{{final_soc_penalty}} {}: must be finite and > 0", *o.final_soc_penalty_g));
  p.terminal_cost.resize(static_cast<size_t>(g.n_states));
  p.terminal_violation.resize(static_cast<size_t>(g.n_states));
  for (int s = 0; s < g.n_states; ++s) {
    const double soc = dp_state_value(&g, P2_X_SOC, dp_state_index(&g, s, P2_X_SOC));
    const double distance = std::max(final_min - soc, soc - final_max);
    p.terminal_cost[s] = o.final_soc_penalty_g ? *o.final_soc_penalty_g * std::max(distance, 0.0) : 0.0;
    p.terminal_violation[s] = o.final_soc_penalty_g ? 0.0 : distance;
  }
  p.check();
  return p;
}

std::vector<dp_real> p2_initial_state(const P2Options& o) {
  return {o.soc_init, static_cast<dp_real>(o.initial_gear), o.initial_engine_on ? 1.0 : 0.0};
}

}  // namespace hevdp
