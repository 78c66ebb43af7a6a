// The tiny integrator model (integrator_model.h) bound to the DP engine, and
// a problem on it whose transitions all land on grid nodes.
#pragma once

#include "fallback/shared_header_model.hpp"
#include "integrator_model.h"

#include <vector>

const char* hevdp_embedded_integrator_model_h();

namespace hevdp::dp {

HEVDP_SHARED_HEADER_FUNCTIONS(IntegratorFunctions, integrator, INTEGRATOR_N_INTERMEDIATE,
                              INTEGRATOR_N_STATE_INTERMEDIATE, "integrator_model.h",
                              hevdp_embedded_integrator_model_h);
using IntegratorModel = SharedHeaderModel<IntegratorFunctions>;

// Positions -4..4, controls -2..2, terminal window |x| <= 1.
inline Problem integrator_problem(std::vector<dp_real> disturbance, double switch_cost) {
  Problem p;
  p.states.add_continuous("position", {-4.0, 1.0, 4.0});
  p.states.add_discrete("moving", 2, /*memory=*/true);
  p.controls.add("step", {-2, -1, 0, 1, 2});
  p.n_stages = static_cast<int>(disturbance.size());
  p.n_exo = 1;
  p.exo = disturbance;
  p.params = {1.0, 0.5, switch_cost};
  const dp_state_grid g = p.states.to_shared();
  for (int s = 0; s < g.n_states; ++s) {
    const double x = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    p.terminal_cost.push_back(x >= -1 && x <= 1 ? 0.0 : INFINITY);
  }
  return p;
}

}  // namespace hevdp::dp
