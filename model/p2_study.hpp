// The paper's four strategies: fuel-optimal and one driveability penalty at a time.
#pragma once

#include <string>
#include <vector>

#include "p2_params.hpp"

namespace hevdp {

struct Strategy {
  std::string name;   // fuel_optimal, gear_shift_penalty, engine_start_penalty, torque_reserve_penalty
  std::string label;  // as in the paper's tables
  Penalties penalties;
  std::string target;  // the paper's driveability target, or empty
};

// Factors (g) that meet the paper's targets on the Artemis mission with the
// default vehicle and grids; found by the sweeps recorded in docs/study.md.
struct StudyFactors {
  double gear_g = 0.3;
  double start_g = 8.0;
  double reserve_g = 1.0;
};

std::vector<Strategy> paper_strategies(const StudyFactors& factors);

}  // namespace hevdp
