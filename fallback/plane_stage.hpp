// The CPU stage for models in plane form (kernels/dp_common.h): what the
// vector loops of plane_lanes.hpp read, one stage at a time or a whole
// backward pass in one parallel region (stage_counters.hpp), shaped as
// line_stage.hpp. Its OpenCL twin is kernels/plane_stage.cl.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "fallback/plane_lanes.hpp"
#include "fallback/prepared_controls.hpp"
#include "fallback/stage_counters.hpp"
#include "fallback/thread_share.hpp"
#include "host/dp_memory_layout.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"
#include "host/dp_value_array.hpp"
#include "host/progress_relay.hpp"

namespace hevdp::dp {

// The plane form's arrays on top of the structure-aware stage's: rows along
// dimension 1 padded to whole blocks (intermediates, value rows), the
// prepared controls of the two stages in flight, the selected controls and
// every stage's counters.
inline std::size_t plane_stage_bytes(const ProblemShape& shape, const Model& model) {
  const std::size_t s = static_cast<std::size_t>(shape.n_states()), c = static_cast<std::size_t>(shape.n_controls());
  const std::size_t lanes = static_cast<std::size_t>(plane::kLanes), nsi = model.n_state_intermediate();
  const std::size_t n0 = static_cast<std::size_t>(shape.state_grid.dims()[0].size);
  const std::size_t n1 = static_cast<std::size_t>(shape.state_grid.dims()[1].size);
  const std::size_t blocks_per_row = (n1 + lanes - 1) / lanes;
  const std::size_t padded = n0 * blocks_per_row * lanes;
  return sizeof(dp_real) * (padded * nsi + 4 * (padded + lanes + 1) + 2 * n0 * blocks_per_row + n0 +
                            blocks_per_row * lanes) +
         2 * prepared_controls_bytes(shape, model) + 3 * c * sizeof(plane::Control) + 2 * sizeof(uint32_t) * s +
         static_cast<std::size_t>(shape.n_stages) * sizeof(StageCounters);
}

template <class Functions>
class PlaneStage {
 public:
  static bool applies(const Problem& problem) { return is_plane_grid(problem.states); }

  // sinter: the state intermediates of every state; memory_penalty: the one
  // entry of the penalty table; lanes_along: the dimension along a block's
  // lanes (plane::Stage::lanes_along).
  PlaneStage(const Problem& problem, const std::vector<dp_real>& sinter, dp_real memory_penalty, line::Isa isa,
             int lanes_along)
      : problem_(problem), grid_(problem.states.to_shared()), isa_(isa), memory_penalty_(memory_penalty),
        along_(lanes_along) {
    if (along_ != 0 && along_ != 1)
      throw std::invalid_argument("plane stage: lanes along dimension " + std::to_string(along_) +
                                  ", which is neither 0 nor 1");
    constexpr int nsi = Functions::kStateIntermediate;
    const int n_rows = grid_.size[1 - along_];
    const int n_lane = grid_.size[along_];
    blocks_per_row_ = (n_lane + kLanes - 1) / kLanes;
    row_length_ = blocks_per_row_ * kLanes;
    n_blocks_ = n_rows * blocks_per_row_;
    padded_ = n_rows * row_length_;
    x_row_.resize(n_rows);
    for (int i = 0; i < n_rows; ++i) x_row_[i] = dp_state_value(&grid_, 1 - along_, i);
    x_lane_.resize(row_length_);
    for (int j = 0; j < row_length_; ++j) x_lane_[j] = dp_state_value(&grid_, along_, std::min(j, n_lane - 1));
    sinter_.resize(static_cast<std::size_t>(padded_) * nsi);
    for (int i = 0; i < n_rows; ++i)
      for (int j = 0; j < row_length_; ++j) {
        const std::size_t from = flat_state(i, std::min(j, n_lane - 1));
        for (int k = 0; k < nsi; ++k)
          sinter_[static_cast<std::size_t>(k) * padded_ + i * row_length_ + j] = sinter[from * nsi + k];
      }
    // Padding columns are never written; zeros keep the loads of padding
    // lanes defined.
    const std::size_t rows = static_cast<std::size_t>(padded_) + plane::row_slack(kLanes);
    for (auto& r : rows_) r.assign(rows, 0.0);
    for (auto& r : violation_rows_) r.assign(rows, 0.0);
    for (auto& values : block_violation_) values.resize(n_blocks_);
  }

  // One stage from controls prepared for it.
  void run(const PreparedControls<Functions>& controls, const StageRows& rows) {
    to_rows(rows.cost_to_go_next, rows_[1]);
    to_rows(rows.violation_next, violation_rows_[1]);
    selected_.clear();
    select(controls, 0, controls.size(), selected_);
    Uniform next;
    next.is = one_value(rows.violation_next, problem_.states.n_states(), &next.value);
    const plane::Stage s = view(selected_, rows.cost_to_go, rows.violation, rows.policy, 0, next);
#pragma omp parallel
    {
      Workspace w;
      const ThreadShare share = thread_share(n_blocks_);
      Functions::plane_blocks(isa_, s, share.begin, share.end, w.scratch());
    }
  }

  // Every stage, last to first, as LineStage::run_backward: per stage,
  // chunks of controls to prepare (overlapping the blocks of the stage
  // after) and blocks of kLanes states (after every block of the stage
  // after); buffers alternate between even and odd stages. Once `stop` is
  // set every thread leaves the region at its next stage or wait, and it
  // throws Stopped.
  void run_backward(const PreparedControls<Functions>& control_table, const StageRange& range,
                    const Progress& progress, const StopFlag* stop) {
    const int n_stages = range.n_stages();
    const int first = range.first;
    const int nc = control_table.size();
    const int n_chunks = (nc + kPrepareChunk - 1) / kPrepareChunk;
    std::vector<StageCounters> counters(static_cast<std::size_t>(n_stages));  // stage k at k - first
    std::vector<PreparedControls<Functions>> prepared(2, control_table);
    std::vector<std::vector<std::vector<plane::Control>>> chunk_selected(
        2, std::vector<std::vector<plane::Control>>(static_cast<std::size_t>(n_chunks)));
    std::vector<std::vector<plane::Control>> selected(2);
    std::vector<std::vector<uint32_t>> policy_rows(2, std::vector<uint32_t>(static_cast<std::size_t>(range.n_states)));
    // Per stage, whether its violation is one value (dp_plane_value_uniform):
    // written by the thread that finishes the stage, read by those of the
    // stage before once it is done.
    std::vector<Uniform> uniform(static_cast<std::size_t>(n_stages) + 1);
    uniform[n_stages].is = one_value(range.violation_next, range.n_states, &uniform[n_stages].value);
    const dp_real* params = problem_.params.data();
    const int next_parity = (range.last + 1) & 1;
    to_rows(range.cost_to_go_next, rows_[next_parity]);
    to_rows(range.violation_next, violation_rows_[next_parity]);
    ProgressRelay relay(progress, n_stages);  // the callback runs outside the region
#pragma omp parallel
    {
      Workspace w;
      for (int k = range.last; k >= first && !stop_requested(stop); --k) {
        const int i = k - first;
        StageCounters& sc = counters[i];
        const int p = k & 1;
        for (int j; (j = sc.prepare_claimed.fetch_add(1, std::memory_order_relaxed)) < n_chunks;) {
          const int begin = j * kPrepareChunk;
          const int end = std::min(nc, begin + kPrepareChunk);
          prepared[p].prepare(params, problem_.exo_at(k), begin, end);
          chunk_selected[p][j].clear();
          select(prepared[p], begin, end, chunk_selected[p][j]);
          if (sc.prepare_finished.fetch_add(1, std::memory_order_acq_rel) == n_chunks - 1) {
            selected[p].clear();  // in control order, as the reference's loop
            for (const auto& chunk : chunk_selected[p]) selected[p].insert(selected[p].end(), chunk.begin(), chunk.end());
            sc.ready.store(1, std::memory_order_release);
          }
        }
        if (!wait_for_flag(sc.ready, stop)) break;
        if (k < range.last && !wait_for_flag(counters[i + 1].done, stop)) break;
        const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(i) * range.n_states;
        const plane::Stage s =
            view(selected[p], range.cost_to_go + at, range.violation + at, policy_rows[p].data(), p, uniform[i + 1]);
        for (int b; (b = sc.blocks_claimed.fetch_add(1, std::memory_order_relaxed)) < n_blocks_;) {
          Functions::plane_blocks(isa_, s, b, b + 1, w.scratch());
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
  static constexpr int kLanes = plane::kLanes;
  static constexpr int kPrepareChunk = 32;

  struct Uniform {
    bool is = false;
    dp_real value = 0;
  };

  struct Workspace {
    Workspace() : violation_key(kLanes), before(kLanes), control(kLanes), lane_real(14 * kLanes), lane_int(4 * kLanes) {}
    plane::Scratch scratch() {
      return {violation_key.data(), before.data(), control.data(), lane_real.data(), lane_int.data(), kLanes};
    }
    std::vector<dp_real> violation_key;
    std::vector<dp_real> before;
    std::vector<int> control;
    std::vector<dp_real> lane_real;
    std::vector<int> lane_int;
  };

  // The grid's flat index of row i, column j (plane::Stage::lanes_along).
  std::size_t flat_state(int i, int j) const {
    const int n1 = grid_.size[1];
    return along_ == 1 ? static_cast<std::size_t>(i) * n1 + j : static_cast<std::size_t>(j) * n1 + i;
  }

  // A value function into padded rows.
  void to_rows(const dp_real* values, std::vector<dp_real>& rows) const {
    const int n_lane = grid_.size[along_];
    for (int i = 0; i < grid_.size[1 - along_]; ++i)
      for (int j = 0; j < n_lane; ++j) rows[static_cast<std::size_t>(i) * row_length_ + j] = values[flat_state(i, j)];
  }

  // Appends the controls [begin, end) that can be feasible at this stage.
  void select(const PreparedControls<Functions>& controls, int begin, int end, std::vector<plane::Control>& out) const {
    const dp_real* params = problem_.params.data();
    for (int c = begin; c < end; ++c) {
      const dp_real cost = Functions::plane_cost(params, controls.inter(c));
      if (cost < INFINITY) out.push_back({c, cost, controls.inter(c)});
    }
  }

  // rows_out: which of the alternating rows the stage writes (the other
  // holds the next stage's values).
  plane::Stage view(const std::vector<plane::Control>& controls, dp_real* cost_to_go, dp_real* violation,
                    uint32_t* policy, int rows_out, Uniform next) {
    const int rows_next = rows_out ^ 1;
    return {problem_.params.data(), controls.data(), static_cast<int>(controls.size()), grid_, along_,
            row_length_, blocks_per_row_, x_row_.data(), x_lane_.data(), sinter_.data(), padded_, memory_penalty_,
            rows_[rows_next].data(), violation_rows_[rows_next].data(), cost_to_go, violation, policy,
            rows_[rows_out].data(), violation_rows_[rows_out].data(), next.is, next.value,
            block_violation_[rows_out].data()};
  }

  const Problem& problem_;
  dp_state_grid grid_;
  line::Isa isa_;
  dp_real memory_penalty_;
  int along_;  // plane::Stage::lanes_along
  int blocks_per_row_ = 0;
  int row_length_ = 0;  // the lane dimension padded to whole blocks
  int n_blocks_ = 0;
  int padded_ = 0;      // states with the padding
  std::vector<dp_real> x_row_;   // plane::Stage::x_row
  std::vector<dp_real> x_lane_;  // plane::Stage::x_lane
  std::vector<dp_real> sinter_;  // plane::Stage::sinter
  std::vector<dp_real> rows_[2];            // cost-to-go of even and odd stages, padded rows
  std::vector<dp_real> violation_rows_[2];  // the same for the violation
  std::vector<dp_real> block_violation_[2];
  std::vector<plane::Control> selected_;
};

}  // namespace hevdp::dp
