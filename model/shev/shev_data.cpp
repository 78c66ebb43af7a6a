#include "model/shev/shev_data.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "host/input_error.hpp"
#include "model/files/input_file.hpp"
#include "model/files/numeric_csv.hpp"

const char* hevdp_embedded_shev_wltp3_json();

namespace hevdp::shev {
namespace {

constexpr std::size_t kMaxJsonBytes = 16u << 20;

// The value at a dotted path ("batt.nomCap_Ah"), an InputError naming the file and field otherwise.
template <class Json>
const Json& at_path(const Json& root, const std::string& path, const std::string& source) {
  const Json* node = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(key))
      throw InputError(fmt::format("{}: field '{}' is missing", source, path));
    node = &(*node)[key];
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

template <class Json>
double number_at(const Json& root, const std::string& path, const std::string& source) {
  const Json& v = at_path(root, path, source);
  if (!v.is_number()) throw InputError(fmt::format("{}: field '{}': expected a number", source, path));
  const double x = v.template get<double>();
  if (!std::isfinite(x)) throw InputError(fmt::format("{}: field '{}': not finite", source, path));
  return x;
}

template <class Json, std::size_t N>
std::array<double, N> numbers_at(const Json& root, const std::string& path, const std::string& source) {
  const Json& v = at_path(root, path, source);
  if (!v.is_array() || v.size() != N)
    throw InputError(fmt::format("{}: field '{}': expected an array of {} numbers", source, path, N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].template get<double>()))
      throw InputError(fmt::format("{}: field '{}[{}]': expected a finite number", source, path, i));
    out[i] = v[i].template get<double>();
  }
  return out;
}

template <class Json>
std::vector<double> vector_at(const Json& root, const std::string& path, const std::string& source) {
  const Json& v = at_path(root, path, source);
  if (!v.is_array()) throw InputError(fmt::format("{}: field '{}': expected an array of numbers", source, path));
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].template get<double>()))
      throw InputError(fmt::format("{}: field '{}[{}]': expected a finite number", source, path, i));
    out.push_back(v[i].template get<double>());
  }
  return out;
}

std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t c) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

void require(bool ok, const std::string& source, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(fmt::format("{}: field '{}': {}", source, field, what));
}

void require_increasing(const std::vector<double>& x, const std::string& source, const std::string& field) {
  require(x.size() >= 2, source, field, "needs at least 2 breakpoints");
  for (std::size_t i = 1; i < x.size(); ++i)
    require(x[i] > x[i - 1], source, field, fmt::format("breakpoints must increase (at index {})", i));
}

// Both sources fill the same fields from the same names: scalars.json's
// for the folder, and the built-in JSON, which is scalars.json's layout plus the tables.
template <class Json>
void scalars_from_json(const Json& s, const std::string& src, ShevData& d) {
  d.mass_kg = number_at(s, "veh.mass_kg", src);
  d.f0_N = number_at(s, "veh.f0_N", src);
  d.f1_N_per_mps = number_at(s, "veh.f1_N_per_m_per_s", src);
  d.f2_N_per_mps2 = number_at(s, "veh.f2_N_per_m2_per_s2", src);
  d.wheel_radius_m = number_at(s, "wh.radius_m", src);
  d.final_drive_ratio = number_at(s, "fd.spdRatio", src);
  d.brake_factor = number_at(s, "mot.brakFactor", src);
  d.capacity_Ah = number_at(s, "batt.nomCap_Ah", src);
  d.capacity_small_battery_Ah = number_at(s, "batt.nomCap_Ah_smallBatt", src);
  d.resistance_ref_ohm = number_at(s, "batt.eqRes_ref_ohm", src);
  d.resistance_poly = numbers_at<Json, 3>(s, "batt.eqRes_T_poly_coefs_T2_T1_T0", src);
  d.heat_capacity_J_per_K = number_at(s, "batt.heatCap_J_per_K", src);
  d.heat_transfer_W_per_K = number_at(s, "batt.heatTransCoef_W_per_K", src);
  d.ambient_C = number_at(s, "batt.envTemp_degC_twoState", src);
  d.current_limit_A = number_at(s, "batt.maxCurr_A__unused", src);
  d.gen_power_max_W = number_at(s, "gen.maxPwr_W", src);
  d.fuel_coefs_g_per_s = numbers_at<Json, 3>(s, "gen.fuelCoefs_u2_u1_u0_g_per_s", src);
  d.soc_lo = number_at(s, "problem.SOC_lo", src);
  d.soc_hi = number_at(s, "problem.SOC_up", src);
  d.soc_init = number_at(s, "problem.SOC_init", src);
  d.soc_final_window = numbers_at<Json, 2>(s, "problem.SOC_final_window", src);
  d.temperature_init_two_state_C = number_at(s, "problem.Tinit_twoState_degC", src);
  d.temperature_base_C = number_at(s, "problem.Tenv_base_degC", src);
}

}  // namespace

void validate_shev_data(const ShevData& d) {
  const std::string& src = d.source;
  require(d.mass_kg > 0, src, "veh.mass_kg", "must be > 0");
  require(d.f0_N >= 0 && d.f1_N_per_mps >= 0 && d.f2_N_per_mps2 >= 0, src, "veh.f0_N, f1, f2",
          "road-load coefficients must be >= 0");
  require(d.wheel_radius_m > 0, src, "wh.radius_m", "must be > 0");
  require(d.final_drive_ratio > 0, src, "fd.spdRatio", "must be > 0");
  require(d.brake_factor >= 0 && d.brake_factor <= 1, src, "mot.brakFactor", "must lie in [0, 1]");
  require(d.capacity_Ah > 0, src, "batt.nomCap_Ah", "must be > 0");
  require(d.capacity_small_battery_Ah > 0, src, "batt.nomCap_Ah_smallBatt", "must be > 0");
  require(d.resistance_ref_ohm > 0, src, "batt.eqRes_ref_ohm", "must be > 0");
  require(d.heat_capacity_J_per_K > 0, src, "batt.heatCap_J_per_K", "must be > 0");
  require(d.heat_transfer_W_per_K >= 0, src, "batt.heatTransCoef_W_per_K", "must be >= 0");
  require(d.current_limit_A > 0, src, "batt.maxCurr_A__unused", "must be > 0");
  require(d.gen_power_max_W > 0, src, "gen.maxPwr_W", "must be > 0");
  require(d.soc_lo >= 0 && d.soc_lo < d.soc_hi && d.soc_hi <= 1, src, "problem.SOC_lo, SOC_up",
          "need 0 <= SOC_lo < SOC_up <= 1");
  require(d.soc_init >= d.soc_lo && d.soc_init <= d.soc_hi, src, "problem.SOC_init", "must lie in [SOC_lo, SOC_up]");
  require(d.soc_final_window[0] <= d.soc_final_window[1], src, "problem.SOC_final_window", "is empty");
  require_increasing(d.eff_speed_rad_per_s, src, "mot_eff_map speed_rad_per_s");
  require_increasing(d.eff_torque_Nm, src, "mot_eff_map torque_Nm");
  require(d.efficiency.size() == d.eff_speed_rad_per_s.size() * d.eff_torque_Nm.size(), src, "mot_eff_map",
          "needs one efficiency per (speed, torque) breakpoint pair");
  for (double e : d.efficiency) require(e > 0 && e <= 1, src, "mot_eff_map efficiency_frac", "must lie in (0, 1]");
  require_increasing(d.ocv_soc, src, "batt_ocv soc_frac");
  require(d.ocv_V.size() == d.ocv_soc.size(), src, "batt_ocv ocv_V", "needs one voltage per soc");
  for (double v : d.ocv_V) require(v > 0, src, "batt_ocv ocv_V", "must be > 0");
  require(d.cycle_time_s.size() >= 2 && d.cycle_speed_mps.size() == d.cycle_time_s.size() &&
              d.cycle_accel_mps2.size() == d.cycle_time_s.size(),
          src, "cycle", "needs at least 2 samples of time, speed and acceleration");
  for (std::size_t k = 0; k < d.cycle_time_s.size(); ++k) {
    require(d.cycle_time_s[k] == static_cast<double>(k), src, fmt::format("cycle time_s[{}]", k),
            "samples must be 1 s apart from t = 0");
    require(d.cycle_speed_mps[k] >= 0, src, fmt::format("cycle speed_m_per_s[{}]", k), "must be >= 0");
  }
}

ShevData load_shev_data_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: not a folder of series-hybrid data", dir));
  ShevData d;
  d.source = dir;
  const std::string scalars_path = (fs::path(dir) / "scalars.json").string();
  scalars_from_json(read_json_file<nlohmann::json>(scalars_path, kMaxJsonBytes, "series-hybrid scalars JSON"),
                    scalars_path, d);
  const auto cycle =
      read_numeric_csv((fs::path(dir) / "cycle_wltp3.csv").string(), {"time_s", "speed_m_per_s", "accel_m_per_s2"});
  d.cycle_time_s = column(cycle, 0);
  d.cycle_speed_mps = column(cycle, 1);
  d.cycle_accel_mps2 = column(cycle, 2);
  d.cycle_file = (fs::path(dir) / "cycle_wltp3.csv").string();
  const std::string eff_path = (fs::path(dir) / "mot_eff_map.csv").string();
  const auto eff = read_numeric_csv(eff_path, {"speed_rad_per_s", "torque_Nm", "efficiency_frac"});
  // Long format, speed outer, torque inner: the torque breakpoints are the
  // first run of rows with the first speed.
  for (const auto& r : eff) {
    if (r[0] != eff[0][0]) break;
    d.eff_torque_Nm.push_back(r[1]);
  }
  const std::size_t nt = d.eff_torque_Nm.size();
  if (eff.size() % nt != 0) throw InputError(fmt::format("{}: {} rows are not whole runs of {} torques", eff_path, eff.size(), nt));
  for (std::size_t row = 0; row < eff.size(); ++row) {
    if (row % nt == 0) d.eff_speed_rad_per_s.push_back(eff[row][0]);
    if (eff[row][0] != d.eff_speed_rad_per_s.back() || eff[row][1] != d.eff_torque_Nm[row % nt])
      throw csv_error_at(eff_path, static_cast<unsigned>(row + 2), "not the speed-outer, torque-inner grid of the first rows");
    d.efficiency.push_back(eff[row][2]);
  }
  const auto ocv = read_numeric_csv((fs::path(dir) / "batt_ocv.csv").string(), {"soc_frac", "ocv_V"});
  d.ocv_soc = column(ocv, 0);
  d.ocv_V = column(ocv, 1);
  validate_shev_data(d);
  return d;
}

nlohmann::ordered_json shev_data_to_json(const ShevData& d) {
  nlohmann::ordered_json j;
  j["veh"] = {{"mass_kg", d.mass_kg},
              {"f0_N", d.f0_N},
              {"f1_N_per_m_per_s", d.f1_N_per_mps},
              {"f2_N_per_m2_per_s2", d.f2_N_per_mps2}};
  j["wh"] = {{"radius_m", d.wheel_radius_m}};
  j["fd"] = {{"spdRatio", d.final_drive_ratio}};
  j["mot"] = {{"brakFactor", d.brake_factor}};
  j["batt"] = {{"nomCap_Ah", d.capacity_Ah},
               {"nomCap_Ah_smallBatt", d.capacity_small_battery_Ah},
               {"eqRes_ref_ohm", d.resistance_ref_ohm},
               {"eqRes_T_poly_coefs_T2_T1_T0", d.resistance_poly},
               {"heatCap_J_per_K", d.heat_capacity_J_per_K},
               {"heatTransCoef_W_per_K", d.heat_transfer_W_per_K},
               {"envTemp_degC_twoState", d.ambient_C},
               {"maxCurr_A__unused", d.current_limit_A}};
  j["gen"] = {{"maxPwr_W", d.gen_power_max_W}, {"fuelCoefs_u2_u1_u0_g_per_s", d.fuel_coefs_g_per_s}};
  j["problem"] = {{"SOC_lo", d.soc_lo},
                  {"SOC_up", d.soc_hi},
                  {"SOC_init", d.soc_init},
                  {"SOC_final_window", d.soc_final_window},
                  {"Tinit_twoState_degC", d.temperature_init_two_state_C},
                  {"Tenv_base_degC", d.temperature_base_C}};
  j["mot_eff_map"] = {{"speed_rad_per_s", d.eff_speed_rad_per_s},
                      {"torque_Nm", d.eff_torque_Nm},
                      {"efficiency_frac_speed_outer", d.efficiency}};
  j["batt_ocv"] = {{"soc_frac", d.ocv_soc}, {"ocv_V", d.ocv_V}};
  j["cycle_wltp3"] = {
      {"time_s", d.cycle_time_s}, {"speed_m_per_s", d.cycle_speed_mps}, {"accel_m_per_s2", d.cycle_accel_mps2}};
  return j;
}

ShevData shev_data_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  ShevData d;
  d.source = source;
  scalars_from_json(j, source, d);
  d.eff_speed_rad_per_s = vector_at(j, "mot_eff_map.speed_rad_per_s", source);
  d.eff_torque_Nm = vector_at(j, "mot_eff_map.torque_Nm", source);
  d.efficiency = vector_at(j, "mot_eff_map.efficiency_frac_speed_outer", source);
  d.ocv_soc = vector_at(j, "batt_ocv.soc_frac", source);
  d.ocv_V = vector_at(j, "batt_ocv.ocv_V", source);
  d.cycle_time_s = vector_at(j, "cycle_wltp3.time_s", source);
  d.cycle_speed_mps = vector_at(j, "cycle_wltp3.speed_m_per_s", source);
  d.cycle_accel_mps2 = vector_at(j, "cycle_wltp3.accel_m_per_s2", source);
  validate_shev_data(d);
  return d;
}

void set_cycle(ShevData& d, const Cycle& cycle) {
  if (cycle.dt_s != 1.0 || cycle.speed_mps.size() < 2)
    throw InputError(about_field("cycle"), fmt::format("{{cycle}} {}: the series hybrid drives cycles of 1 s steps "
                                                       "and at least 2 samples ({} samples of {:g} s)",
                                                       cycle.name, cycle.speed_mps.size(), cycle.dt_s));
  const std::vector<double>& v = cycle.speed_mps;
  const std::size_t n = v.size();
  d.cycle_time_s.resize(n);
  d.cycle_accel_mps2.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    d.cycle_time_s[k] = static_cast<double>(k);
    d.cycle_accel_mps2[k] = k == 0 ? v[1] - v[0] : k + 1 == n ? v[n - 1] - v[n - 2] : (v[k + 1] - v[k - 1]) / 2;
  }
  d.cycle_speed_mps = v;
  d.cycle_name = cycle.name;
  d.cycle_file.clear();
  validate_shev_data(d);
}

std::string shev_data_json_text(const ShevData& data) { return shev_data_to_json(data).dump(1) + "\n"; }

const ShevData& builtin_shev_data() {
  static const ShevData data =
      shev_data_from_json(nlohmann::ordered_json::parse(hevdp_embedded_shev_wltp3_json()), "built-in");
  return data;
}

}  // namespace hevdp::shev
