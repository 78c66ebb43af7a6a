#include "host/dp_reach_cone.hpp"

#include <chrono>

namespace hevdp::dp {

ReachCone::ReachCone(const Problem& problem, const Model& model)
    : problem_(problem), model_(model), grid_(problem.states.to_shared()), u_(problem.controls.flat_values()) {}

StagePairs ReachCone::pairs_at(int k, std::vector<dp_real>& inter) const {
  const int nu = problem_.controls.n_dims();
  const int nc = static_cast<int>(problem_.controls.n_controls());
  const int ni = model_.n_intermediate();
  inter.resize(static_cast<std::size_t>(nc) * ni);
  for (int c = 0; c < nc; ++c)
    model_.prepare_control(problem_.params.data(), problem_.exo_at(k), &u_[static_cast<std::size_t>(c) * nu],
                           &inter[static_cast<std::size_t>(c) * ni]);
  return {problem_, model_, grid_, k, u_.data(), inter.data()};
}

// A grid state's values and intermediates, as the reference stage makes them.
void ReachCone::state_at(long long flat, dp_real* x, dp_real* sinter) const {
  dp_state_values(&grid_, static_cast<int>(flat), x);
  model_.prepare_state(problem_.params.data(), x, sinter);
}

bool ReachCone::build(int first_stage, const NodeBox& first_box, int last_stage, int margin, const dp_real* next_cost,
                      const dp_real* next_violation, dp_real* cost_to_go, dp_real* violation, int first_row,
                      double budget_seconds) {
  const auto start = std::chrono::steady_clock::now();
  const auto over_budget = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > budget_seconds;
  };
  boxes_.assign(1, first_box);
  first_stage_ = first_stage;
  ++builds_;
  std::vector<dp_real> inter;
  for (int k = first_stage; k < last_stage; ++k) {
    if (over_budget()) {
      boxes_.clear();
      return false;
    }
    const StagePairs pairs = pairs_at(k, inter);
    const NodeBox& from = boxes_.back();
    const long long n = from.n_states();
    NodeBox next = NodeBox::empty(grid_.n_dims);
#pragma omp parallel
    {
      NodeBox mine = NodeBox::empty(grid_.n_dims);
#pragma omp for schedule(static) nowait
      for (long long i = 0; i < n; ++i) {
        dp_real xs[DP_MAX_DIMS], sinter[DP_MAX_STATE_INTERMEDIATE];
        state_at(from.flat_state(grid_, i), xs, sinter);
        include_loads(pairs, xs, sinter, mine);
      }
#pragma omp critical
      next.include(mine);
    }
    next.widen(grid_, margin);
    boxes_.push_back(next);
  }
  // Last to first, each stage from the rows of the one after.
  const long long n_states = problem_.states.n_states();
  for (int k = last_stage; k >= first_stage; --k) {
    if (over_budget()) {
      boxes_.clear();
      return false;
    }
    const StagePairs pairs = pairs_at(k, inter);
    const dp_real* cost_next = k == last_stage ? next_cost : cost_to_go + (k + 1 - first_row) * n_states;
    const dp_real* violation_next = k == last_stage ? next_violation : violation + (k + 1 - first_row) * n_states;
    dp_real* cost_out = cost_to_go + (k - first_row) * n_states;
    dp_real* violation_out = violation + (k - first_row) * n_states;
    const NodeBox& box = box_at(k);
    const long long n = box.n_states();
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < n; ++i) {
      dp_real xs[DP_MAX_DIMS], sinter[DP_MAX_STATE_INTERMEDIATE];
      const long long flat = box.flat_state(grid_, i);
      state_at(flat, xs, sinter);
      const StateBest b = bellman_at_state(pairs, xs, sinter, cost_next, violation_next);
      cost_out[flat] = b.best.total;
      violation_out[flat] = b.least_violation;
    }
    state_stages_ += n;
  }
  return true;
}

}  // namespace hevdp::dp
