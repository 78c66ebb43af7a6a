// The inner loops of the structure-aware CPU stage for models in line form
// (kernels/dp_common.h): a block of kLanes neighbouring states along the
// continuous dimension shares each control's prepared data, and every lane
// runs the reference's IEEE operations in the reference's order, so vector
// lanes give the scalar bits. Compiled once per instruction set; the stage
// picks the widest the CPU has (x86-64 without AVX runs the SSE2 build).
#pragma once

#include <cmath>
#include <cstdint>

#include "dp_common.h"

namespace hevdp::dp::line {

// A control that can be feasible at this stage (finite line cost).
struct Control {
  int index;            // flat control index
  int group;            // its next memory values (MemoryLayout::group_of)
  dp_real cost;         // line_cost
  const dp_real* inter;
  const dp_real* row;   // the group's cost-to-go at the next stage along the line (Stage::rows_out)
  const dp_real* violation_row;  // the same for the violation
};

struct Stage {
  const dp_real* params;
  const Control* controls;
  int n_controls;
  int n_groups;
  const dp_real* penalty;  // [m * n_groups + k]: memory penalty from memory combination m into group k
  // The first memory combination whose penalty row equals m's: rows that
  // are equal (all of them when no penalty is set) give the same argmin.
  const int* same_penalties_as;
  // The groups some control of this stage leads to, in increasing order:
  // the others hold no candidate.
  const int* used_groups;
  int n_used_groups;
  const int* offsets;      // flat offset of memory combination m
  const int* base_states;  // flat index of base state b
  int n_base;
  const dp_real* x;        // line value of base state b, padded with the last one to whole blocks
  const dp_real* sinter;   // intermediate i of base state b at [i * row_length + b], padded the same way
  int row_length;          // base states padded to whole blocks
  dp_real lo;              // the line dimension's grid (dp_state_grid)
  dp_real violation_per_step;
  dp_real inv_step;
  int size;
  dp_real* cost_to_go;
  dp_real* violation;
  uint32_t* policy;
  // Cost-to-go and violation again, one contiguous row per memory
  // combination ([m * row_length + b]), so that the stage before loads
  // neighbours.
  dp_real* rows_out;
  dp_real* violation_rows_out;
  // Whether the next stage's violation is one value at every state, and
  // which (dp_line_value_uniform).
  bool violation_next_is_uniform;
  dp_real violation_next_uniform;
  // Per block of this stage: its states' violation where they all have the
  // same, NaN otherwise; the stage before reduces them (one_value).
  dp_real* block_violation;
  // The next stage's, the same for its blocks of base states along the line
  // (one_violation_over): a violation does not depend on the memory values.
  const dp_real* block_violation_next;
};

// Per thread: the best violation key, part before the memory penalty and
// control per group and lane ([group * lanes + lane], as dp_best_over_groups
// reads them).
struct Scratch {
  dp_real* violation_key;
  dp_real* before;
  int* control;
  // 2 x 6 x lanes: weight, distance past the edge, cost-to-go at the node and
  // at the next node, violation at the node and at the next node
  dp_real* lane_real;
  int* lane_int;       // 2 x 2 x lanes: node, valid
  // kLanes, read at run time: GCC unrolls a loop of known short trip count
  // before it vectorizes, and the unrolled selects become branches.
  int lanes;
};

// The next stage's violation where it is one value at every node in
// [first, last] along the line, read from that stage's per-block values
// (Stage::block_violation: NaN where a block's states differ). The blend of equal
// ends is that value (dp_lerp), so a control whose loads all fall there
// needs no violation loads for the same bits: near the final window or a
// grid edge some states cannot meet the constraints, the rest can.
inline bool one_violation_over(const dp_real* block_violation, int lanes_per_block, int first, int last,
                               dp_real* value) {
  const dp_real v = block_violation[first / lanes_per_block];
  for (int b = first / lanes_per_block + 1; b <= last / lanes_per_block; ++b)
    if (!(block_violation[b] == v)) return false;
  *value = v;
  return v == v;
}

// The range of lowest nodes (corners) of a control's valid lanes, and
// whether they are consecutive: then each corner's loads are one contiguous
// run. Padding lanes (n_valid on) do not count: their loads stay inside the
// padded rows and their results are dropped; nor do invalid lanes (their
// value is INFINITY whatever they load). hi < lo: no valid lane.
struct Corners {
  int scattered;
  int lo;
  int hi;
};
inline Corners corners_of(const int* node, const int* valid, int n_valid) {
  int scattered = 0;
  int lo = 1 << 30;
  int hi = -1;
  const int node0 = node[0];
#pragma omp simd reduction(| : scattered) reduction(min : lo) reduction(max : hi)
  for (int l = 0; l < n_valid; ++l) {
    scattered |= node[l] - l - node0;
    lo = valid[l] && node[l] < lo ? node[l] : lo;
    hi = valid[l] && node[l] > hi ? node[l] : hi;
  }
  return {scattered, lo, hi};
}

// Where a control's lanes read a value function at their nodes and at the
// nodes after them: in the row itself (consecutive nodes) or in the lane
// buffers (scattered ones, copied there).
struct NodeValues {
  const dp_real* at_node;
  const dp_real* at_next_node;
};

template <class F, int kLanes>
__attribute__((always_inline)) inline void run_block(const Stage& s, int first, const Scratch& w) {
  const int n_groups = s.n_groups;
  dp_clear_candidates(n_groups * kLanes, w.violation_key, w.before, w.control);
  const dp_real* x = s.x + first;
  // The block's state intermediates, copied once to a stride the compiler
  // sees: with the stage's stride (a run-time value) it gathers each lane's
  // intermediates one at a time in every control's loop.
  dp_real sinter[F::kStateIntermediate * kLanes];
  for (int i = 0; i < F::kStateIntermediate; ++i)
    for (int l = 0; l < kLanes; ++l) sinter[i * kLanes + l] = s.sinter[i * s.row_length + first + l];
  const int lanes = w.lanes;
  const int n_valid = s.n_base - first < kLanes ? s.n_base - first : kLanes;
  dp_real least_violation[kLanes];
  for (int l = 0; l < kLanes; ++l) least_violation[l] = INFINITY;
  // The interpolation in its two halves (dp_line_node, dp_line_value) around
  // the loads (nodes_of below: scattered nodes one at a time, since a
  // vectorized gather costs more than the rest of the lane). The first half
  // of the next control runs before the second half of this one, so that the
  // square root and the division overlap the loads; buffers alternate by
  // control.
  auto locate = [&](int a) {
    const Control& c = s.controls[a];
    dp_real* weight = w.lane_real + (a & 1) * 6 * lanes;
    dp_real* outside = weight + lanes;
    int* node = w.lane_int + (a & 1) * 2 * lanes;
    int* valid = node + lanes;
#pragma omp simd
    for (int l = 0; l < lanes; ++l) {
      const dp_real x_next = F::line_next(s.params, c.inter, sinter + l, kLanes, x[l]);
      node[l] =
          dp_line_node(s.lo, s.violation_per_step, s.inv_step, s.size, x_next, &weight[l], &outside[l], &valid[l]);
    }
  };
  if (s.n_controls > 0) locate(0);
  for (int a = 0; a < s.n_controls; ++a) {
    const Control& c = s.controls[a];
    dp_real* weight = w.lane_real + (a & 1) * 6 * lanes;
    const dp_real* outside = weight + lanes;
    dp_real* at_node = weight + 2 * lanes;
    dp_real* at_next = weight + 3 * lanes;
    dp_real* violation_at_node = weight + 4 * lanes;
    dp_real* violation_at_next = weight + 5 * lanes;
    const int* node = w.lane_int + (a & 1) * 2 * lanes;
    const int* valid = node + lanes;
    const Corners corners = corners_of(node, valid, n_valid);
    const int scattered = corners.scattered;
    // Where the violation is one value over every node the lanes load.
    dp_real one_violation = s.violation_next_uniform;
    const bool uniform = s.violation_next_is_uniform || corners.hi < corners.lo ||
                         one_violation_over(s.block_violation_next, kLanes, corners.lo, corners.hi + 1, &one_violation);
    // Consecutive nodes are read where they are; scattered ones are first
    // copied to the lane buffers one at a time.
    auto nodes_of = [&](const dp_real* row, dp_real* at, dp_real* at_next_node) -> NodeValues {
      if (scattered == 0) return {row + node[0], row + node[0] + 1};
      for (int l = 0; l < lanes; ++l) {
        at[l] = row[node[l]];
        at_next_node[l] = row[node[l] + 1];
      }
      return {at, at_next_node};
    };
    const NodeValues cost_at = nodes_of(c.row, at_node, at_next);
    const NodeValues violation_at =
        uniform ? NodeValues{} : nodes_of(c.violation_row, violation_at_node, violation_at_next);
    if (a + 1 < s.n_controls) locate(a + 1);
    dp_real* group_violation_key = w.violation_key + c.group * kLanes;
    dp_real* group_before = w.before + c.group * kLanes;
    int* group_control = w.control + c.group * kLanes;
    // Controls come in index order (dp_offer_to_group).
    auto offer = [&](int l, dp_real before, dp_real violation) {
      least_violation[l] = dp_least(least_violation[l], violation);
      dp_offer_to_group(dp_violation_key(violation), before, c.index, &group_violation_key[l], &group_before[l],
                        &group_control[l]);
    };
    if (uniform) {
      const dp_real v = one_violation;
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        dp_real violation;
        const dp_real before = c.cost + dp_line_value_uniform(cost_at.at_node[l], cost_at.at_next_node[l], weight[l], v,
                                                              outside[l], valid[l], &violation);
        offer(l, before, violation);
      }
    } else {
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        dp_real violation;
        const dp_real before =
            c.cost + dp_line_value(cost_at.at_node[l], cost_at.at_next_node[l], violation_at.at_node[l],
                                   violation_at.at_next_node[l], weight[l], outside[l], valid[l], &violation);
        offer(l, before, violation);
      }
    }
  }
  bool same_violation = true;
  for (int l = 1; l < n_valid; ++l) same_violation = same_violation && least_violation[l] == least_violation[0];
  s.block_violation[first / kLanes] = same_violation ? least_violation[0] : NAN;
  for (int m = 0; m < n_groups; ++m) {
    if (s.same_penalties_as[m] != m) continue;
    dp_real best_violation_key[kLanes];
    dp_real best_total[kLanes];
    dp_real best_before[kLanes];
    int best_control[kLanes];
    dp_best_over_groups(w.lanes, s.used_groups, s.n_used_groups, s.penalty + m * n_groups, w.violation_key, w.before,
                        w.control, best_violation_key, best_total, best_before, best_control);
    for (int same = m; same < n_groups; ++same) {
      if (s.same_penalties_as[same] != m) continue;
      for (int l = 0; l < n_valid; ++l) {
        const int state = s.base_states[first + l] + s.offsets[same];
        s.cost_to_go[state] = best_total[l];
        s.violation[state] = least_violation[l];
        s.policy[state] = static_cast<uint32_t>(best_control[l]);
        s.rows_out[same * s.row_length + first + l] = best_total[l];
        s.violation_rows_out[same * s.row_length + first + l] = least_violation[l];
      }
    }
  }
}

enum class Isa { kBaseline, kAvx2, kAvx512 };

// Lanes per block: with fewer, each control's chain of square root,
// division and loads is too short to hide its latency; with more, the blocks
// of a stage are too few to share between threads. 32 measured best on
// SSE2, AVX2 and AVX-512 (bench/bellman_stage_bench.cpp).
constexpr int kLanes = 32;

// Blocks [begin, end) of a stage, Blocks::run(s, b, w) for each (inlined),
// one build per instruction set: the line form's (LineBlocks below) and the
// plane form's (plane_lanes.hpp). A model instantiates them in a source file
// of its own compiled with HEVDP_LINE_LANES_FLAGS (CMakeLists.txt): without
// those GCC leaves these loops scalar.
template <class Blocks, class S, class W>
void blocks_baseline(const S& s, int begin, int end, const W& w) {
  for (int b = begin; b < end; ++b) Blocks::run(s, b, w);
}

// The wider builds exist on x86 with GCC (whose target attribute takes the
// vector width); elsewhere only the baseline build runs.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HEVDP_LINE_WIDE_BUILDS 1
template <class Blocks, class S, class W>
__attribute__((target("avx2"))) void blocks_avx2(const S& s, int begin, int end, const W& w) {
  for (int b = begin; b < end; ++b) Blocks::run(s, b, w);
}
template <class Blocks, class S, class W>
__attribute__((target("avx512f,prefer-vector-width=512"))) void blocks_avx512(const S& s, int begin, int end,
                                                                               const W& w) {
  for (int b = begin; b < end; ++b) Blocks::run(s, b, w);
}
#endif

template <class Blocks, class S, class W>
void blocks_for_isa(Isa isa, const S& s, int begin, int end, const W& w) {
  switch (isa) {
#ifdef HEVDP_LINE_WIDE_BUILDS
    case Isa::kAvx512: blocks_avx512<Blocks>(s, begin, end, w); break;
    case Isa::kAvx2: blocks_avx2<Blocks>(s, begin, end, w); break;
#endif
    default: blocks_baseline<Blocks>(s, begin, end, w); break;
  }
}

// Block b of kLanes base states.
template <class F>
struct LineBlocks {
  __attribute__((always_inline)) static void run(const Stage& s, int b, const Scratch& w) {
    run_block<F, kLanes>(s, b * kLanes, w);
  }
};

template <class F>
void run_blocks(Isa isa, const Stage& s, int begin, int end, const Scratch& w) {
  blocks_for_isa<LineBlocks<F>>(isa, s, begin, end, w);
}

// Whether this build and this CPU (and its OS) can run the loops for isa.
inline bool supported(Isa isa) {
#ifdef HEVDP_LINE_WIDE_BUILDS
  __builtin_cpu_init();
  switch (isa) {
    case Isa::kAvx512: return __builtin_cpu_supports("avx512f");
    case Isa::kAvx2: return __builtin_cpu_supports("avx2");
    default: return true;
  }
#else
  return isa == Isa::kBaseline;
#endif
}

inline Isa best_isa() {
  if (supported(Isa::kAvx512)) return Isa::kAvx512;
  if (supported(Isa::kAvx2)) return Isa::kAvx2;
  return Isa::kBaseline;
}

}  // namespace hevdp::dp::line
