// The structure-aware stage for models in line form (kernels/dp_common.h):
// what the vector loops of line_lanes.hpp read, one stage at a time or a
// whole backward pass in one parallel region (stage_counters.hpp).
#pragma once

#include <algorithm>
#include <vector>

#include "fallback/line_lanes.hpp"
#include "fallback/prepared_controls.hpp"
#include "fallback/stage_counters.hpp"
#include "fallback/thread_share.hpp"
#include "host/dp_memory_layout.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"
#include "host/progress_relay.hpp"

namespace hevdp::dp {

// The line form's arrays on top of the structure-aware stage's: the line's
// values and rows padded to whole blocks, the memory penalty table, the
// prepared controls of the two stages in flight, the selected controls and
// every stage's counters.
inline std::size_t line_stage_bytes(const ProblemShape& shape, const Model& model) {
  const std::size_t s = static_cast<std::size_t>(shape.n_states()), c = static_cast<std::size_t>(shape.n_controls());
  const std::size_t g = static_cast<std::size_t>(shape.n_groups()), base = static_cast<std::size_t>(shape.n_base());
  const std::size_t lanes = static_cast<std::size_t>(line::kLanes), nsi = model.n_state_intermediate();
  const std::size_t row = (base + lanes - 1) / lanes * lanes;
  return sizeof(dp_real) * (row * (1 + nsi) + 2 * g * row + g * g) + 2 * prepared_controls_bytes(shape, model) +
         5 * c * sizeof(line::Control) + 2 * sizeof(uint32_t) * s +
         static_cast<std::size_t>(shape.n_stages) * sizeof(StageCounters);
}

template <class Functions>
class LineStage {
 public:
  static int line_dimension(const Problem& problem) { return dp::line_dimension(problem.states); }

  // sinter: the state intermediates of every base state; penalty: the memory
  // penalty table (MemoryLayout::penalty_table).
  LineStage(const Problem& problem, const MemoryLayout& layout, const std::vector<dp_real>& sinter,
            const std::vector<dp_real>& penalty, int line_dim, line::Isa isa)
      : problem_(problem), grid_(problem.states.to_shared()), layout_(layout), line_dim_(line_dim), isa_(isa),
        penalty_(penalty), same_penalties_as_(first_equal_penalty_rows(penalty, layout.n_groups)) {
    constexpr int nsi = Functions::kStateIntermediate;
    n_base_ = static_cast<int>(layout.base_states.size());
    n_blocks_ = (n_base_ + kLanes - 1) / kLanes;
    row_length_ = n_blocks_ * kLanes;
    x_.resize(row_length_);
    sinter_.resize(static_cast<std::size_t>(row_length_) * nsi);
    for (int b = 0; b < row_length_; ++b) {
      const int from = std::min(b, n_base_ - 1);
      x_[b] = layout.base_values[static_cast<std::size_t>(from) * DP_MAX_DIMS + line_dim];
      for (int k = 0; k < nsi; ++k)
        sinter_[static_cast<std::size_t>(k) * row_length_ + b] = sinter[static_cast<std::size_t>(from) * nsi + k];
    }
    for (auto& rows : rows_) rows.resize(static_cast<std::size_t>(layout.n_groups) * row_length_);
    for (auto& rows : violation_rows_) rows.resize(static_cast<std::size_t>(layout.n_groups) * row_length_);
    for (auto& values : block_violation_) values.resize(n_blocks_);
  }

  // One stage from controls prepared for it.
  void run(const PreparedControls<Functions>& controls, const StageRows& rows) {
    to_rows(rows.cost_to_go_next, rows_[1]);
    to_rows(rows.violation_next, violation_rows_[1]);
    block_values(rows.violation_next, block_violation_[1]);
    selected_.clear();
    select(controls, 0, controls.size(), 1, selected_);
    find_used_groups(selected_, used_groups_[0]);
    Uniform next;
    next.is = one_value(rows.violation_next, problem_.states.n_states(), &next.value);
    const line::Stage s = view(selected_, rows.cost_to_go, rows.violation, rows.policy, 0, next);
#pragma omp parallel
    {
      Workspace w(layout_.n_groups);
      const ThreadShare share = thread_share(n_blocks_);
      Functions::line_blocks(isa_, s, share.begin, share.end, w.scratch());
    }
  }

  // The stages of a range, last to first. Per stage two kinds of work items: preparing
  // a chunk of controls (independent of the cost-to-go, so it overlaps the
  // blocks of the stage after) and a block of kLanes base states (after
  // every block of the stage after). Buffers alternate between even and odd
  // stages: stage k reuses those of stage k + 2, which is complete by then.
  // Once `stop` is set every thread leaves the region at its next stage or
  // wait, and it throws Stopped.
  void run_backward(const PreparedControls<Functions>& control_table, const StageRange& range,
                    const Progress& progress, const StopFlag* stop) {
    const int n_stages = range.n_stages();
    const int first = range.first;
    const int nc = control_table.size();
    const int n_chunks = (nc + kPrepareChunk - 1) / kPrepareChunk;
    std::vector<StageCounters> counters(static_cast<std::size_t>(n_stages));  // stage k at k - first
    std::vector<PreparedControls<Functions>> prepared(2, control_table);
    std::vector<std::vector<std::vector<line::Control>>> chunk_selected(
        2, std::vector<std::vector<line::Control>>(static_cast<std::size_t>(n_chunks)));
    std::vector<std::vector<line::Control>> selected(2);
    std::vector<std::vector<uint32_t>> policy_rows(2, std::vector<uint32_t>(static_cast<std::size_t>(range.n_states)));
    // Per stage, whether its violation is one value (dp_line_value_uniform):
    // written by the thread that finishes the stage, read by those of the
    // stage before once it is done. The next row's from its values, which
    // says what its blocks would (one value, the first state's, or not).
    std::vector<Uniform> uniform(static_cast<std::size_t>(n_stages) + 1);
    uniform[n_stages].is = one_value(range.violation_next, range.n_states, &uniform[n_stages].value);
    const dp_real* params = problem_.params.data();
    const int next_parity = (range.last + 1) & 1;
    to_rows(range.cost_to_go_next, rows_[next_parity]);
    to_rows(range.violation_next, violation_rows_[next_parity]);
    block_values(range.violation_next, block_violation_[next_parity]);
    ProgressRelay relay(progress, n_stages);  // the callback runs outside the region
#pragma omp parallel
    {
      Workspace w(layout_.n_groups);
      for (int k = range.last; k >= first && !stop_requested(stop); --k) {
        const int i = k - first;
        StageCounters& sc = counters[i];
        const int p = k & 1;
        for (int j; (j = sc.prepare_claimed.fetch_add(1, std::memory_order_relaxed)) < n_chunks;) {
          const int begin = j * kPrepareChunk;
          const int end = std::min(nc, begin + kPrepareChunk);
          prepared[p].prepare(params, problem_.exo_at(k), begin, end);
          chunk_selected[p][j].clear();
          select(prepared[p], begin, end, (k + 1) & 1, chunk_selected[p][j]);
          if (sc.prepare_finished.fetch_add(1, std::memory_order_acq_rel) == n_chunks - 1) {
            selected[p].clear();  // in control order, as the reference's loop
            for (const auto& chunk : chunk_selected[p]) selected[p].insert(selected[p].end(), chunk.begin(), chunk.end());
            find_used_groups(selected[p], used_groups_[p]);
            sc.ready.store(1, std::memory_order_release);
          }
        }
        if (!wait_for_flag(sc.ready, stop)) break;
        if (k < range.last && !wait_for_flag(counters[i + 1].done, stop)) break;
        const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(i) * range.n_states;
        const line::Stage s = view(selected[p], range.cost_to_go + at, range.violation + at, policy_rows[p].data(), p,
                                   uniform[i + 1]);
        for (int b; (b = sc.blocks_claimed.fetch_add(1, std::memory_order_relaxed)) < n_blocks_;) {
          Functions::line_blocks(isa_, s, b, b + 1, w.scratch());
          if (sc.blocks_finished.fetch_add(1, std::memory_order_acq_rel) == n_blocks_ - 1) {
            uniform[i].is = one_value(block_violation_[p].data(), n_blocks_, &uniform[i].value);
            if (range.policy) range.policy(k, policy_rows[p].data());
            relay.publish(range.last - k + 1);
            sc.done.store(1, std::memory_order_release);
          }
        }
      }
    }
    throw_if_stopped(stop);
    relay.finish();
  }

 private:
  static constexpr int kLanes = line::kLanes;
  static constexpr int kPrepareChunk = 32;

  // line::Stage::used_groups of a stage's selected controls.
  void find_used_groups(const std::vector<line::Control>& controls, std::vector<int>& used) const {
    std::vector<char> is_used(static_cast<std::size_t>(layout_.n_groups), 0);
    for (const line::Control& c : controls) is_used[c.group] = 1;
    used.clear();
    for (int k = 0; k < layout_.n_groups; ++k)
      if (is_used[k]) used.push_back(k);
  }

  struct Uniform {
    bool is = false;
    dp_real value = 0;
  };


  struct Workspace {
    explicit Workspace(int n_groups)
        : violation_key(static_cast<std::size_t>(n_groups) * kLanes), before(violation_key.size()),
          control(violation_key.size()), lane_real(12 * kLanes), lane_int(4 * kLanes) {}
    line::Scratch scratch() {
      return {violation_key.data(), before.data(), control.data(), lane_real.data(), lane_int.data(), kLanes};
    }
    std::vector<dp_real> violation_key;
    std::vector<dp_real> before;
    std::vector<int> control;
    std::vector<dp_real> lane_real;
    std::vector<int> lane_int;
  };

  // A value function as rows along the line, one per memory combination.
  void to_rows(const dp_real* cost_to_go, std::vector<dp_real>& rows) const {
    for (int m = 0; m < layout_.n_groups; ++m)
      for (int b = 0; b < n_base_; ++b)
        rows[static_cast<std::size_t>(m) * row_length_ + b] = cost_to_go[layout_.base_states[b] + layout_.offsets[m]];
  }

  // line::Stage::block_violation of a violation given for every state: one
  // value per block where all its base states have it with every memory
  // combination (a stage's do; a terminal violation need not).
  void block_values(const dp_real* violation, std::vector<dp_real>& out) const {
    for (int block = 0; block < n_blocks_; ++block) {
      const dp_real first = violation[layout_.base_states[block * kLanes]];
      bool same = true;
      for (int m = 0; m < layout_.n_groups; ++m)
        for (int b = block * kLanes; b < std::min(n_base_, (block + 1) * kLanes); ++b)
          same = same && violation[layout_.base_states[b] + layout_.offsets[m]] == first;
      out[block] = same ? first : NAN;
    }
  }

  // Appends the controls [begin, end) that can be feasible at this stage:
  // the others, and those whose next memory values are off the grid
  // (dp_interpolate), never reach the lanes.
  // rows_next: which of the alternating rows hold the next stage's values.
  void select(const PreparedControls<Functions>& controls, int begin, int end, int rows_next,
              std::vector<line::Control>& out) const {
    const dp_real* params = problem_.params.data();
    dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
    for (int c = begin; c < end; ++c) {
      const dp_real cost = Functions::line_cost(params, controls.inter(c));
      if (!(cost < INFINITY)) continue;
      Functions::line_memory(params, controls.inter(c), controls.u(c), x_next);
      bool on_grid = true;
      for (int d : layout_.dims) on_grid = on_grid && dp_is_index(x_next[d], grid_.size[d]);
      if (!on_grid) continue;
      const int group = layout_.group_of(x_next);
      const std::size_t row = static_cast<std::size_t>(group) * row_length_;
      out.push_back({c, group, cost, controls.inter(c), rows_[rows_next].data() + row,
                     violation_rows_[rows_next].data() + row});
    }
  }

  // rows_out: which of the alternating rows the stage writes.
  // next: whether the next stage's violation is uniform.
  line::Stage view(const std::vector<line::Control>& controls, dp_real* cost_to_go, dp_real* violation,
                   uint32_t* policy, int rows_out, Uniform next) {
    return {problem_.params.data(), controls.data(), static_cast<int>(controls.size()), layout_.n_groups,
            penalty_.data(), same_penalties_as_.data(), used_groups_[rows_out].data(),
            static_cast<int>(used_groups_[rows_out].size()), layout_.offsets.data(), layout_.base_states.data(), n_base_, x_.data(), sinter_.data(),
            row_length_, grid_.lo[line_dim_], grid_.violation_per_step[line_dim_], grid_.inv_step[line_dim_], grid_.size[line_dim_],
            cost_to_go, violation, policy, rows_[rows_out].data(), violation_rows_[rows_out].data(), next.is,
            next.value, block_violation_[rows_out].data(), block_violation_[rows_out ^ 1].data()};
  }

  const Problem& problem_;
  dp_state_grid grid_;
  const MemoryLayout& layout_;
  int line_dim_;
  line::Isa isa_;
  int n_base_ = 0;
  int n_blocks_ = 0;
  int row_length_ = 0;            // base states padded to whole blocks
  std::vector<dp_real> x_;       // line value per base state, padded with the last to whole blocks
  std::vector<dp_real> sinter_;  // the same for each state intermediate, one after the other
  std::vector<dp_real> rows_[2];  // the cost-to-go along the line of even and odd stages
  std::vector<dp_real> violation_rows_[2];  // the same for the violation
  std::vector<dp_real> block_violation_[2];  // line::Stage::block_violation of even and odd stages
  std::vector<int> used_groups_[2];          // line::Stage::used_groups of even and odd stages
  const std::vector<dp_real>& penalty_;
  std::vector<int> same_penalties_as_;  // line::Stage::same_penalties_as (first_equal_penalty_rows)
  std::vector<line::Control> selected_;
};

}  // namespace hevdp::dp
