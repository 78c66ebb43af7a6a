#include "p2_study.hpp"

namespace hevdp {

std::vector<Strategy> paper_strategies(const StudyFactors& f) {
  return {
      {"fuel_optimal", "a) fuel-optimal", {0, 0, 0}, ""},
      {"gear_shift_penalty", "b) gear shift penalty", {f.gear_g, 0, 0}, "gear_shifts_per_min < 1"},
      {"engine_start_penalty", "c) engine start penalty", {0, f.start_g, 0}, "engine_starts_per_min < 0.67"},
      {"torque_reserve_penalty", "d) torque reserve penalty", {0, 0, f.reserve_g}, "torque_reserve_mean >= 0.65"},
  };
}

}  // namespace hevdp
