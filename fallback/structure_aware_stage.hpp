// The Bellman stage that exploits the memory dimensions (dp_common.h): each
// (non-memory state, control) pair is evaluated once, the best pair is kept
// per next memory value, and the memory penalties are added per state. With
// the candidate order of dp_is_better this gives the full-grid reference's
// cost-to-go and policy bit for bit (tests/structure_aware_test.cpp), at a
// fraction of the work: the p2 problem evaluates 10x fewer pairs.
#pragma once

#include <omp.h>

#include <type_traits>
#include <vector>

#include "fallback/line_lanes.hpp"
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
    // The transition and the state intermediates do not read memory
    // dimensions, so one base state stands for all its memory combinations.
    for (size_t b = 0; b < layout_.base_states.size(); ++b)
      Functions::prepare_state(problem.params.data(), &layout_.base_values[b * DP_MAX_DIMS],
                               &sinter_[b * Functions::kStateIntermediate]);
    if constexpr (HasLineForm<Functions>::value) prepare_line();
  }

  std::string backend_name() const override { return "cpu"; }
  std::string device_name() const override { return "structure-aware CPU"; }

  void run(int stage, const dp_real* cost_to_go_next, dp_real* cost_to_go, uint32_t* policy) override {
    const dp_real* params = problem_.params.data();
    const dp_real* exo = problem_.exo_at(stage);
    constexpr int nsi = Functions::kStateIntermediate;
    controls_.prepare(params, exo);
    if constexpr (HasLineForm<Functions>::value) {
      if (line_dim_ >= 0) return run_line(cost_to_go_next, cost_to_go, policy);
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
  static constexpr int kLanes = line::kLanes;

  // The line form applies when the only non-memory dimension is continuous.
  void prepare_line() {
    const auto& dims = problem_.states.dims();
    int line_dim = -1;
    for (int d = 0; d < grid_.n_dims; ++d) {
      if (dims[d].memory) continue;
      if (line_dim >= 0 || grid_.kind[d] != DP_CONTINUOUS || grid_.size[d] < 2) return;
      line_dim = d;
    }
    if (line_dim < 0) return;
    line_dim_ = line_dim;
    constexpr int nsi = Functions::kStateIntermediate;
    const int n_base = static_cast<int>(layout_.base_states.size());
    const int padded = (n_base + kLanes - 1) / kLanes * kLanes;
    line_x_.resize(padded);
    line_sinter_.resize(static_cast<std::size_t>(padded) * nsi);
    for (int b = 0; b < padded; ++b) {
      const int from = b < n_base ? b : n_base - 1;
      line_x_[b] = layout_.base_values[static_cast<std::size_t>(from) * DP_MAX_DIMS + line_dim];
      for (int k = 0; k < nsi; ++k) line_sinter_[static_cast<std::size_t>(b) * nsi + k] = sinter_[static_cast<std::size_t>(from) * nsi + k];
    }
    // The memory penalty reads only memory dimensions (dp_common.h), so it is
    // one number per (memory combination, group).
    const int ng = layout_.n_groups;
    penalty_.resize(static_cast<std::size_t>(ng) * ng);
    dp_real xm[DP_MAX_DIMS];
    dp_real xk[DP_MAX_DIMS];
    for (int m = 0; m < ng; ++m)
      for (int k = 0; k < ng; ++k) {
        for (int d = 0; d < DP_MAX_DIMS; ++d) xm[d] = xk[d] = layout_.base_values[d];
        layout_.set_memory_values(m, grid_, xm);
        layout_.set_memory_values(k, grid_, xk);
        penalty_[static_cast<std::size_t>(m) * ng + k] = Functions::memory_penalty(problem_.params.data(), xm, xk);
      }
  }

  void run_line(const dp_real* cost_to_go_next, dp_real* cost_to_go, uint32_t* policy) {
    const dp_real* params = problem_.params.data();
    // Controls infeasible at this stage whatever the state never reach the
    // lanes; neither do next memory values off the grid (dp_interpolate).
    line_controls_.clear();
    dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
    for (int c = 0; c < controls_.size(); ++c) {
      const dp_real cost = Functions::line_cost(params, controls_.inter(c));
      if (!(cost < INFINITY)) continue;
      Functions::line_memory(params, controls_.inter(c), controls_.u(c), x_next);
      bool on_grid = true;
      for (int d : layout_.dims) on_grid = on_grid && dp_is_index(x_next[d], grid_.size[d]);
      if (!on_grid) continue;
      const int group = layout_.group_of(x_next);
      line_controls_.push_back({c, group, cost, controls_.inter(c), cost_to_go_next + layout_.offsets[group]});
    }
    const int n_base = static_cast<int>(layout_.base_states.size());
    const line::Stage s{params, line_controls_.data(), static_cast<int>(line_controls_.size()), layout_.n_groups,
                        penalty_.data(), layout_.offsets.data(), layout_.base_states.data(), n_base,
                        line_x_.data(), line_sinter_.data(), grid_.stride[line_dim_], grid_.lo[line_dim_],
                        grid_.inv_step[line_dim_], grid_.size[line_dim_], cost_to_go, policy};
    const int n_blocks = (n_base + kLanes - 1) / kLanes;
    const line::Isa isa = isa_;
#pragma omp parallel
    {
      std::vector<dp_real> before(static_cast<std::size_t>(layout_.n_groups) * kLanes);
      std::vector<int> control(before.size());
      const line::Scratch w{before.data(), control.data(), kLanes};
      // Blocks are independent, so the thread count changes no bit.
      const int n_threads = omp_get_num_threads();
      const int t = omp_get_thread_num();
      const int begin = static_cast<int>(static_cast<long long>(n_blocks) * t / n_threads);
      const int end = static_cast<int>(static_cast<long long>(n_blocks) * (t + 1) / n_threads);
      Functions::line_blocks(isa, s, begin, end, w);
    }
  }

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
  int line_dim_ = -1;  // the continuous dimension of the line form, -1 when it does not apply
  std::vector<dp_real> line_x_;
  std::vector<dp_real> line_sinter_;
  std::vector<dp_real> penalty_;
  std::vector<line::Control> line_controls_;
};

}  // namespace hevdp::dp
