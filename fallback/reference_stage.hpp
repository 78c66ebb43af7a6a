// The scalar reference stage over the full state x control grid: the
// definition every other backend must reproduce bit for bit; its OpenCL twin
// is kernels/reference_stage.cl. Scalar per (state, control) pair; states are
// spread over OpenMP threads. Generic in the model, whose shared-header
// functions come in as the template argument (fallback/shared_header_model.hpp).
#pragma once

#include <vector>

#include "fallback/prepared_controls.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"

namespace hevdp::dp {

// Every state's values and state intermediates, the prepared controls and a policy row.
inline StageBytes reference_stage_bytes(const ProblemShape& shape, const Model& model) {
  const std::size_t s = static_cast<std::size_t>(shape.n_states());
  return {sizeof(dp_real) * s * (DP_MAX_DIMS + model.n_state_intermediate()) + prepared_controls_bytes(shape, model) +
              sizeof(uint32_t) * s,
          0, 0};
}

template <class Functions>
class ReferenceStage : public BellmanStage {
 public:
  // The stage refers to the problem (its params change in place between
  // solves, params_changed): a temporary would dangle.
  explicit ReferenceStage(const Problem&& problem) = delete;
  explicit ReferenceStage(const Problem& problem)
      : problem_(problem),
        grid_(problem.states.to_shared()),
        controls_(problem.controls),
        states_(static_cast<std::size_t>(grid_.n_states) * DP_MAX_DIMS),
        sinter_(static_cast<std::size_t>(grid_.n_states) * Functions::kStateIntermediate) {
    for (int s = 0; s < grid_.n_states; ++s) dp_state_values(&grid_, s, &states_[static_cast<std::size_t>(s) * DP_MAX_DIMS]);
    params_changed();
  }

  // States and their state-only intermediates do not change between stages.
  void params_changed() override {
    for (int s = 0; s < grid_.n_states; ++s)
      Functions::prepare_state(problem_.params.data(), &states_[static_cast<std::size_t>(s) * DP_MAX_DIMS],
                               &sinter_[static_cast<std::size_t>(s) * Functions::kStateIntermediate]);
  }

  std::string backend_name() const override { return "reference"; }
  std::string device_name() const override { return "scalar full-grid reference"; }
  StageKind kind() const override { return StageKind::reference; }
  StageBytes bytes(const ProblemShape& shape, const Model& model) const override {
    return reference_stage_bytes(shape, model);
  }

  void run(int stage, const StageRows& rows) override {
    const dp_real* params = problem_.params.data();
    const dp_real* exo = problem_.exo_at(stage);
    controls_.prepare(params, exo);
    const int nc = controls_.size();
    constexpr int nsi = Functions::kStateIntermediate;
    // States are independent, so threads change nothing in the result bits.
    // A stage on a fine grid can take seconds here: a stop skips the states
    // left, whose rows the caller then drops (BellmanStage::run_backward).
#pragma omp parallel for schedule(static)
    for (int s = 0; s < grid_.n_states; ++s) {
      if (stop_requested(stop_)) continue;
      dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
      const dp_real* x = &states_[static_cast<std::size_t>(s) * DP_MAX_DIMS];
      const dp_real* sinter = &sinter_[static_cast<std::size_t>(s) * nsi];
      dp_candidate best = dp_no_candidate();
      dp_real least_violation = INFINITY;
      for (int c = 0; c < nc; ++c) {
        dp_real violation;
        const dp_real before = controls_.evaluate(params, exo, c, sinter, x, grid_, rows, x_next, &violation);
        least_violation = dp_least(least_violation, violation);
        dp_offer_candidate(&best, violation, before, c, Functions::memory_penalty(params, x, x_next));
      }
      rows.cost_to_go[s] = best.total;
      rows.violation[s] = least_violation;
      rows.policy[s] = static_cast<uint32_t>(best.control);
    }
  }

 private:
  const Problem& problem_;
  dp_state_grid grid_;
  PreparedControls<Functions> controls_;
  std::vector<dp_real> states_;  // DP_MAX_DIMS values per state
  std::vector<dp_real> sinter_;
};

}  // namespace hevdp::dp
