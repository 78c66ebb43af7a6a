// The paper's four strategies: fuel-optimal and one driveability penalty at a time.
#pragma once

#include <string>
#include <vector>

#include "p2_params.hpp"

namespace hevdp {

// The driveability target each penalised strategy is tuned to (p2_tuning.hpp
// syntax). b and c are the paper's. The paper's d target, an average reserve
// of 65 %, is already met by our fuel-optimal strategy (69 %), so d asks for
// the lift the paper's d achieved over its fuel-optimal run: 58.3 % -> 65.8 %,
// 7.5 points.
struct StudyTargets {
  std::string gear = "gear_shifts_per_min<1";
  std::string start = "engine_starts_per_min<0.67";
  std::string reserve = "torque_reserve_mean>=fuel_optimal+0.075";
};

// The factors (g) that `hevdp study --tune-penalties` (equivalently
// `hevdp tune` with each target) finds on the Artemis mission with the
// default vehicle and grids, written to the last bit (bisection midpoints),
// so that tests/artemis_study_test.cpp can check that tuning reproduces them.
struct StudyFactors {
  double gear_g = 0.2375;
  double start_g = 5.100000000000001;
  double reserve_g = 6.6000000000000005;
};

struct Strategy {
  std::string name;   // fuel_optimal, gear_shift_penalty, engine_start_penalty, torque_reserve_penalty
  std::string label;  // as in the paper's tables
  Penalties penalties;
  std::string target;  // the driveability target its factor is tuned to, or empty
};

std::vector<Strategy> paper_strategies(const StudyFactors& factors, const StudyTargets& targets = {});

}  // namespace hevdp
