// The Bellman stage that exploits the memory dimensions (dp_common.h): each
// (non-memory state, control) pair is evaluated once, the best pair is kept
// per next memory value, and the memory penalties are added per state. With
// the candidate order of dp_is_better this gives the full-grid reference's
// cost-to-go and policy bit for bit (tests/structure_aware_test.cpp), at a
// fraction of the work: the p2 problem evaluates 10x fewer pairs.
#pragma once

#include <memory>
#include <type_traits>
#include <vector>

#include "fallback/line_stage.hpp"
#include "fallback/prepared_controls.hpp"
#include "host/dp_memory_layout.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"

namespace hevdp::dp {

template <class F, class = void>
struct HasLineForm : std::false_type {};
template <class F>
struct HasLineForm<F, std::enable_if_t<F::kLineForm>> : std::true_type {};

template <class Functions>
class StructureAwareBellmanStage : public BellmanStage {
 public:
  // isa: the instruction set of the line-form loops (the widest the CPU has
  // by default); every choice gives the same bits.
  explicit StructureAwareBellmanStage(const Problem& problem, line::Isa isa = line::best_isa())
      : problem_(problem),
        grid_(problem.states.to_shared()),
        controls_(problem.controls),
        layout_(problem.states),
        sinter_(layout_.base_states.size() * Functions::kStateIntermediate),
        isa_(isa) {
    params_changed();
  }

  // The transition and the state intermediates do not read memory
  // dimensions, so one base state stands for all its memory combinations.
  // The line stage copies them and tabulates the memory penalties, which
  // read the penalty factors: it is built anew.
  void params_changed() override {
    for (size_t b = 0; b < layout_.base_states.size(); ++b)
      Functions::prepare_state(problem_.params.data(), &layout_.base_values[b * DP_MAX_DIMS],
                               &sinter_[b * Functions::kStateIntermediate]);
    if constexpr (HasLineForm<Functions>::value) {
      const int line_dim = LineStage<Functions>::line_dimension(problem_);
      if (line_dim >= 0) line_ = std::make_unique<LineStage<Functions>>(problem_, layout_, sinter_, line_dim, isa_);
    }
  }

  void run_backward(Solution& solution, const Progress& progress) override {
    if constexpr (HasLineForm<Functions>::value) {
      if (line_) return line_->run_backward(controls_, solution, progress);
    }
    BellmanStage::run_backward(solution, progress);
  }

  std::string backend_name() const override { return "cpu"; }
  std::string device_name() const override { return "structure-aware CPU"; }

  void run(int stage, const dp_real* cost_to_go_next, dp_real* cost_to_go, uint32_t* policy) override {
    const dp_real* params = problem_.params.data();
    const dp_real* exo = problem_.exo_at(stage);
    constexpr int nsi = Functions::kStateIntermediate;
    controls_.prepare(params, exo);
    if constexpr (HasLineForm<Functions>::value) {
      if (line_) return line_->run(controls_, cost_to_go_next, cost_to_go, policy);
    }
    const int nc = controls_.size();
    const int n_base = static_cast<int>(layout_.base_states.size());
#pragma omp parallel
    {
      std::vector<Group> groups(layout_.n_groups);
#pragma omp for schedule(static)
      for (int b = 0; b < n_base; ++b) {
        const dp_real* x = &layout_.base_values[static_cast<std::size_t>(b) * DP_MAX_DIMS];
        const dp_real* sinter = &sinter_[static_cast<std::size_t>(b) * nsi];
        for (Group& g : groups) g = Group{};
        dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
        for (int c = 0; c < nc; ++c) {
          const dp_real cost = Functions::transition(params, exo, controls_.inter(c), sinter, x, controls_.u(c), x_next);
          const dp_real before = dp_total_cost(cost, &grid_, cost_to_go_next, x_next);
          if (!(before < INFINITY)) continue;
          Group& g = groups[layout_.group_of(x_next)];
          if (before < g.before_memory) {  // strict: the lowest index among equals
            g.before_memory = before;
            g.control = c;
            for (int d = 0; d < DP_MAX_DIMS; ++d) g.x_next[d] = x_next[d];
          }
        }
        dp_real xm[DP_MAX_DIMS];
        for (int m = 0; m < layout_.n_groups; ++m) {
          for (int d = 0; d < DP_MAX_DIMS; ++d) xm[d] = x[d];
          layout_.set_memory_values(m, grid_, xm);
          dp_candidate best = dp_no_candidate();
          for (const Group& g : groups) {
            if (!(g.before_memory < INFINITY)) continue;
            const dp_real total = dp_add_memory_penalty(g.before_memory, Functions::memory_penalty(params, xm, g.x_next));
            if (dp_is_better(total, g.before_memory, g.control, &best)) dp_take(&best, total, g.before_memory, g.control);
          }
          const int s = layout_.base_states[b] + layout_.offsets[m];
          cost_to_go[s] = best.total;
          policy[s] = static_cast<uint32_t>(best.control);
        }
      }
    }
  }

 private:
  struct Group {
    dp_real before_memory = INFINITY;
    int control = 0;
    dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  };

  const Problem& problem_;
  dp_state_grid grid_;
  PreparedControls<Functions> controls_;
  MemoryLayout layout_;
  std::vector<dp_real> sinter_;  // per base state
  line::Isa isa_;
  std::unique_ptr<LineStage<Functions>> line_;  // when the model and the grid have the line form
};

}  // namespace hevdp::dp
