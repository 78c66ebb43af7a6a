#include "model/shev/shev_driveline.hpp"

#include <cstddef>

namespace hevdp::shev {
namespace {

// The interval [x[i], x[i+1]] that holds v (the first or last past the ends) and v's weight in it.
std::size_t interval(const std::vector<double>& x, double v, double* weight) {
  std::size_t i = 0;
  while (i + 2 < x.size() && v >= x[i + 1]) ++i;
  *weight = (v - x[i]) / (x[i + 1] - x[i]);
  return i;
}

}  // namespace

double motor_efficiency(const ShevData& d, double speed_rad_per_s, double torque_Nm) {
  double ws, wt;
  const std::size_t i = interval(d.eff_speed_rad_per_s, speed_rad_per_s, &ws);
  const std::size_t j = interval(d.eff_torque_Nm, torque_Nm, &wt);
  const std::size_t nt = d.eff_torque_Nm.size();
  auto at = [&](std::size_t a, std::size_t b) { return d.efficiency[a * nt + b]; };
  const double low = at(i, j) + wt * (at(i, j + 1) - at(i, j));
  const double high = at(i + 1, j) + wt * (at(i + 1, j + 1) - at(i + 1, j));
  return low + ws * (high - low);
}

MotorOperatingPoint motor_operating_point(const ShevData& d, double v, double a) {
  MotorOperatingPoint op;
  const double force_N = v != 0 ? d.f0_N + d.f1_N_per_mps * v + d.f2_N_per_mps2 * v * v + d.mass_kg * a : 0.0;
  op.wheel_torque_Nm = force_N * d.wheel_radius_m;
  op.torque_Nm = op.wheel_torque_Nm >= 0 ? op.wheel_torque_Nm / d.final_drive_ratio
                                         : d.brake_factor * op.wheel_torque_Nm / d.final_drive_ratio;
  op.speed_rad_per_s = v / d.wheel_radius_m * d.final_drive_ratio;
  op.efficiency = motor_efficiency(d, op.speed_rad_per_s, op.torque_Nm);
  op.electric_power_W = op.efficiency * op.speed_rad_per_s * op.torque_Nm;
  return op;
}

std::vector<double> motor_power_profile_W(const ShevData& d) {
  std::vector<double> p(d.cycle_speed_mps.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    p[k] = motor_operating_point(d, d.cycle_speed_mps[k], d.cycle_accel_mps2[k]).electric_power_W;
  return p;
}

}  // namespace hevdp::shev
