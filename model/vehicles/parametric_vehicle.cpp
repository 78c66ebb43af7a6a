// The paper gives Table 1 but no maps. The maps here come from textbook
// parametric models (Guzzella & Sciarretta, "Vehicle Propulsion Systems"),
// calibrated to Table 1's ratings. They are host-side data generation only:
// the solver sees the resulting tables, exactly as it would see measured maps.
#include "model/vehicles/parametric_vehicle.hpp"

#include <algorithm>
#include <cmath>

#include "model/vehicles/table1_chassis.hpp"

namespace hevdp {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rpm(double n) { return n * kPi / 30.0; }

Eigen::VectorXd range(double lo, double step, int n) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + i * step;
  return v;
}

// ---- Engine: 0.9 l naturally aspirated spark ignition, 52 kW, 85 Nm ----
constexpr double kDisplacement_m3 = 0.9e-3;
constexpr double kLowerHeatingValue_J_per_kg = 43.0e6;

// Full-load curve: rising to the 85 Nm plateau (3000-4500 rpm), then falling
// so that the rated 52 kW is reached at the 6000 rpm speed limit.
Curve engine_torque_max() {
  const double n[] = {1000, 1500, 2000, 2500, 3000, 4500, 5000, 5500, 6000};
  const double t[] = {62.0, 70.0, 76.0, 81.0, 85.0, 85.0, 84.6, 83.8, 52000.0 / rpm(6000)};
  Curve c;
  c.x.resize(9);
  c.y.resize(9);
  for (int i = 0; i < 9; ++i) {
    c.x[i] = rpm(n[i]);
    c.y[i] = t[i];
  }
  return c;
}

// Willans model: T = e(w) * T_fuel - T_friction(w), with T_fuel = mdot * H / w.
// Friction mean effective pressure grows with the square of speed; the
// indicated efficiency peaks at mid speed; rich full-load operation above 90 %
// load costs extra fuel, which moves the BSFC minimum off the full-load curve.
double engine_friction_torque_Nm(double w) {
  const double pme0_Pa = 1.22e5 + 0.40 * w * w;  // about 1.4 bar at 2000 rpm, 2.8 bar at 6000 rpm
  return pme0_Pa * kDisplacement_m3 / (4.0 * kPi);
}
double engine_indicated_efficiency(double w) {
  const double w_best = rpm(2500);
  return 0.405 - 2.2e-7 * (w - w_best) * (w - w_best);
}
double engine_fuel_rate_g_s(double w, double torque, double torque_max) {
  const double load = torque / torque_max;
  const double enrichment = 1.0 + 2.0 * std::pow(std::max(0.0, std::min(load, 1.1) - 0.9), 2);
  const double fuel_power_W = w * (torque + engine_friction_torque_Nm(w)) / engine_indicated_efficiency(w);
  return 1000.0 * fuel_power_W * enrichment / kLowerHeatingValue_J_per_kg;
}

Engine make_engine() {
  Engine e;
  e.displacement_l = 0.9;
  e.speed_min_rad_s = rpm(1000);
  e.speed_max_rad_s = rpm(6000);
  e.torque_max_Nm = engine_torque_max();
  e.fuel_density_kg_per_l = 0.745;
  e.fuel_lower_heating_value_MJ_per_kg = kLowerHeatingValue_J_per_kg / 1e6;
  Map& m = e.fuel_rate_g_s;
  m.x.resize(21);  // 1000..6000 rpm, ends exactly on the speed limits
  for (int i = 0; i < 21; ++i) m.x[i] = rpm(1000.0 + 250.0 * i);
  m.y = range(0.0, 5.0, 18);             // 0..85 Nm
  m.z.resize(m.x.size(), m.y.size());
  for (int i = 0; i < m.x.size(); ++i) {
    // Torque limit at this speed by the same linear interpolation the solver uses.
    const Curve& c = e.torque_max_Nm;
    int k = 0;
    while (k + 2 < c.x.size() && c.x[k + 1] <= m.x[i]) ++k;
    const double tmax = c.y[k] + (m.x[i] - c.x[k]) / (c.x[k + 1] - c.x[k]) * (c.y[k + 1] - c.y[k]);
    for (int j = 0; j < m.y.size(); ++j) m.z(i, j) = engine_fuel_rate_g_s(m.x[i], m.y[j], tmax);
  }
  return e;
}

// ---- E-machine: permanent-magnet synchronous, 30 kW, 200 Nm ----
double em_torque_limit(double w) { return std::min(kTable1EmMaxTorque_Nm, kTable1EmRatedPower_W / std::max(w, 1e-9)); }

// Loss model: copper (k_c T^2), iron (k_i w^1.5), windage (k_w w^3) and a
// constant part; calibrated to a 94 % peak. Efficiency is floored at 50 %
// at the lightest loads (below a few Nm) where the loss model would give
// less, and the zero-speed row repeats the 10 rad/s values.
double em_efficiency(double w, double torque) {
  const double ws = std::max(w, 10.0);
  const double t = std::max(std::abs(torque), 2.0);
  const double mech = t * ws;
  const double loss = 0.09 * t * t + 0.15 * std::pow(ws, 1.5) + 4.0e-7 * ws * ws * ws + 250.0;
  const double eta = torque >= 0 ? mech / (mech + loss) : (mech - loss) / mech;
  return std::clamp(eta, 0.5, 1.0);
}

EMachine make_e_machine() {
  EMachine em;
  em.coupler_ratio = 1.0;
  em.speed_max_rad_s = 1000.0;  // about 9550 rpm
  const Eigen::VectorXd speeds = range(0.0, 25.0, 41);  // 0..1000 rad/s
  em.torque_max_Nm.x = speeds;
  em.torque_min_Nm.x = speeds;
  em.torque_max_Nm.y.resize(speeds.size());
  em.torque_min_Nm.y.resize(speeds.size());
  for (int i = 0; i < speeds.size(); ++i) {
    em.torque_max_Nm.y[i] = em_torque_limit(speeds[i]);
    em.torque_min_Nm.y[i] = -em_torque_limit(speeds[i]);
  }
  Map& m = em.efficiency;
  m.x = speeds;
  m.y = range(-200.0, 10.0, 41);
  m.z.resize(m.x.size(), m.y.size());
  for (int i = 0; i < m.x.size(); ++i)
    for (int j = 0; j < m.y.size(); ++j) m.z(i, j) = em_efficiency(m.x[i], m.y[j]);
  return em;
}

// ---- Battery: Li-ion (NMC), 80 cells in series, 5.3 Ah, 295 V nominal ----
constexpr int kCellsInSeries = 80;

// Cell open-circuit voltage: a linear trend with an exponential knee at low
// charge, 3.69 V at half charge (80 x 3.69 V = 295 V).
double cell_ocv_V(double soc) { return 3.335 + 0.70 * soc - 0.45 * std::exp(-12.0 * soc) + 0.10 * std::exp(-20.0 * (1.0 - soc)); }
// Cell resistance: 2.5 mOhm in the middle, rising at low charge.
double cell_resistance_ohm(double soc) { return 2.5e-3 * (1.0 + 0.8 * std::exp(-10.0 * soc) + 0.1 * std::exp(-15.0 * (1.0 - soc))); }

Battery make_battery() {
  Battery b;
  b.capacity_Ah = 5.3;
  b.nominal_voltage_V = 295.0;
  b.current_max_A = 150.0;
  b.current_min_A = -150.0;
  b.accessory_power_W = kTable1AccessoryPower_W;
  const Eigen::VectorXd soc = range(0.0, 0.05, 21);
  b.open_circuit_voltage_V.x = soc;
  b.internal_resistance_ohm.x = soc;
  b.open_circuit_voltage_V.y.resize(soc.size());
  b.internal_resistance_ohm.y.resize(soc.size());
  for (int i = 0; i < soc.size(); ++i) {
    b.open_circuit_voltage_V.y[i] = kCellsInSeries * cell_ocv_V(soc[i]);
    b.internal_resistance_ohm.y[i] = kCellsInSeries * cell_resistance_ohm(soc[i]);
  }
  return b;
}

}  // namespace

Vehicle parametric_vehicle() {
  Vehicle v = table1_chassis();
  v.name = "p2-table1-parametric";
  v.description =
      "p2 parallel hybrid of Miretti & Misul (Table 1) with maps generated by hevdp from parametric models";
  v.engine = make_engine();
  v.e_machine = make_e_machine();
  v.battery = make_battery();
  v.assumptions.insert(v.assumptions.end(), {
      {"engine_speed_range", "1000-6000 rpm; the engine is on only when the gearbox input turns in this range (no clutch slip)"},
      {"engine_torque_max", "rising to the 85 Nm plateau at 3000-4500 rpm, 52 kW rated power at 6000 rpm"},
      {"engine_fuel_map", "Willans model, LHV 43 MJ/kg, friction 1.4 bar at 2000 rpm, indicated efficiency peak 40.5 % at 2500 rpm, enrichment above 90 % load"},
      {"fuel_density", "0.745 kg/l (gasoline)"},
      {"coupler_ratio", "1 (e-machine on the gearbox input shaft)"},
      {"e_machine_speed_max", "1000 rad/s (about 9550 rpm)"},
      {"e_machine_limits", "200 Nm up to the 150 rad/s base speed, then 30 kW constant power; generator limits symmetric"},
      {"e_machine_efficiency", "loss model (copper, iron, windage, constant), 94 % peak, floored at 50 % at light load"},
      {"battery_cells", "80 NMC cells in series, 3.69 V at half charge"},
      {"battery_resistance", "2.5 mOhm per cell at mid charge, rising at low charge; same in charge and discharge"},
      {"battery_current_limits", "+150 A discharge, -150 A charge"},
  });
  return v;
}

}  // namespace hevdp
