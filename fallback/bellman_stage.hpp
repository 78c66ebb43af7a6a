// The scalar reference Bellman stage over the full state x control grid: the
// definition every other backend must reproduce bit for bit. Scalar per
// (state, control) pair; states are spread over OpenMP threads. Generic in the
// model, whose shared-header functions come in as the template argument
// (see SharedHeaderModel below).
#pragma once

#include <vector>

#include "host/dp_model.hpp"
#include "fallback/prepared_controls.hpp"
#include "host/dp_problem.hpp"
#include "fallback/structure_aware_stage.hpp"
#include "host/dp_solver.hpp"

namespace hevdp::dp {

template <class Functions>
class ReferenceBellmanStage : public BellmanStage {
 public:
  explicit ReferenceBellmanStage(const Problem& problem)
      : problem_(problem),
        grid_(problem.states.to_shared()),
        controls_(problem.controls),
        states_(static_cast<std::size_t>(grid_.n_states) * DP_MAX_DIMS),
        sinter_(static_cast<std::size_t>(grid_.n_states) * Functions::kStateIntermediate) {
    for (int s = 0; s < grid_.n_states; ++s) {
      dp_real* x = &states_[static_cast<std::size_t>(s) * DP_MAX_DIMS];
      for (int d = 0; d < grid_.n_dims; ++d) x[d] = dp_state_value(&grid_, d, dp_state_index(&grid_, s, d));
    }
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

  void run(int stage, const StageRows& rows) override {
    const dp_real* params = problem_.params.data();
    const dp_real* exo = problem_.exo_at(stage);
    controls_.prepare(params, exo);
    const int nc = controls_.size();
    constexpr int nsi = Functions::kStateIntermediate;
    // States are independent, so threads change nothing in the result bits.
#pragma omp parallel for schedule(static)
    for (int s = 0; s < grid_.n_states; ++s) {
      dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
      const dp_real* x = &states_[static_cast<std::size_t>(s) * DP_MAX_DIMS];
      const dp_real* sinter = &sinter_[static_cast<std::size_t>(s) * nsi];
      dp_candidate best = dp_no_candidate();
      dp_real least_violation = INFINITY;
      for (int c = 0; c < nc; ++c) {
        const dp_real cost = Functions::transition(params, exo, controls_.inter(c), sinter, x, controls_.u(c), x_next);
        dp_real violation;
        const dp_real before =
            dp_evaluate_pair(cost, &grid_, rows.cost_to_go_next, rows.violation_next, x_next, &violation);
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

// The struct of static functions that SharedHeaderModel adapts, for a model
// whose shared header names its four functions PREFIX_prepare_control,
// PREFIX_prepare_state, PREFIX_transition and PREFIX_memory_penalty, with
// `header` the header's file name and `embedded` a function returning its
// text (hevdp_embed_sources). A model with the line form writes its struct
// by hand (model/p2_model.hpp).
#define HEVDP_SHARED_HEADER_FUNCTIONS(Struct, PREFIX, n_intermediate, n_state_intermediate, header, embedded)        \
  struct Struct {                                                                                                   \
    static ::hevdp::dp::KernelSource kernel_source() { return {header, embedded()}; }                              \
    static constexpr const char* kName = #PREFIX;                                                                   \
    static constexpr int kIntermediate = n_intermediate;                                                            \
    static constexpr int kStateIntermediate = n_state_intermediate;                                                 \
    static void prepare_control(const dp_real* p, const dp_real* e, const dp_real* u, dp_real* i) {                  \
      PREFIX##_prepare_control(p, e, u, i);                                                                         \
    }                                                                                                               \
    static void prepare_state(const dp_real* p, const dp_real* x, dp_real* s) { PREFIX##_prepare_state(p, x, s); }   \
    static dp_real transition(const dp_real* p, const dp_real* e, const dp_real* i, const dp_real* s,                \
                              const dp_real* x, const dp_real* u, dp_real* xn) {                                    \
      return PREFIX##_transition(p, e, i, s, x, u, xn);                                                             \
    }                                                                                                               \
    static dp_real memory_penalty(const dp_real* p, const dp_real* x, const dp_real* xn) {                           \
      return PREFIX##_memory_penalty(p, x, xn);                                                                     \
    }                                                                                                               \
  }

template <class Functions>
class SharedHeaderModel : public Model {
  static_assert(Functions::kIntermediate <= DP_MAX_INTERMEDIATE, "too many intermediates");
  static_assert(Functions::kStateIntermediate <= DP_MAX_STATE_INTERMEDIATE, "too many state intermediates");

 public:
  std::string name() const override { return Functions::kName; }
  KernelSource kernel_source() const override { return Functions::kernel_source(); }
  bool has_line_form() const override { return HasLineForm<Functions>::value; }
  KernelSource line_lanes_source() const override {
    if constexpr (HasLineForm<Functions>::value) return Functions::line_lanes_source();
    return {};
  }
  int n_intermediate() const override { return Functions::kIntermediate; }
  void prepare_control(const dp_real* params, const dp_real* exo, const dp_real* u, dp_real* inter) const override {
    Functions::prepare_control(params, exo, u, inter);
  }
  int n_state_intermediate() const override { return Functions::kStateIntermediate; }
  void prepare_state(const dp_real* params, const dp_real* x, dp_real* sinter) const override {
    Functions::prepare_state(params, x, sinter);
  }
  dp_real transition(const dp_real* params, const dp_real* exo, const dp_real* inter, const dp_real* sinter,
                     const dp_real* x, const dp_real* u, dp_real* x_next) const override {
    return Functions::transition(params, exo, inter, sinter, x, u, x_next);
  }
  dp_real memory_penalty(const dp_real* params, const dp_real* x, const dp_real* x_next) const override {
    return Functions::memory_penalty(params, x, x_next);
  }
  std::unique_ptr<BellmanStage> make_reference_stage(const Problem& problem) const override {
    return std::make_unique<ReferenceBellmanStage<Functions>>(problem);
  }
  std::unique_ptr<BellmanStage> make_structure_aware_stage(const Problem& problem) const override {
    return std::make_unique<StructureAwareBellmanStage<Functions>>(problem);
  }
};

}  // namespace hevdp::dp
