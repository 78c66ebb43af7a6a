#include "model/shev/shev_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "host/input_error.hpp"
#include "model/shev/shev_driveline.hpp"
#include "model/shev/shev_physics.h"

namespace hevdp::shev {

Experiment parse_experiment(const std::string& name, const std::string& field) {
  if (name == "base") return Experiment::base;
  if (name == "small-battery") return Experiment::small_battery;
  if (name == "two-state") return Experiment::two_state;
  throw InputError(about_field(field), fmt::format("{{{}}} '{}': expected base, small-battery or two-state", field, name));
}

std::string experiment_name(Experiment e) {
  switch (e) {
    case Experiment::small_battery: return "small-battery";
    case Experiment::two_state: return "two-state";
    default: return "base";
  }
}

bool has_temperature_state(const ShevOptions& o) { return o.experiment == Experiment::two_state; }

namespace {

dp::StateGrid state_grid(const ShevOptions& o) {
  dp::StateGrid g;
  g.add_continuous("soc", o.soc_grid);
  // A step past the temperature grid's edges (the 20 C ceiling) counts in
  // the level-set value as a step past the soc grid's (docs/shev.md,
  // "The temperature ceiling").
  if (has_temperature_state(o))
    g.add_continuous("battery_temperature_C", o.temperature_grid, o.soc_grid.step / o.temperature_grid.step);
  return g;
}

}  // namespace

void check_shev_options(const ShevData& d, const ShevOptions& o) {
  const double soc_hi = o.soc_grid.values().back();
  if (o.soc_grid.lo < 0 || soc_hi > 1)
    throw InputError(about_field("soc_grid"), fmt::format("{{soc_grid}} {}: soc must lie within [0, 1]", o.soc_grid.to_string()));
  // The initial state and the final window are the data's, or the
  // request's fields in their place (app/shev_solve.cpp): either can move.
  if (!(d.soc_init >= o.soc_grid.lo && d.soc_init <= soc_hi))
    throw InputError({{"soc_init", "soc_grid"}, {}, 0},
                     fmt::format("{{soc_init}} {} lies outside {{soc_grid}} {}", d.soc_init, o.soc_grid.to_string()));
  if (!o.soc_grid.has_node_in(d.soc_final_window[0], d.soc_final_window[1]))
    throw InputError({{"soc_final_min", "soc_final_max", "soc_grid"}, {}, 0},
                     fmt::format("the final soc window [{}, {}] holds no node of {{soc_grid}} {}: the DP meets the "
                                 "window at the grid's nodes only; widen the window ({{soc_final_min}}, "
                                 "{{soc_final_max}}) or make {{soc_grid}} finer",
                                 d.soc_final_window[0], d.soc_final_window[1], o.soc_grid.to_string()));
  const std::vector<double> u = o.u_grid.values();
  if (o.u_grid.lo < 0 || u.back() > 1 + 1e-12)
    throw InputError(about_field("u_grid"), fmt::format("{{u_grid}} {}: u must lie within [0, 1]", o.u_grid.to_string()));
  // The data's polynomials where the problem evaluates them (shev_physics.h's
  // arithmetic): a fuel rate that is negative or overflows, or a resistance
  // that is not positive, would solve to garbage.
  const std::vector<dp_real> p = pack_shev_params(d, o);
  for (const double x : u) {
    const double rate = shev_fuel_rate_g_per_s(p.data(), x);
    if (!(rate >= 0 && rate <= 1e12))
      throw InputError(about_field("u_grid"),
                       fmt::format("{}: field 'gen.fuelCoefs_u2_u1_u0_g_per_s': the fuel rate at u = {:g} of {{u_grid}} "
                                   "is {:g} g/s; it must lie in [0, 1e12] g/s",
                                   d.source, x, rate));
  }
  const std::vector<double> temperatures =
      has_temperature_state(o) ? o.temperature_grid.values() : std::vector<double>{d.temperature_base_C};
  for (const double t : temperatures) {
    const double r = shev_resistance_ohm(p.data(), t);
    if (!(r > 0 && r < 1e6))
      throw InputError(has_temperature_state(o) ? about_field("temperature_grid") : InputError::About{},
                       fmt::format("{}: field 'batt.eqRes_T_poly_coefs_T2_T1_T0': the resistance at {:g} C is {:g} "
                                   "ohm; it must be positive (and below 1e6 ohm) at every temperature solved{}",
                                   d.source, t, r, has_temperature_state(o) ? " ({temperature_grid})" : ""));
  }
  if (has_temperature_state(o)) {
    const double t_hi = o.temperature_grid.values().back();
    const double t0 = d.temperature_init_two_state_C;
    if (!(t0 >= o.temperature_grid.lo && t0 <= t_hi))
      throw InputError({{"temperature_init", "temperature_grid"}, {}, 0},
                       fmt::format("{{temperature_init}} {} C lies outside {{temperature_grid}} {}", t0,
                                   o.temperature_grid.to_string()));
  }
}

dp::ProblemShape shev_problem_shape(const ShevData& d, const ShevOptions& o) {
  dp::ProblemShape s;
  s.state_grid = state_grid(o);
  s.control_sizes = {o.u_grid.count()};
  s.n_stages = static_cast<int>(d.cycle_time_s.size()) - 1;
  s.n_exo = SHEV_N_EXO;
  s.n_params = SHEV_OCV_TABLE + 2 * d.ocv_soc.size();
  s.result_bytes_per_stage = 12 * sizeof(double) + 512;  // a ShevStep and its trajectory.csv row
  return s;
}

std::vector<dp_real> pack_shev_params(const ShevData& d, const ShevOptions& o) {
  const double dt_s = 1.0;  // the data's cycle: validate_shev_data
  const double capacity_Ah = o.experiment == Experiment::small_battery ? d.capacity_small_battery_Ah : d.capacity_Ah;
  std::vector<dp_real> p(SHEV_OCV_TABLE + 2 * d.ocv_soc.size());
  p[SHEV_DT_S] = dt_s;
  p[SHEV_GEN_POWER_MAX_W] = d.gen_power_max_W;
  p[SHEV_FUEL_C2_G_PER_S] = d.fuel_coefs_g_per_s[0];
  p[SHEV_FUEL_C1_G_PER_S] = d.fuel_coefs_g_per_s[1];
  p[SHEV_FUEL_C0_G_PER_S] = d.fuel_coefs_g_per_s[2];
  p[SHEV_SOC_PER_AMPERE_STEP] = dt_s / (3600.0 * capacity_Ah);
  p[SHEV_R_REF_OHM] = d.resistance_ref_ohm;
  p[SHEV_R_A2] = d.resistance_poly[0];
  p[SHEV_R_A1] = d.resistance_poly[1];
  p[SHEV_R_A0] = d.resistance_poly[2];
  p[SHEV_HEAT_TRANSFER_W_PER_K] = d.heat_transfer_W_per_K;
  p[SHEV_STEP_PER_HEAT_CAPACITY] = dt_s / d.heat_capacity_J_per_K;
  p[SHEV_AMBIENT_C] = d.ambient_C;
  p[SHEV_TEMPERATURE_STATE] = has_temperature_state(o) ? 1.0 : 0.0;
  p[SHEV_FIXED_TEMPERATURE_C] = d.temperature_base_C;
  p[SHEV_CURRENT_MAX_A] = o.current_limits ? d.current_limit_A : INFINITY;
  p[SHEV_OCV_AT_FIXED_SOC] = o.published_ocv_quirk && !has_temperature_state(o) ? 1.0 : 0.0;
  p[SHEV_OCV_FIXED_SOC] = o.soc_grid.lo;
  p[SHEV_OCV_N] = static_cast<double>(d.ocv_soc.size());
  std::copy(d.ocv_soc.begin(), d.ocv_soc.end(), p.begin() + SHEV_OCV_TABLE);
  std::copy(d.ocv_V.begin(), d.ocv_V.end(), p.begin() + SHEV_OCV_TABLE + static_cast<std::ptrdiff_t>(d.ocv_soc.size()));
  return p;
}

dp::Problem build_shev_problem(const ShevData& d, const ShevOptions& o) {
  check_shev_options(d, o);
  dp::Problem p;
  p.states = state_grid(o);
  p.controls.add("u", o.u_grid.values());
  const std::vector<double> motor_W = motor_power_profile_W(d);
  for (std::size_t k = 0; k < motor_W.size(); ++k)
    if (!std::isfinite(motor_W[k]))
      throw InputError(fmt::format("{}: the e-machine's electric power at t = {} s is {}: the vehicle's scalars, "
                                   "the speed {:g} m/s and the acceleration {:g} m/s2 overflow it",
                                   d.source, k, motor_W[k], d.cycle_speed_mps[k], d.cycle_accel_mps2[k]));
  p.n_stages = static_cast<int>(motor_W.size()) - 1;
  p.n_exo = SHEV_N_EXO;
  p.exo.assign(motor_W.begin(), motor_W.end() - 1);  // stage k: its left node (DynaProg)
  p.params = pack_shev_params(d, o);
  // The final soc window as the level-set function: its signed distance in
  // soc (<= 0 inside); a window edge within a billionth of a step of a node
  // keeps that node.
  const dp_state_grid g = p.states.to_shared();
  const double tol = o.soc_grid.node_tolerance();
  const double lo = d.soc_final_window[0] - tol, hi = d.soc_final_window[1] + tol;
  p.terminal_cost.assign(static_cast<std::size_t>(g.n_states), 0.0);
  p.terminal_violation.resize(static_cast<std::size_t>(g.n_states));
  for (int s = 0; s < g.n_states; ++s) {
    const double soc = dp_state_value(&g, SHEV_X_SOC, dp_state_index(&g, s, SHEV_X_SOC));
    p.terminal_violation[s] = std::max(lo - soc, soc - hi);
  }
  p.check();
  return p;
}

std::vector<dp_real> shev_initial_state(const ShevData& d, const ShevOptions& o) {
  if (has_temperature_state(o)) return {d.soc_init, d.temperature_init_two_state_C};
  return {d.soc_init};
}

}  // namespace hevdp::shev
