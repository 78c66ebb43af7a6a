#include "app/report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "model/cycles/builtin_cycles.hpp"

namespace hevdp::app {

nlohmann::ordered_json summary_json(const P2Summary& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["penalties"] = penalties_json(s.penalties);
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
  j["soc_outside_grid"] = s.soc_outside_grid;
  j["first_step_outside_grid"] = s.first_step_outside_grid;
  j["clipped_steps"] = s.clipped_steps;
  j["wheel_energy_missed_kJ"] = s.wheel_energy_missed_kJ;
  j["brake_blending"] = s.brake_blending;
  j["final_soc_window"] = s.final_soc_penalty_g ? "penalty" : "constraint";
  j["final_soc_penalty_g"] = s.final_soc_penalty_g ? nlohmann::ordered_json(*s.final_soc_penalty_g) : nullptr;
  j["grid"] = {{"soc", s.soc_grid.to_string()},
               {"soc_points", s.soc_grid.count()},
               {"alpha", s.alpha_grid.to_string()},
               {"alpha_points", s.alpha_grid.count()}};
  j["solve_seconds"] = s.solve_seconds;
  j["backend"] = s.backend;
  j["device"] = s.device;
  j["precision"] = s.precision;
  if (s.checkpoint_spacing > 0) {  // absent for the full store, so that those summaries stay as they were
    j["memory_mode"] = "checkpointed";
    j["checkpoints"] = s.checkpoints;
    j["checkpoint_spacing"] = s.checkpoint_spacing;
    j["recomputed"] = recompute_json(s.recomputed);
  }
  return j;
}

P2Summary summary_from_json(const nlohmann::ordered_json& j) {
  P2Summary s;
  s.name = j.at("name").get<std::string>();
  s.penalties = penalties_from_json(j.at("penalties"));
  s.cycle_name = j.at("cycle").get<std::string>();
  s.feasible = j.at("feasible").get<bool>();
  s.fuel_g = j.at("fuel_g").get<double>();
  s.fuel_l_per_100km = j.at("fuel_l_per_100km").get<double>();
  s.distance_km = j.at("distance_km").get<double>();
  s.duration_s = j.at("duration_s").get<double>();
  s.soc_initial = j.at("soc_initial").get<double>();
  s.soc_final = j.at("soc_final").get<double>();
  s.soc_final_in_window = j.at("soc_final_in_window").get<bool>();
  s.gear_shifts = j.at("gear_shifts").get<int>();
  s.gear_shifts_per_min = j.at("gear_shifts_per_min").get<double>();
  s.engine_starts = j.at("engine_starts").get<int>();
  s.engine_starts_per_min = j.at("engine_starts_per_min").get<double>();
  s.torque_reserve_mean = j.at("torque_reserve_mean").get<double>();
  const auto& m = j.at("mode_shares");
  s.mode_shares.pure_electric = m.at("pure_electric").get<double>();
  s.mode_shares.pure_thermal = m.at("pure_thermal").get<double>();
  s.mode_shares.power_split = m.at("power_split").get<double>();
  s.mode_shares.battery_charging = m.at("battery_charging").get<double>();
  s.mode_shares.braking = j.at("braking_share").get<double>();
  s.mode_shares.standstill = j.at("standstill_share").get<double>();
  s.total_cost_g = j.at("total_cost_g").get<double>();
  s.soc_outside_grid = j.at("soc_outside_grid").get<double>();
  s.first_step_outside_grid = j.at("first_step_outside_grid").get<int>();
  s.clipped_steps = j.at("clipped_steps").get<int>();
  s.wheel_energy_missed_kJ = j.at("wheel_energy_missed_kJ").get<double>();
  s.brake_blending = j.at("brake_blending").get<bool>();
  if (!j.at("final_soc_penalty_g").is_null()) s.final_soc_penalty_g = j.at("final_soc_penalty_g").get<double>();
  s.soc_grid = dp::parse_range(j.at("grid").at("soc").get<std::string>(), "grid.soc");
  s.alpha_grid = dp::parse_range(j.at("grid").at("alpha").get<std::string>(), "grid.alpha");
  s.solve_seconds = j.at("solve_seconds").get<double>();
  s.backend = j.at("backend").get<std::string>();
  s.device = j.at("device").get<std::string>();
  s.precision = j.at("precision").get<std::string>();
  if (j.contains("memory_mode")) {
    s.checkpoints = j.at("checkpoints").get<int>();
    s.checkpoint_spacing = j.at("checkpoint_spacing").get<int>();
    if (j.contains("recomputed")) s.recomputed = recompute_counts_from_json(j.at("recomputed"));
  }
  return s;
}

nlohmann::ordered_json recompute_json(const dp::RecomputeCounts& c) {
  return {{"whole_segments", c.whole_segments},
          {"whole_segment_seconds", c.whole_segment_seconds},
          {"cones", c.cones},
          {"cone_state_stages", c.cone_state_stages},
          {"cone_seconds", c.cone_seconds}};
}

dp::RecomputeCounts recompute_counts_from_json(const nlohmann::ordered_json& j) {
  dp::RecomputeCounts c;
  c.whole_segments = j.at("whole_segments").get<int>();
  c.whole_segment_seconds = j.at("whole_segment_seconds").get<double>();
  c.cones = j.at("cones").get<int>();
  c.cone_state_stages = j.at("cone_state_stages").get<long long>();
  c.cone_seconds = j.at("cone_seconds").get<double>();
  return c;
}

nlohmann::ordered_json penalties_json(const Penalties& p) {
  return {{"gear", p.gear_g}, {"start", p.start_g}, {"reserve", p.reserve_g}};
}

Penalties penalties_from_json(const nlohmann::ordered_json& j) {
  return {j.at("gear").get<double>(), j.at("start").get<double>(), j.at("reserve").get<double>()};
}

nlohmann::ordered_json target_json(const Target& t) {
  return {{"text", t.text}, {"metric", t.metric}, {"op", t.op}, {"value", t.value}};
}

nlohmann::ordered_json tuning_json(const TuneResult& r) {
  nlohmann::ordered_json j;
  j["resolved_targets"] = nlohmann::ordered_json::array();
  for (const Target& t : r.targets) j["resolved_targets"].push_back(target_json(t));
  j["penalties"] = penalties_json(r.penalties);
  j["fuel_increase"] = r.fuel_increase ? nlohmann::ordered_json(*r.fuel_increase) : nlohmann::ordered_json();
  if (!r.fuel_increase) j["fuel_increase_note"] = "undefined: the fuel-optimal run uses no fuel";
  j["solves"] = r.solves;
  j["summary"] = summary_json(r.summary);
  j["fuel_optimal"] = summary_json(r.fuel_optimal);
  j["history"] = nlohmann::ordered_json::array();
  for (const auto& [p, s] : r.history)
    j["history"].push_back({{"penalties", penalties_json(p)},
                            {"fuel_g", s.fuel_g},
                            {"gear_shifts_per_min", s.gear_shifts_per_min},
                            {"engine_starts_per_min", s.engine_starts_per_min},
                            {"torque_reserve_mean", s.torque_reserve_mean},
                            {"soc_final_in_window", s.soc_final_in_window}});
  return j;
}

std::string encode_summary(const P2Summary& summary) { return summary_json(summary).dump(); }
P2Summary decode_summary(const std::string& text) { return summary_from_json(nlohmann::ordered_json::parse(text)); }

Table trajectory_table(const P2Run& run) {
  Table t;
  const auto real = [&](const char* name, auto field) {
    Column& c = t.add(name, Column::Kind::real);
    for (const P2Step& s : run.steps) c.reals.push_back(field(s));
  };
  const auto integer = [&](const char* name, auto field) {
    Column& c = t.add(name, Column::Kind::integer);
    for (const P2Step& s : run.steps) c.integers.push_back(field(s));
  };
  real("time_s", [](const P2Step& s) { return s.time_s; });
  real("speed_kmh", [](const P2Step& s) { return s.speed_mps * 3.6; });
  real("accel_mps2", [](const P2Step& s) { return s.accel_mps2; });
  integer("gear", [](const P2Step& s) { return s.gear; });
  real("alpha", [](const P2Step& s) { return s.alpha; });
  Column& mode = t.add("mode", Column::Kind::text);
  for (const P2Step& s : run.steps) mode.texts.push_back(p2_mode_name(s.mode));
  integer("engine_on", [](const P2Step& s) { return s.engine_on; });
  real("engine_speed_rad_s", [](const P2Step& s) { return s.engine_speed_rad_s; });
  real("engine_torque_Nm", [](const P2Step& s) { return s.engine_torque_Nm; });
  real("em_speed_rad_s", [](const P2Step& s) { return s.em_speed_rad_s; });
  real("em_torque_Nm", [](const P2Step& s) { return s.em_torque_Nm; });
  real("torque_demand_Nm", [](const P2Step& s) { return s.torque_demand_Nm; });
  real("friction_brake_torque_Nm", [](const P2Step& s) { return s.friction_brake_torque_Nm; });
  real("fuel_rate_g_s", [](const P2Step& s) { return s.fuel_rate_g_s; });
  real("battery_power_W", [](const P2Step& s) { return s.battery_power_W; });
  real("battery_current_A", [](const P2Step& s) { return s.battery_current_A; });
  real("soc", [](const P2Step& s) { return s.soc; });
  real("powertrain_torque_Nm", [](const P2Step& s) { return s.powertrain_torque_Nm; });
  real("powertrain_torque_max_Nm", [](const P2Step& s) { return s.powertrain_torque_max_Nm; });
  real("gear_penalty_g", [](const P2Step& s) { return s.gear_penalty_g; });
  real("start_penalty_g", [](const P2Step& s) { return s.start_penalty_g; });
  real("reserve_penalty_g", [](const P2Step& s) { return s.reserve_penalty_g; });
  real("stage_cost_g", [](const P2Step& s) { return s.stage_cost_g; });
  return t;
}

Table costate_table(const std::vector<P2CostateSample>& samples) {
  Table t;
  const auto real = [&](const char* name, auto field) {
    Column& c = t.add(name, Column::Kind::real);
    for (const P2CostateSample& s : samples) c.reals.push_back(field(s));
  };
  real("time_s", [](const P2CostateSample& s) { return s.time_s; });
  real("soc", [](const P2CostateSample& s) { return s.soc; });
  // Infinite and NaN (no feasible stencil) alike: the CSV's missing value.
  const auto finite = [](double v) { return std::isfinite(v) ? v : NAN; };
  real("costate_g_per_soc", [&](const P2CostateSample& s) { return finite(s.costate_g); });
  real("curvature_g_per_soc2", [&](const P2CostateSample& s) { return finite(s.curvature_g); });
  real("engine_on_value_g", [&](const P2CostateSample& s) { return finite(s.engine_on_value_g); });
  return t;
}

std::string trajectory_csv(const P2Run& run) { return table_csv(trajectory_table(run)); }
std::string costate_csv(const std::vector<P2CostateSample>& samples) { return table_csv(costate_table(samples), true); }

namespace {

std::string fuel_cell(const P2Summary& s, const P2Summary& ref, bool first) {
  if (first) return fmt::format("{:.2f} l/100km", s.fuel_l_per_100km);
  const std::optional<double> increase = relative_fuel_increase(s.fuel_g, ref.fuel_g);
  if (!increase) return fmt::format("{:.1f} g, the first row none ({:.2f} l/100km)", s.fuel_g, s.fuel_l_per_100km);
  return fmt::format("{:+.1f} % ({:.2f} l/100km)", 100.0 * *increase, s.fuel_l_per_100km);
}

// Empty where undefined (a CSV reader's missing value).
std::string increase_csv(double fuel_g, double reference_fuel_g) {
  const std::optional<double> increase = relative_fuel_increase(fuel_g, reference_fuel_g);
  return increase ? fmt::format("{}", *increase) : std::string();
}

}  // namespace

std::string performance_table_markdown(const std::vector<P2Summary>& runs) {
  std::string out =
      "| strategy | penalties (gear, start, reserve) g | fuel economy | gear shifts /min | engine starts /min | "
      "torque reserve % | final soc |\n|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const P2Summary& s = runs[i];
    out += fmt::format("| {} | {:.4g}, {:.4g}, {:.4g} | {} | {:.2f} | {:.2f} | {:.1f} | {:.3f} |\n", s.name, s.penalties.gear_g,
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
                       s.penalties.reserve_g, s.fuel_g, s.fuel_l_per_100km, increase_csv(s.fuel_g, runs[0].fuel_g),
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
                       s.penalties.reserve_g, s.fuel_g, s.fuel_l_per_100km, increase_csv(s.fuel_g, base), s.soc_final,
                       s.gear_shifts_per_min, s.engine_starts_per_min, s.torque_reserve_mean, m.pure_electric,
                       m.pure_thermal, m.power_split, m.battery_charging);
  }
  return out;
}

const std::vector<PaperStrategy>& paper_table_values() {
  static const std::vector<PaperStrategy> rows = {
      {"fuel_optimal", "a) fuel-optimal", 4.58, 0.0, 18, 3.1, 0.583, 0.428, 0.0791, 0.262, 0.231},
      {"gear_shift_penalty", "b) gear shift penalty", 0, 0.016, 0.93, 2.7, 0.607, 0.433, 0.0664, 0.259, 0.241},
      {"engine_start_penalty", "c) engine start penalty", 0, 0.032, 14, 0.67, 0.556, 0.618, 0.114, 0.0842, 0.184},
      {"torque_reserve_penalty", "d) torque reserve penalty", 0, 0.025, 16.4, 3.3, 0.658, 0.404, 0.176, 0.245, 0.175},
  };
  return rows;
}

nlohmann::ordered_json paper_tables_json() {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const PaperStrategy& p : paper_table_values()) {
    nlohmann::ordered_json row;
    row["name"] = p.name;
    row["label"] = p.label;
    if (p.fuel_l_per_100km > 0) row["fuel_l_per_100km"] = p.fuel_l_per_100km;
    row["fuel_increase"] = p.fuel_increase;
    row["gear_shifts_per_min"] = p.gear_shifts_per_min;
    row["engine_starts_per_min"] = p.engine_starts_per_min;
    row["torque_reserve_mean"] = p.torque_reserve_mean;
    row["mode_shares"] = {{"pure_electric", p.pure_electric},
                          {"pure_thermal", p.pure_thermal},
                          {"power_split", p.power_split},
                          {"battery_charging", p.battery_charging}};
    j.push_back(row);
  }
  return j;
}

std::string paper_tables_markdown(bool same_mission) {
  std::string out = same_mission
                        ? "Miretti & Misul, Table 2, on the same mission (Artemis Urban + Rural Road + Motorway 130):\n\n"
                        : "Miretti & Misul's results on ANOTHER mission (Artemis Urban + Rural Road + Motorway 130, "
                          "3143 s, 51.03 km; `--mission artemis`), not this one: for reference only, they do not "
                          "compare with the tables above.\n\nTable 2:\n\n";
  out +=
      "| strategy | fuel economy | gear shifts /min | engine starts /min | torque reserve % |\n"
      "|---|---|---|---|---|\n";
  for (const PaperStrategy& p : paper_table_values())
    out += fmt::format("| {} | {} | {:g} | {:g} | {:.1f} |\n", p.label,
                       p.fuel_l_per_100km > 0 ? fmt::format("{:.2f} l/100km", p.fuel_l_per_100km)
                                              : fmt::format("{:+.1f} %", 100 * p.fuel_increase),
                       p.gear_shifts_per_min, p.engine_starts_per_min, 100 * p.torque_reserve_mean);
  out +=
      "\nTable 3 (time shares):\n\n"
      "| strategy | pure electric % | pure thermal % | power split % | battery charging % |\n"
      "|---|---|---|---|---|\n";
  for (const PaperStrategy& p : paper_table_values())
    out += fmt::format("| {} | {:.3g} | {:.3g} | {:.3g} | {:.3g} |\n", p.label, 100 * p.pure_electric,
                       100 * p.pure_thermal, 100 * p.power_split, 100 * p.battery_charging);
  return out;
}

nlohmann::ordered_json mission_json(const Cycle& cycle) {
  nlohmann::ordered_json j;
  j["name"] = cycle.name;
  j["distance_km"] = cycle.distance_m() / 1000.0;
  j["duration_s"] = cycle.duration_s();
  j["dt_s"] = cycle.dt_s;
  j["paper_mission"] = is_paper_mission(cycle);  // whether the paper's tables compare with these results
  j["phases"] = nlohmann::ordered_json::array();
  for (const CyclePhase& p : cycle.phases)
    j["phases"].push_back({{"name", p.name},
                           {"start_s", p.first_sample * cycle.dt_s},
                           {"end_s", p.last_sample * cycle.dt_s},
                           {"file_time_offset_s", p.time_offset_s}});
  return j;
}

}  // namespace hevdp::app
