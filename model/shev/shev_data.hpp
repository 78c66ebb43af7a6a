// The series-hybrid benchmark's data (../shared/data/shev, docs/shev.md):
// the vehicle, driveline, battery and gen-set parameters, the e-machine
// efficiency map, the battery's open-circuit voltage and the WLTP class 3
// cycle. Read from a folder laid out as the shared one, or from the built-in
// JSON generated from it (model/shev/shev-wltp3.json, tools/make_shev_data.cpp).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/cycles/cycle.hpp"

namespace hevdp::shev {

struct ShevData {
  std::string source;  // the folder or "built-in", for messages and summaries
  // The cycle's name (summaries) and, where it was read from one, its file
  // (messages); set_cycle replaces both.
  std::string cycle_name = "wltp3";
  std::string cycle_file;
  // Vehicle and driveline (veh, wh, fd, mot in scalars.json).
  double mass_kg = 0;
  double f0_N = 0, f1_N_per_mps = 0, f2_N_per_mps2 = 0;
  double wheel_radius_m = 0;
  double final_drive_ratio = 0;
  double brake_factor = 0;  // share of the braking torque the e-machine takes
  // Battery.
  double capacity_Ah = 0;              // the base experiment's
  double capacity_small_battery_Ah = 0;
  double resistance_ref_ohm = 0;       // R(T) = ref ((a2 T^2 + a1 T) + a0)
  std::array<double, 3> resistance_poly{};  // a2, a1, a0
  double heat_capacity_J_per_K = 0;
  double heat_transfer_W_per_K = 0;
  double ambient_C = 0;                // the heat exchange's (twoState's envTemp)
  double current_limit_A = 0;          // +-, not enforced by the published set-up
  // Gen-set.
  double gen_power_max_W = 0;
  std::array<double, 3> fuel_coefs_g_per_s{};  // c2, c1, c0
  // Problem.
  double soc_lo = 0, soc_hi = 0, soc_init = 0;
  std::array<double, 2> soc_final_window{};
  double temperature_init_two_state_C = 0;
  double temperature_base_C = 0;
  // Tables.
  std::vector<double> eff_speed_rad_per_s, eff_torque_Nm;  // breakpoints
  std::vector<double> efficiency;  // [i_speed * n_torque + i_torque]
  std::vector<double> ocv_soc, ocv_V;
  std::vector<double> cycle_time_s, cycle_speed_mps, cycle_accel_mps2;
};

// The folder's scalars.json, cycle_wltp3.csv, mot_eff_map.csv and
// batt_ocv.csv; InputError naming the file, line or JSON field.
ShevData load_shev_data_dir(const std::string& dir);

// The built-in copy (model/shev/shev-wltp3.json, embedded at build time).
const ShevData& builtin_shev_data();

// The JSON form (the built-in file's), and back; from_json names `source` in errors.
nlohmann::ordered_json shev_data_to_json(const ShevData& data);
ShevData shev_data_from_json(const nlohmann::ordered_json& json, const std::string& source);
// The built-in file's text: doubles printed so that they read back bit-identical.
std::string shev_data_json_text(const ShevData& data);

// Drives `cycle` (1 s steps) instead of the data's: its speeds, and the
// accelerations as the data's WLTP cycle has them, the central difference
// of the speed (one-sided at both ends; numpy.gradient, the data README).
// InputError naming the cycle where it is not at 1 s or has one sample.
void set_cycle(ShevData& data, const Cycle& cycle);

// Every value finite and physical, the tables' grids increasing, the cycle
// uniform at 1 s; InputError naming the field.
void validate_shev_data(const ShevData& data);

}  // namespace hevdp::shev
