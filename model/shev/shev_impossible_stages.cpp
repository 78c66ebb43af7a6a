#include "model/shev/shev_impossible_stages.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "host/dp_solver.hpp"
#include "host/input_error.hpp"
#include "model/shev/shev_physics.h"

namespace hevdp::shev {

void refuse_impossible_stages(const dp::Problem& problem, const dp::Model& model, const ShevData& data,
                              const ShevOptions& options) {
  const std::vector<int> impossible = dp::FeasibilityCheck(problem, model).stages_without_feasible_control();
  if (impossible.empty()) return;
  constexpr std::size_t kListed = 8;
  std::string steps;
  for (std::size_t i = 0; i < impossible.size() && i < kListed; ++i) {
    const int k = impossible[i];
    steps += fmt::format("\n  t = {:g} s: {:.1f} km/h, {:+.2f} m/s2, e-machine {:.1f} kW", data.cycle_time_s[k],
                         data.cycle_speed_mps[k] * 3.6, data.cycle_accel_mps2[k],
                         problem.exo_at(k)[SHEV_EXO_MOTOR_POWER_W] / 1000);
  }
  if (impossible.size() > kListed) steps += fmt::format("\n  and {} more", impossible.size() - kListed);
  const std::vector<double> u = options.u_grid.values();
  InputError::About about{{"u_grid"}, data.cycle_file, 0};
  const std::string where = data.cycle_file.empty() ? "cycle " + data.cycle_name : data.cycle_file;
  std::string limits;
  if (options.current_limits) {
    about.fields.push_back("battery_current_limits");
    limits = fmt::format(", and {{battery_current_limits}} keeps the current within +-{:g} A", data.current_limit_A);
  }
  throw InputError(about, fmt::format("{}: {} step(s) ask the battery for more power than it can deliver or take at "
                                      "any state of the grid, whatever the gen-set supplies (no control is feasible "
                                      "there, so no grid can solve the cycle):{}\nwith {{u_grid}} {} the gen-set "
                                      "supplies {:.1f} to {:.1f} kW{}",
                                      where, impossible.size(), steps, options.u_grid.to_string(),
                                      u.front() * data.gen_power_max_W / 1000, u.back() * data.gen_power_max_W / 1000,
                                      limits));
}

}  // namespace hevdp::shev
