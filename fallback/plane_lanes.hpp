// The inner loops of the CPU stage for models in plane form
// (kernels/dp_common.h): a block of kLanes neighbouring states along one
// dimension (Stage::lanes_along), in one row of the other, shares each
// control's prepared data, and every lane runs the reference's IEEE operations in the
// reference's order (dp_plane_node, dp_plane_value), so vector lanes give
// the scalar bits. Compiled once per instruction set, as line_lanes.hpp;
// the stage picks the widest the CPU has.
#pragma once

#include <cmath>
#include <cstdint>

#include "dp_common.h"
#include "fallback/line_lanes.hpp"

namespace hevdp::dp::plane {

using line::Isa;

// A control that can be feasible at this stage (finite plane cost).
struct Control {
  int index;  // flat control index
  dp_real cost;
  const dp_real* inter;
};

// The lanes of a block run along one dimension, `lanes_along` (the model
// says which: the one whose neighbouring states mostly move to neighbouring
// nodes), in one row of the other. Rows are padded to whole blocks of lanes:
// in the padded arrays (x_lane, sinter, rows_*) row i starts at i *
// row_length and holds the lane dimension's nodes in order, so that no block
// straddles two rows and a block's loads are contiguous runs.
struct Stage {
  const dp_real* params;
  const Control* controls;
  int n_controls;
  dp_state_grid grid;
  int lanes_along;     // 0 or 1: the dimension along the lanes; rows run along the other
  int row_length;      // the lane dimension's size padded to whole blocks
  int blocks_per_row;
  const dp_real* x_row;   // the row dimension's value of row i
  const dp_real* x_lane;  // the lane dimension's value of padded column j, padded with the last one
  const dp_real* sinter;  // intermediate i of padded state p at [i * sinter_stride + p], padded the same way
  int sinter_stride;
  dp_real memory_penalty;  // the one entry of the penalty table (no memory dimension)
  // The next stage's cost-to-go and violation, padded rows ([row *
  // row_length + column]; loads past the last row's end stay inside their
  // slack).
  const dp_real* rows_next;
  const dp_real* violation_rows_next;
  dp_real* cost_to_go;  // this stage's outputs, the grid's flat order
  dp_real* violation;
  uint32_t* policy;
  dp_real* rows_out;  // cost-to-go and violation again, padded, for the stage before
  dp_real* violation_rows_out;
  // Whether the next stage's violation is one value at every state, and
  // which (dp_plane_value_uniform).
  bool violation_next_is_uniform;
  dp_real violation_next_uniform;
  // Per block of this stage: its states' violation where they all have the
  // same, NaN otherwise; the stage before reduces them (one_value).
  dp_real* block_violation;
};

// Slack after the last padded row of rows_next: a block's contiguous loads
// run to lanes values past its lowest corner.
inline int row_slack(int lanes) { return lanes + 1; }

// Per thread: the best pair per lane (one group: no memory dimension) and
// the lane buffers.
struct Scratch {
  dp_real* violation_key;
  dp_real* before;
  int* control;
  // 2 x 3 x lanes: weights along dimensions 0 and 1, distance past the
  // edge; then 8 x lanes: cost-to-go and violation at the four corners
  dp_real* lane_real;
  int* lane_int;  // 2 x 2 x lanes: lowest corner, valid
  int lanes;      // kLanes, read at run time (line::Scratch::lanes says why)
};

// Where a control's lanes read a value function at their four corners
// (c10 one step along dimension 0): in the rows themselves (consecutive
// corners) or in the lane buffers (scattered ones, copied there).
struct CornerValues {
  const dp_real* c00;
  const dp_real* c10;
  const dp_real* c01;
  const dp_real* c11;
};

template <class F, int kLanes>
__attribute__((always_inline)) inline void run_block(const Stage& s, int block, const Scratch& w) {
  const int row = block / s.blocks_per_row;
  const int j0 = (block % s.blocks_per_row) * kLanes;
  const int first = row * s.row_length + j0;  // padded index of lane 0
  const int along = s.lanes_along;
  const int n_lane = s.grid.size[along];
  const int n1 = s.grid.size[1];
  const int n_valid = n_lane - j0 < kLanes ? n_lane - j0 : kLanes;
  const int lanes = w.lanes;
  const int r = s.row_length;
  // Padded offsets of one step along dimensions 0 and 1, and the flat
  // grid's strides of a row and a lane.
  const int step0 = along == 0 ? 1 : r;
  const int step1 = along == 0 ? r : 1;
  const int row_stride = along == 0 ? 1 : n1;
  const int lane_stride = along == 0 ? n1 : 1;
  const dp_real x_row = s.x_row[row];
  const dp_real* x_lane = s.x_lane + j0;
  // The block's state intermediates at a stride the compiler sees
  // (line::run_block says why).
  dp_real sinter[F::kStateIntermediate * kLanes];
  for (int i = 0; i < F::kStateIntermediate; ++i)
    for (int l = 0; l < kLanes; ++l) sinter[i * kLanes + l] = s.sinter[i * s.sinter_stride + first + l];
  const dp_state_grid* g = &s.grid;
  dp_clear_candidates(kLanes, w.violation_key, w.before, w.control);
  dp_real least_violation[kLanes];
  for (int l = 0; l < kLanes; ++l) least_violation[l] = INFINITY;
  dp_real* c00 = w.lane_real + 6 * lanes;
  dp_real* c10 = c00 + lanes;
  dp_real* c01 = c00 + 2 * lanes;
  dp_real* c11 = c00 + 3 * lanes;
  dp_real* v00 = c00 + 4 * lanes;
  dp_real* v10 = c00 + 5 * lanes;
  dp_real* v01 = c00 + 6 * lanes;
  dp_real* v11 = c00 + 7 * lanes;
  // The first half of the next control (its next state and corner) runs
  // before the second half of this one, so that the model's square roots
  // and divisions overlap the loads (line_lanes.hpp); buffers alternate.
  auto locate = [&](int a) {
    const Control& c = s.controls[a];
    dp_real* weight0 = w.lane_real + (a & 1) * 3 * lanes;
    dp_real* weight1 = weight0 + lanes;
    dp_real* outside = weight0 + 2 * lanes;
    int* corner = w.lane_int + (a & 1) * 2 * lanes;
    int* valid = corner + lanes;
#pragma omp simd
    for (int l = 0; l < lanes; ++l) {
      const dp_real x0 = along == 0 ? x_lane[l] : x_row;
      const dp_real x1 = along == 0 ? x_row : x_lane[l];
      dp_real x1_next;
      const dp_real x0_next = F::plane_next(s.params, c.inter, sinter + l, kLanes, x0, x1, &x1_next);
      corner[l] =
          dp_plane_node(g, step0, step1, x0_next, x1_next, &weight0[l], &weight1[l], &outside[l], &valid[l]);
    }
  };
  if (s.n_controls > 0) locate(0);
  for (int a = 0; a < s.n_controls; ++a) {
    const Control& c = s.controls[a];
    const dp_real* weight0 = w.lane_real + (a & 1) * 3 * lanes;
    const dp_real* weight1 = weight0 + lanes;
    const dp_real* outside = weight0 + 2 * lanes;
    const int* corner = w.lane_int + (a & 1) * 2 * lanes;
    const int* valid = corner + lanes;
    // Neighbouring states along the lanes mostly land on neighbouring nodes:
    // then each corner's loads are one contiguous run, which vectorizes;
    // otherwise one load at a time.
    const line::Corners corners = line::corners_of(corner, valid, n_valid);
    const int scattered = corners.scattered;
    const bool uniform = s.violation_next_is_uniform;
    // Consecutive corners are read where they are; scattered ones are first
    // copied to the lane buffers one at a time.
    auto corners_in = [&](const dp_real* rows, dp_real* at00, dp_real* at10, dp_real* at01,
                          dp_real* at11) -> CornerValues {
      if (scattered == 0) {
        const dp_real* from = rows + corner[0];
        return {from, from + step0, from + step1, from + step0 + step1};
      }
      for (int l = 0; l < lanes; ++l) {
        const dp_real* from = rows + corner[l];
        at00[l] = from[0];
        at10[l] = from[step0];
        at01[l] = from[step1];
        at11[l] = from[step0 + step1];
      }
      return {at00, at10, at01, at11};
    };
    const CornerValues cost_at = corners_in(s.rows_next, c00, c10, c01, c11);
    const CornerValues violation_at = uniform ? CornerValues{} : corners_in(s.violation_rows_next, v00, v10, v01, v11);
    if (a + 1 < s.n_controls) locate(a + 1);
    // Controls come in index order (dp_offer_to_group).
    auto offer = [&](int l, dp_real before, dp_real violation) {
      least_violation[l] = dp_least(least_violation[l], violation);
      dp_offer_to_group(dp_violation_key(violation), before, c.index, &w.violation_key[l], &w.before[l],
                        &w.control[l]);
    };
    if (uniform) {
      const dp_real u = s.violation_next_uniform;
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        dp_real violation;
        const dp_real before =
            c.cost + dp_plane_value_uniform(cost_at.c00[l], cost_at.c10[l], cost_at.c01[l], cost_at.c11[l], weight0[l],
                                            weight1[l], u, outside[l], valid[l], &violation);
        offer(l, before, violation);
      }
    } else {
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        dp_real violation;
        const dp_real before =
            c.cost + dp_plane_value(cost_at.c00[l], cost_at.c10[l], cost_at.c01[l], cost_at.c11[l], violation_at.c00[l],
                                    violation_at.c10[l], violation_at.c01[l], violation_at.c11[l], weight0[l],
                                    weight1[l], outside[l], valid[l], &violation);
        offer(l, before, violation);
      }
    }
  }
  bool same_violation = true;
  for (int l = 1; l < n_valid; ++l) same_violation = same_violation && least_violation[l] == least_violation[0];
  s.block_violation[block] = same_violation ? least_violation[0] : NAN;
  // The one group's best with the memory penalty into it, in the full order.
  const int group = 0;
  dp_real best_violation_key[kLanes];
  dp_real best_total[kLanes];
  dp_real best_before[kLanes];
  int best_control[kLanes];
  dp_best_over_groups(lanes, &group, 1, &s.memory_penalty, w.violation_key, w.before, w.control, best_violation_key,
                      best_total, best_before, best_control);
  const int state = row * row_stride + j0 * lane_stride;
  for (int l = 0; l < n_valid; ++l) {
    s.cost_to_go[state + l * lane_stride] = best_total[l];
    s.violation[state + l * lane_stride] = least_violation[l];
    s.policy[state + l * lane_stride] = static_cast<uint32_t>(best_control[l]);
    s.rows_out[first + l] = best_total[l];
    s.violation_rows_out[first + l] = least_violation[l];
  }
}

// Lanes per block, as line::kLanes (the same trade-off between hiding each
// control's latency and having blocks enough for the threads).
constexpr int kLanes = line::kLanes;

template <class F>
struct PlaneBlocks {
  __attribute__((always_inline)) static void run(const Stage& s, int b, const Scratch& w) {
    run_block<F, kLanes>(s, b, w);
  }
};

// Blocks [begin, end), one build per instruction set (line::blocks_for_isa);
// a model instantiates them in a source file of its own compiled with
// HEVDP_LINE_LANES_FLAGS (CMakeLists.txt), as for the line form.
template <class F>
void run_blocks(Isa isa, const Stage& s, int begin, int end, const Scratch& w) {
  line::blocks_for_isa<PlaneBlocks<F>>(isa, s, begin, end, w);
}

}  // namespace hevdp::dp::plane
