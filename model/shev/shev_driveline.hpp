// The series hybrid's backward-facing driveline (docs/shev.md): the
// e-machine's electric power at each cycle sample, the DP's exogenous input.
// Host-side and computed once per mission, so plain C++: every backend reads
// the same array.
#pragma once

#include <vector>

#include "model/shev/shev_data.hpp"

namespace hevdp::shev {

struct MotorOperatingPoint {
  double wheel_torque_Nm = 0;
  double speed_rad_per_s = 0;
  double torque_Nm = 0;
  double efficiency = 0;
  double electric_power_W = 0;
};

// At one speed and acceleration: road load (none at standstill), the final
// drive, the e-machine's share of braking, and the efficiency map applied in
// both directions, as the published code does (P_m = eta w T).
MotorOperatingPoint motor_operating_point(const ShevData& data, double speed_mps, double accel_mps2);

// One per cycle sample.
std::vector<double> motor_power_profile_W(const ShevData& data);

// Bilinear interpolation of the efficiency map with linear extrapolation.
double motor_efficiency(const ShevData& data, double speed_rad_per_s, double torque_Nm);

}  // namespace hevdp::shev
