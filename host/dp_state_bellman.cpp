#include "host/dp_state_bellman.hpp"

namespace hevdp::dp {

StateBest bellman_at_state(const StagePairs& pairs, const dp_real* x, const dp_real* sinter,
                           const dp_real* cost_to_go_next, const dp_real* violation_next) {
  const dp_real* params = pairs.problem.params.data();
  const dp_real* exo = pairs.problem.exo_at(pairs.stage);
  const int nu = pairs.problem.controls.n_dims();
  const int nc = static_cast<int>(pairs.problem.controls.n_controls());
  const int ni = pairs.model.n_intermediate();
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  StateBest r{dp_no_candidate(), INFINITY};
  for (int c = 0; c < nc; ++c) {
    const dp_real cost = pairs.model.transition(params, exo, pairs.inter + c * ni, sinter, x, pairs.u + c * nu, x_next);
    dp_real violation;
    const dp_real before = dp_evaluate_pair(cost, &pairs.grid, cost_to_go_next, violation_next, x_next, &violation);
    // An infinite part before the memory penalty has an infinite violation
    // and never wins (dp_better): most pairs of most stages, skipped.
    if (!(before < INFINITY)) continue;
    r.least_violation = dp_least(r.least_violation, violation);
    dp_offer_candidate(&r.best, violation, before, c, pairs.model.memory_penalty(params, x, x_next));
  }
  return r;
}

void include_loads(const StagePairs& pairs, const dp_real* x, const dp_real* sinter, NodeBox& box) {
  const dp_real* params = pairs.problem.params.data();
  const dp_real* exo = pairs.problem.exo_at(pairs.stage);
  const int nu = pairs.problem.controls.n_dims();
  const int nc = static_cast<int>(pairs.problem.controls.n_controls());
  const int ni = pairs.model.n_intermediate();
  const dp_state_grid& g = pairs.grid;
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  for (int c = 0; c < nc; ++c) {
    const dp_real cost = pairs.model.transition(params, exo, pairs.inter + c * ni, sinter, x, pairs.u + c * nu, x_next);
    if (!(cost < INFINITY)) continue;
    dp_location loc;
    dp_locate(&g, x_next, &loc);
    if (!loc.valid) continue;
    for (int d = 0; d < g.n_dims; ++d) {
      const int i = loc.index[d];
      box.include_node(d, i);
      if (g.kind[d] == DP_CONTINUOUS) box.include_node(d, i + 1 < g.size[d] ? i + 1 : i);
    }
  }
}

}  // namespace hevdp::dp
