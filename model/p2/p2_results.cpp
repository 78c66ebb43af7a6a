#include "model/p2/p2_results.hpp"

#include "model/p2/p2_params.hpp"
#include "model/p2/p2_physics.h"

namespace hevdp {

std::optional<double> relative_fuel_increase(double fuel_g, double reference_fuel_g) {
  if (!(reference_fuel_g > 0)) return std::nullopt;
  return fuel_g / reference_fuel_g - 1.0;
}

const char* p2_mode_name(int mode) {
  switch (mode) {
    case P2_MODE_PURE_ELECTRIC: return "pure_electric";
    case P2_MODE_POWER_SPLIT: return "power_split";
    case P2_MODE_PURE_THERMAL: return "pure_thermal";
    case P2_MODE_BATTERY_CHARGING: return "battery_charging";
    case P2_MODE_BRAKING: return "braking";
    case P2_MODE_STANDSTILL: return "standstill";
  }
  return "unknown";
}

P2Run describe_p2_run(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const dp::Problem& problem,
                      const dp::ForwardResult& fwd) {
  const dp_real* p = problem.params.data();
  const std::vector<dp_real> u = problem.controls.flat_values();
  const int nu = problem.controls.n_dims();
  P2Run run;
  P2Summary& s = run.summary;
  s.penalties = options.penalties;
  s.cycle_name = cycle.name;
  s.distance_km = cycle.distance_m() / 1000.0;
  s.duration_s = cycle.duration_s();
  s.soc_initial = fwd.state_at(0)[P2_X_SOC];
  s.soc_final = fwd.state_at(problem.n_stages)[P2_X_SOC];
  const double tol = options.soc_grid.node_tolerance();
  s.soc_final_in_window = s.soc_final >= options.final_soc_min() - tol && s.soc_final <= options.final_soc_max() + tol;
  s.brake_blending = options.brake_blending;
  s.final_soc_penalty_g = options.final_soc_penalty_g;
  s.soc_grid = options.soc_grid;
  s.alpha_grid = options.alpha_grid;
  s.total_cost_g = fwd.total_cost;
  s.feasible = fwd.feasible;
  s.first_infeasible_step = fwd.first_infeasible_stage;
  s.soc_outside_grid = fwd.max_outside_grid > 0 ? fwd.max_outside_grid : 0.0;
  s.first_step_outside_grid = fwd.first_outside_stage;
  s.initial_violation = fwd.initial_violation;

  // Shifts and starts are counted by the memory penalty the DP charges
  // (p2_memory_penalty), evaluated with a factor of 1 for the event counted
  // and 0 for the other, so the results count exactly what the DP penalised.
  std::vector<dp_real> count_shifts(problem.params), count_starts(problem.params);
  set_p2_penalties(count_shifts, {1, 0, 0});
  set_p2_penalties(count_starts, {0, 1, 0});
  int reserve_steps = 0;
  double reserve_sum = 0;
  int mode_count[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < problem.n_stages; ++k) {
    const dp_real* x = fwd.state_at(k);
    const dp_real* uk = &u[fwd.controls[k] * nu];
    const dp_real* exo = problem.exo_at(k);
    p2_operating_point op;
    p2_operating_point_at(p, exo[P2_EXO_SPEED_MPS], exo[P2_EXO_ACCEL_MPS2], uk[P2_U_ALPHA], (int)uk[P2_U_GEAR], &op);
    P2Step st;
    st.time_s = k * cycle.dt_s;
    st.speed_mps = exo[P2_EXO_SPEED_MPS];
    st.accel_mps2 = exo[P2_EXO_ACCEL_MPS2];
    st.gear = (int)uk[P2_U_GEAR] + 1;
    st.alpha = uk[P2_U_ALPHA];
    st.mode = op.mode;
    st.engine_on = op.engine_on;
    st.engine_speed_rad_s = op.engine_speed_rad_s;
    st.engine_torque_Nm = op.engine_torque_Nm;
    st.em_speed_rad_s = op.em_speed_rad_s;
    st.em_torque_Nm = op.em_torque_Nm;
    st.torque_demand_Nm = op.torque_demand_Nm;
    st.friction_brake_torque_Nm = op.friction_brake_torque_Nm;
    st.fuel_rate_g_s = op.fuel_rate_g_s;
    st.battery_power_W = op.battery_power_W;
    dp_real sinter[P2_N_STATE_INTERMEDIATE];
    p2_prepare_state(p, x, sinter);
    dp_real current = 0;
    p2_battery_current(p, sinter, op.battery_power_W, &current);
    st.battery_current_A = current;
    st.soc = x[P2_X_SOC];
    st.powertrain_torque_Nm = op.powertrain_torque_Nm;
    st.powertrain_torque_max_Nm = op.powertrain_torque_max_Nm;
    st.reserve_applies = op.reserve_applies;
    st.gear_penalty_g = p2_gear_shift_penalty(p, (int)uk[P2_U_GEAR], (int)x[P2_X_PREV_GEAR]);
    st.start_penalty_g = p2_engine_start_penalty(p, op.engine_on, (int)x[P2_X_PREV_ENGINE_ON]);
    st.reserve_penalty_g = p2_torque_reserve_penalty(p, op.reserve_ratio);
    st.stage_cost_g = fwd.stage_costs[k];

    s.fuel_g += op.fuel_rate_g_s * p[P2_DT_S];
    // The next memory as the DP's transition writes it (p2_line_memory), also
    // where an infeasible forward pass holds the state.
    dp_real inter[P2_N_INTERMEDIATE] = {0, 0, 0, 0};
    inter[P2_INTER_ENGINE_ON] = (dp_real)op.engine_on;
    dp_real x_next[DP_MAX_DIMS] = {0};
    x_next[P2_X_SOC] = x[P2_X_SOC];
    p2_line_memory(p, inter, uk, x_next);
    s.gear_shifts += static_cast<int>(p2_memory_penalty(count_shifts.data(), x, x_next));
    s.engine_starts += static_cast<int>(p2_memory_penalty(count_starts.data(), x, x_next));
    if (op.reserve_applies) {
      ++reserve_steps;
      reserve_sum += 1.0 - op.reserve_ratio;
    }
    ++mode_count[op.mode];
    run.steps.push_back(st);
  }
  const double minutes = s.duration_s / 60.0;
  const double n = problem.n_stages;
  s.gear_shifts_per_min = s.gear_shifts / minutes;
  s.engine_starts_per_min = s.engine_starts / minutes;
  s.torque_reserve_mean = reserve_steps > 0 ? reserve_sum / reserve_steps : 0.0;
  s.fuel_l_per_100km = s.fuel_g / (vehicle.engine.fuel_density_kg_per_l * 1000.0) / s.distance_km * 100.0;
  ModeShares& m = s.mode_shares;
  m.braking = mode_count[P2_MODE_BRAKING] / n;
  m.standstill = mode_count[P2_MODE_STANDSTILL] / n;
  m.pure_electric = (mode_count[P2_MODE_PURE_ELECTRIC] + mode_count[P2_MODE_BRAKING] + mode_count[P2_MODE_STANDSTILL]) / n;
  m.pure_thermal = mode_count[P2_MODE_PURE_THERMAL] / n;
  m.power_split = mode_count[P2_MODE_POWER_SPLIT] / n;
  m.battery_charging = mode_count[P2_MODE_BATTERY_CHARGING] / n;
  return run;
}

}  // namespace hevdp
