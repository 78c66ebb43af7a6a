// The thesis's evaluation of a control sequence (PublishedEvaluation): host
// arithmetic for a report, not part of the DP, so exp() is fine here.
#include <cmath>

#include "model/shev/shev_driveline.hpp"
#include "model/shev/shev_physics.h"
#include "model/shev/shev_solve.hpp"

namespace hevdp::shev {
namespace {

struct State {
  double soc, temperature_C;
};

}  // namespace

PublishedEvaluation published_evaluation(const ShevData& data, const ShevOptions& options,
                                         const std::vector<double>& u) {
  ShevOptions plain = options;
  plain.published_ocv_quirk = false;
  plain.current_limits = false;  // the re-simulation applies none
  const std::vector<dp_real> p = pack_shev_params(data, plain);
  const std::vector<double> motor_W = motor_power_profile_W(data);
  const bool two_state = has_temperature_state(options);
  const double soc_per_As = p[SHEV_SOC_PER_AMPERE_STEP] / p[SHEV_DT_S];
  const double fixed_T = data.temperature_base_C;
  // The derivatives at time t (s) for a control u held over the step.
  auto derivative = [&](double t, const State& x, double control) {
    const std::size_t k = std::min(static_cast<std::size_t>(t), motor_W.size() - 2);
    const double w = t - static_cast<double>(k);
    const double power_W = motor_W[k] + w * (motor_W[k + 1] - motor_W[k]) - control * p[SHEV_GEN_POWER_MAX_W];
    const double temperature = two_state ? x.temperature_C : fixed_T;
    const double r = shev_resistance_ohm(p.data(), temperature);
    const double v = shev_ocv_V(p.data(), x.soc);
    const double current = (v - std::sqrt(v * v - 4 * r * power_W)) / (2 * r);
    double dsoc = -current * soc_per_As;
    if (!two_state)
      dsoc *= 1 / (1 + std::exp(-400 * (data.soc_hi - x.soc))) * 1 / (1 + std::exp(-400 * (x.soc - data.soc_lo)));
    const double dT = two_state ? (p[SHEV_HEAT_TRANSFER_W_PER_K] * (p[SHEV_AMBIENT_C] - temperature) + r * current * current) /
                                      data.heat_capacity_J_per_K
                                : 0.0;
    return State{dsoc, dT};
  };
  auto axpy = [](const State& x, double h, const State& k) { return State{x.soc + h * k.soc, x.temperature_C + h * k.temperature_C}; };
  State x{data.soc_init, two_state ? data.temperature_init_two_state_C : fixed_T};
  const double h = p[SHEV_DT_S];
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    // Kutta's 3/8 rule (the published code's 'rk4').
    const State k1 = derivative(t, x, u[k]);
    const State k2 = derivative(t + h / 3, axpy(x, h / 3, k1), u[k]);
    const State k3 = derivative(t + 2 * h / 3, State{x.soc + h * (-k1.soc / 3 + k2.soc),
                                                      x.temperature_C + h * (-k1.temperature_C / 3 + k2.temperature_C)},
                                u[k]);
    const State k4 = derivative(t + h, State{x.soc + h * (k1.soc - k2.soc + k3.soc),
                                             x.temperature_C + h * (k1.temperature_C - k2.temperature_C + k3.temperature_C)},
                                u[k]);
    x.soc += h * (k1.soc + 3 * k2.soc + 3 * k3.soc + k4.soc) / 8;
    x.temperature_C += h * (k1.temperature_C + 3 * k2.temperature_C + 3 * k3.temperature_C + k4.temperature_C) / 8;
  }
  // Trapezoidal rule over the time nodes, u = 0 at the last.
  double fuel_g = 0;
  for (std::size_t n = 0; n <= u.size(); ++n) {
    const double rate = shev_fuel_rate_g_per_s(p.data(), n < u.size() ? u[n] : 0.0);
    fuel_g += (n == 0 || n == u.size() ? 0.5 : 1.0) * rate * h;
  }
  return {fuel_g, x.soc, x.temperature_C};
}

}  // namespace hevdp::shev
