#include "cli/report.hpp"

#include <fmt/format.h>

#include "model/p2_physics.h"

namespace hevdp::cli {

nlohmann::ordered_json summary_json(const P2Summary& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["penalties"] = {{"gear", s.penalties.gear_g}, {"start", s.penalties.start_g}, {"reserve", s.penalties.reserve_g}};
  j["cycle"] = s.cycle_name;
  j["feasible"] = s.feasible;
  j["fuel_g"] = s.fuel_g;
  j["fuel_l_per_100km"] = s.fuel_l_per_100km;
  j["distance_km"] = s.distance_km;
  j["duration_s"] = s.duration_s;
  j["soc_initial"] = s.soc_initial;
  j["soc_final"] = s.soc_final;
  j["soc_final_in_window"] = s.soc_final_in_window;
  j["gear_shifts"] = s.gear_shifts;
  j["gear_shifts_per_min"] = s.gear_shifts_per_min;
  j["engine_starts"] = s.engine_starts;
  j["engine_starts_per_min"] = s.engine_starts_per_min;
  j["torque_reserve_mean"] = s.torque_reserve_mean;
  const ModeShares& m = s.mode_shares;
  j["mode_shares"] = {{"pure_electric", m.pure_electric},
                      {"pure_thermal", m.pure_thermal},
                      {"power_split", m.power_split},
                      {"battery_charging", m.battery_charging}};
  j["mode_shares_note"] = "fractions of all steps; braking and standstill count as pure_electric (engine off)";
  j["braking_share"] = m.braking;
  j["standstill_share"] = m.standstill;
  j["total_cost_g"] = s.total_cost_g;
  j["grid"] = {{"soc", s.soc_grid.to_string()},
               {"soc_points", s.soc_grid.count()},
               {"alpha", s.alpha_grid.to_string()},
               {"alpha_points", s.alpha_grid.count()}};
  j["solve_seconds"] = s.solve_seconds;
  j["backend"] = s.backend;
  j["device"] = s.device;
  j["precision"] = s.precision;
  return j;
}

std::string trajectory_csv(const P2Run& run) {
  std::string out =
      "time_s,speed_kmh,accel_mps2,gear,alpha,mode,engine_on,engine_speed_rad_s,engine_torque_Nm,"
      "em_speed_rad_s,em_torque_Nm,torque_demand_Nm,friction_brake_torque_Nm,fuel_rate_g_s,battery_power_W,"
      "battery_current_A,soc,powertrain_torque_Nm,powertrain_torque_max_Nm,gear_penalty_g,start_penalty_g,"
      "reserve_penalty_g,stage_cost_g\n";
  for (const P2Step& s : run.steps)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.time_s,
                       s.speed_mps * 3.6, s.accel_mps2, s.gear, s.alpha, p2_mode_name(s.mode), s.engine_on,
                       s.engine_speed_rad_s, s.engine_torque_Nm, s.em_speed_rad_s, s.em_torque_Nm,
                       s.torque_demand_Nm, s.friction_brake_torque_Nm, s.fuel_rate_g_s, s.battery_power_W,
                       s.battery_current_A, s.soc, s.powertrain_torque_Nm, s.powertrain_torque_max_Nm,
                       s.gear_penalty_g, s.start_penalty_g, s.reserve_penalty_g, s.stage_cost_g);
  return out;
}

namespace {

std::string fuel_cell(const P2Summary& s, const P2Summary& ref, bool first) {
  if (first) return fmt::format("{:.2f} l/100km", s.fuel_l_per_100km);
  return fmt::format("{:+.1f} % ({:.2f} l/100km)", 100.0 * (s.fuel_g / ref.fuel_g - 1.0), s.fuel_l_per_100km);
}

}  // namespace

std::string performance_table_markdown(const std::vector<P2Summary>& runs) {
  std::string out =
      "| strategy | penalties (gear, start, reserve) g | fuel economy | gear shifts /min | engine starts /min | "
      "torque reserve % | final soc |\n|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const P2Summary& s = runs[i];
    out += fmt::format("| {} | {}, {}, {} | {} | {:.2f} | {:.2f} | {:.1f} | {:.3f} |\n", s.name, s.penalties.gear_g,
                       s.penalties.start_g, s.penalties.reserve_g, fuel_cell(s, runs[0], i == 0),
                       s.gear_shifts_per_min, s.engine_starts_per_min, 100 * s.torque_reserve_mean, s.soc_final);
  }
  return out;
}

std::string mode_share_table_markdown(const std::vector<P2Summary>& runs) {
  std::string out =
      "| strategy | pure electric % | pure thermal % | power split % | battery charging % | (braking %) | "
      "(standstill %) |\n|---|---|---|---|---|---|---|\n";
  for (const P2Summary& s : runs) {
    const ModeShares& m = s.mode_shares;
    out += fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.1f} |\n", s.name, 100 * m.pure_electric,
                       100 * m.pure_thermal, 100 * m.power_split, 100 * m.battery_charging, 100 * m.braking,
                       100 * m.standstill);
  }
  return out;
}

std::string performance_table_csv(const std::vector<P2Summary>& runs) {
  std::string out =
      "strategy,gear_penalty_g,start_penalty_g,reserve_penalty_g,fuel_g,fuel_l_per_100km,fuel_increase,"
      "gear_shifts_per_min,engine_starts_per_min,torque_reserve_mean,soc_final\n";
  for (const P2Summary& s : runs)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", s.name, s.penalties.gear_g, s.penalties.start_g,
                       s.penalties.reserve_g, s.fuel_g, s.fuel_l_per_100km, s.fuel_g / runs[0].fuel_g - 1.0,
                       s.gear_shifts_per_min, s.engine_starts_per_min, s.torque_reserve_mean, s.soc_final);
  return out;
}

std::string mode_share_table_csv(const std::vector<P2Summary>& runs) {
  std::string out = "strategy,pure_electric,pure_thermal,power_split,battery_charging,braking,standstill\n";
  for (const P2Summary& s : runs) {
    const ModeShares& m = s.mode_shares;
    out += fmt::format("{},{},{},{},{},{},{}\n", s.name, m.pure_electric, m.pure_thermal, m.power_split,
                       m.battery_charging, m.braking, m.standstill);
  }
  return out;
}

std::string sweep_csv(const std::vector<P2Summary>& points) {
  std::string out =
      "gear_penalty_g,start_penalty_g,reserve_penalty_g,fuel_g,fuel_l_per_100km,fuel_increase,soc_final,"
      "gear_shifts_per_min,engine_starts_per_min,torque_reserve_mean,pure_electric,pure_thermal,power_split,"
      "battery_charging\n";
  const double base = points.empty() ? 1.0 : points[0].fuel_g;
  for (const P2Summary& s : points) {
    const ModeShares& m = s.mode_shares;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.penalties.gear_g, s.penalties.start_g,
                       s.penalties.reserve_g, s.fuel_g, s.fuel_l_per_100km, s.fuel_g / base - 1.0, s.soc_final,
                       s.gear_shifts_per_min, s.engine_starts_per_min, s.torque_reserve_mean, m.pure_electric,
                       m.pure_thermal, m.power_split, m.battery_charging);
  }
  return out;
}

std::string paper_tables_markdown() {
  return "Miretti & Misul, Table 2 (Artemis Urban + Rural Road + Motorway 130):\n\n"
         "| strategy | fuel economy | gear shifts /min | engine starts /min | torque reserve % |\n"
         "|---|---|---|---|---|\n"
         "| a) fuel-optimal | 4.58 l/100km | 18 | 3.1 | 58.3 |\n"
         "| b) gear shift penalty | +1.6 % | 0.93 | 2.7 | 60.7 |\n"
         "| c) engine start penalty | +3.2 % | 14 | 0.67 | 55.6 |\n"
         "| d) torque reserve penalty | +2.5 % | 16.4 | 3.3 | 65.8 |\n\n"
         "Table 3 (time shares):\n\n"
         "| strategy | pure electric % | pure thermal % | power split % | battery charging % |\n"
         "|---|---|---|---|---|\n"
         "| a) fuel-optimal | 42.8 | 7.91 | 26.2 | 23.1 |\n"
         "| b) gear shift penalty | 43.3 | 6.64 | 25.9 | 24.1 |\n"
         "| c) engine start penalty | 61.8 | 11.4 | 8.42 | 18.4 |\n"
         "| d) torque reserve penalty | 40.4 | 17.6 | 24.5 | 17.5 |\n";
}

}  // namespace hevdp::cli
