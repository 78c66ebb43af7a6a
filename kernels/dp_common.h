/*
 * Generic dynamic-programming arithmetic, shared verbatim by the scalar C++
 * reference (fallback/) and the OpenCL kernels (the .cl files in kernels/).
 *
 * Written in the common subset of C++17 and OpenCL C 1.2: plain structs, no
 * templates, no std::, only + - * / sqrt and comparisons. Bit identity between
 * the two sides rests on this file being the one definition of how a
 * cost-to-go is interpolated and how an argmin breaks ties.
 *
 * A model plugs in by providing, in its own shared header, four functions
 * with these shapes (see model/p2/p2_physics.h):
 *   void    <model>_prepare_control(params, exo, u, inter)
 *             per (stage, control): the part of the stage that does not
 *             depend on the state (DynaProg calls this "splitting the model").
 *   void    <model>_prepare_state(params, x, sinter)
 *             per state: what depends on the state only (e.g. table
 *             lookups), shared by all controls and stages. It must not read
 *             the memory dimensions of x either.
 *   dp_real <model>_transition(params, exo, inter, sinter, x, u, x_next)
 *             per (stage, state, control): the stage cost without the memory
 *             penalty, or INFINITY when the pair is infeasible; fills x_next.
 *             It must not read the memory dimensions of x.
 *   dp_real <model>_memory_penalty(params, x, x_next)
 *             the part of the stage cost that depends on the memory
 *             dimensions: discrete state dimensions that remember the last
 *             control (p2: previous gear, previous engine state). It reads
 *             only the memory dimensions of x and x_next.
 *
 * The total of a pair is ((stage cost + cost-to-go at x_next) + memory
 * penalty). Constraints are handled by the level-set method (Elbert,
 * Ebbesen, Guzzella, IEEE TCST 2013; docs/dp_engine.md): a second value
 * function, the violation, is propagated and interpolated like the
 * cost-to-go; a pair's violation is the next state's (or its distance past a
 * grid edge), and a state's is the least over its pairs. Candidates are
 * ordered by violation key (0 for every pair that keeps the constraints),
 * then by total, then by the part before the memory penalty, then by flat
 * control index. This order lets a structure-aware stage evaluate each pair
 * once per non-memory state, keep the best per next memory value, and add
 * the penalties per state, with the same bits as the full grid.
 *
 * Line form (optional, used by the vectorized CPU stage and the line-form
 * OpenCL kernel). A model whose only state dimension besides the memory
 * dimensions is continuous, whose stage cost does not depend on that
 * dimension and whose next memory values depend on the control only may also
 * provide
 *   dp_real <model>_line_cost(params, inter)
 *             the stage cost without the memory penalty; not below INFINITY
 *             when the control is infeasible at this stage for every state.
 *   dp_lane_real <model>_line_next(params, inter, sinter, sinter_stride, x)
 *             the next value of the continuous dimension from its value x,
 *             INFINITY when the pair is infeasible; state intermediate i is
 *             sinter[i * sinter_stride] (lanes of states side by side).
 *             Written with selects, not branches, so that a loop over x
 *             vectorizes, and in the lane types of dp_lanes.h, in a header
 *             without include guard that the model's header includes: the
 *             OpenCL program stamps it again with vector lanes
 *             (model/p2/p2_lanes.h).
 *   void    <model>_line_memory(params, inter, u, x_next)
 *             the next memory values.
 * Its transition must be exactly these three put together (p2_transition).
 *
 * Plane form (optional, used by the vectorized CPU plane stage and the
 * plane-form OpenCL kernel). A model on a grid of exactly two state
 * dimensions, both continuous, no memory dimensions, whose stage cost does
 * not depend on the state, may also provide
 *   dp_real <model>_plane_cost(params, inter)
 *             the stage cost (there is no memory penalty to leave out);
 *             INFINITY only for a control infeasible at this stage for
 *             every state (never needed, but allowed).
 *   dp_lane_real <model>_plane_next(params, inter, sinter, sinter_stride, x0, x1, x1_next)
 *             the next value of dimension 0, INFINITY when the pair is
 *             infeasible, and dimension 1's in *x1_next (dp_lane_real*);
 *             state intermediate i is sinter[i * sinter_stride]. Selects,
 *             not branches, in lane types, in the model's lanes header, as
 *             the line form's line_next (tests/plane_lanes.h).
 * Its transition must be exactly these two put together
 * (tests/plane_model.h), and its memory penalty a constant (it reads no
 * dimension). The stages lay lanes along dimension 1 (stride 1) and
 * interpolate with dp_plane_node and dp_plane_value (dp_lanes.h), which are
 * dp_locate and dp_blend's arithmetic for two continuous dimensions.
 */
#ifndef HEVDP_DP_COMMON_H
#define HEVDP_DP_COMMON_H

#ifdef __OPENCL_VERSION__
#pragma OPENCL FP_CONTRACT OFF
#define DP_GLOBAL __global
#define DP_INLINE inline
/* dp_lanes.h is stamped per lane width with the same names. */
#define DP_OVERLOADABLE __attribute__((overloadable))
#define DP_SIMD_LOOP
#else
#include <math.h> /* INFINITY and sqrt, the C names the kernels use too */
#define DP_GLOBAL
#define DP_INLINE static inline
#define DP_OVERLOADABLE
/* Lanes of the vectorized CPU loops (fallback/line_lanes.hpp): each
 * iteration is independent, so the compiler may run them side by side. */
#define DP_SIMD_LOOP _Pragma("omp simd")
#endif

/* Double only: the kernels need cl_khr_fp64 (see docs/opencl.md). */
typedef double dp_real;

#define DP_MAX_DIMS 4
#define DP_MAX_CORNERS 16 /* 2^DP_MAX_DIMS */
#define DP_MAX_CONTROL_DIMS 4
#define DP_MAX_INTERMEDIATE 8
#define DP_MAX_STATE_INTERMEDIATE 8
#define DP_MAX_EXO 4

/* A continuous next state within this many grid steps of a node is taken as
 * that node. Without it, a state that should stay put (zero battery current
 * at standstill) lands a rounding error beside its node, its cost-to-go then
 * depends on a neighbour, and an infeasible grid edge creeps one node inward
 * per such stage until no state is feasible. */
#define DP_SNAP_STEPS 1e-9

#define DP_CONTINUOUS 0
#define DP_DISCRETE 1

/* State grid. Flat index = sum_d index_d * stride_d, the last dimension
 * fastest. Continuous dimensions are uniform (value = lo + i * step);
 * discrete dimensions take the values 0 .. size-1. All ints come first and
 * their count is even, so the layout is the same on host and device. */
typedef struct {
  int n_dims;
  int n_states;
  int kind[DP_MAX_DIMS];
  int size[DP_MAX_DIMS];
  int stride[DP_MAX_DIMS];
  dp_real lo[DP_MAX_DIMS];
  dp_real step[DP_MAX_DIMS];
  dp_real inv_step[DP_MAX_DIMS]; /* 1 / step, so that locating a state multiplies */
  /* What one step past an edge counts in the level-set value (dp_line_node):
   * the step times the dimension's edge weight (host/dp_grid.hpp), the step
   * itself where the weight is 1. */
  dp_real violation_per_step[DP_MAX_DIMS];
} dp_state_grid;

/* The rows of the OpenCL rings a stage kernel reads and writes, as flat
 * offsets: the next stage's cost-to-go and violation, this stage's outputs
 * and its policy: the first argument of every stage kernel. */
typedef struct {
  int next;
  int out;
  int policy;
} dp_ring_rows;

DP_INLINE int dp_state_index(const dp_state_grid* g, int flat, int d) {
  return (flat / g->stride[d]) % g->size[d];
}

DP_INLINE dp_real dp_state_value(const dp_state_grid* g, int d, int i) {
  if (g->kind[d] == DP_DISCRETE) return (dp_real)i;
  return g->lo[d] + (dp_real)i * g->step[d];
}

/* Grid state `flat`'s values, zero past the grid's dimensions: made the one
 * way by every backend and by the checkpointed forward pass's cones, whose
 * bits must be the stages'. */
DP_INLINE void dp_state_values(const dp_state_grid* g, int flat, dp_real* x) {
  for (int d = 0; d < DP_MAX_DIMS; ++d)
    x[d] = d < g->n_dims ? dp_state_value(g, d, dp_state_index(g, flat, d)) : (dp_real)0;
}

/* The line form's per-state arithmetic (dp_lanes.h), here with one state
 * per lane; kernels/dp_vector_lanes.h stamps it again for OpenCL vectors. */
#define dp_lane_real dp_real
#define dp_lane_int int
#define DP_LANE_INT(x) ((int)(x))
#define DP_LANE_REAL(i) ((dp_real)(i))
#define DP_LANE_CONSECUTIVE(i) 1 /* one lane: nothing to run together */
#define DP_LANE_GATHER(row, i, consecutive) ((void)(consecutive), (row)[i])
#define DP_LANE_LOAD(values) ((values)[0]) /* dp_lane_real from DP_LANES consecutive values, and back */
#define DP_LANE_STORE(lanes, values) ((values)[0] = (lanes))
#if defined(__GNUC__) && !defined(__OPENCL_VERSION__)
/* Inlined into the vectorized CPU loops, which are built per instruction set
 * (fallback/line_lanes.hpp): a call would run the baseline build. */
#define DP_LANE_FN DP_INLINE DP_OVERLOADABLE __attribute__((always_inline))
#else
#define DP_LANE_FN DP_INLINE DP_OVERLOADABLE
#endif
#include "dp_lanes.h"

/* A discrete next value must be an exact index. */
DP_INLINE int dp_is_index(dp_real x, int size) {
  return x >= (dp_real)0 && x <= (dp_real)(size - 1) && (dp_real)(int)x == x;
}

/* Where a next state lies on the grid: the flat index of its lowest corner,
 * the continuous dimensions' strides and weights, and how far it lies past
 * the grid's edges (the largest distance over the continuous dimensions,
 * each located at its edge; -INFINITY on the grid; dp_line_node). Not valid: a discrete value that
 * is not an exact index, or a continuous one that is not a number (an
 * infeasible pair). */
typedef struct {
  int valid;
  int base;
  int index[DP_MAX_DIMS]; /* per dimension: its (lowest) node, which base sums */
  int n_cont;
  int cont_stride[DP_MAX_DIMS];
  dp_real cont_weight[DP_MAX_DIMS];
  dp_real outside;
} dp_location;

DP_INLINE void dp_locate(const dp_state_grid* g, const dp_real* x, dp_location* loc) {
  loc->valid = 1;
  loc->base = 0;
  loc->n_cont = 0;
  loc->outside = -INFINITY; /* on the grid (dp_line_node) */
  for (int d = 0; d < g->n_dims; ++d) {
    if (g->kind[d] == DP_DISCRETE) {
      if (!dp_is_index(x[d], g->size[d])) {
        loc->valid = 0;
        return;
      }
      loc->index[d] = (int)x[d];
      loc->base += (int)x[d] * g->stride[d];
    } else {
      dp_real weight;
      dp_real outside;
      int valid;
      int i0 = dp_line_node(g->lo[d], g->violation_per_step[d], g->inv_step[d], g->size[d], x[d], &weight, &outside,
                            &valid);
      if (!valid) {
        loc->valid = 0;
        return;
      }
      loc->index[d] = i0;
      loc->base += i0 * g->stride[d];
      loc->cont_stride[loc->n_cont] = g->stride[d];
      loc->cont_weight[loc->n_cont] = weight;
      loc->n_cont += 1;
      if (outside > loc->outside) loc->outside = outside;
    }
  }
}

/* A value function (one value per state) at a located state: multilinear in
 * the continuous dimensions, corners reduced along them in increasing order. */
DP_INLINE dp_real dp_blend(const dp_location* loc, DP_GLOBAL const dp_real* values) {
  int base = loc->base;
  int n_cont = loc->n_cont;
  /* Shortcuts with the same arithmetic as the general reduction below. */
  if (n_cont == 0) return values[base];
  if (n_cont == 1) return dp_lerp(values[base], values[base + loc->cont_stride[0]], loc->cont_weight[0]);
  if (n_cont == 2) {
    int s0 = loc->cont_stride[0];
    int s1 = loc->cont_stride[1];
    return dp_bilerp(values[base], values[base + s0], values[base + s1], values[base + s0 + s1], loc->cont_weight[0],
                     loc->cont_weight[1]);
  }
  dp_real corner[DP_MAX_CORNERS] = {0}; /* all set below; GCC cannot tell */
  int n_corners = 1 << n_cont;
  for (int c = 0; c < n_corners; ++c) {
    int offset = base;
    for (int j = 0; j < n_cont; ++j)
      if ((c >> j) & 1) offset += loc->cont_stride[j];
    corner[c] = values[offset];
  }
  for (int j = 0; j < n_cont; ++j) {
    int n_pairs = n_corners >> (j + 1); /* not "half": a type in OpenCL C */
    for (int c = 0; c < n_pairs; ++c) corner[c] = dp_lerp(corner[2 * c], corner[2 * c + 1], loc->cont_weight[j]);
  }
  return corner[0];
}

/* A value function at an arbitrary state; a state past the grid's edges
 * takes the value at the nearest edge, an invalid one (dp_locate) INFINITY. */
DP_INLINE dp_real dp_interpolate(const dp_state_grid* g, DP_GLOBAL const dp_real* values, const dp_real* x) {
  dp_location loc;
  dp_locate(g, x, &loc);
  return loc.valid ? dp_blend(&loc, values) : INFINITY;
}

/* A pair's part before the memory penalty: stage cost plus the cost-to-go
 * at x_next, INFINITY when either is or x_next is invalid. *violation gets
 * its level-set value (dp_past_edge), INFINITY where the cost-to-go is. */
DP_INLINE dp_real dp_evaluate_pair(dp_real stage_cost, const dp_state_grid* g, DP_GLOBAL const dp_real* cost_to_go_next,
                                   DP_GLOBAL const dp_real* violation_next, const dp_real* x_next,
                                   dp_real* violation) {
  *violation = INFINITY;
  if (!(stage_cost < INFINITY)) return INFINITY;
  dp_location loc;
  dp_locate(g, x_next, &loc);
  if (!loc.valid) return INFINITY;
  dp_real value = dp_blend(&loc, cost_to_go_next);
  *violation = value < INFINITY ? dp_past_edge(dp_blend(&loc, violation_next), loc.outside) : INFINITY;
  return stage_cost + value;
}

/* The state's best candidate in the argmin's order (dp_better). */
typedef struct {
  dp_real violation_key;
  dp_real total;
  dp_real before_memory;
  int control;
} dp_candidate;

DP_INLINE dp_candidate dp_no_candidate(void) {
  dp_candidate c;
  c.violation_key = INFINITY;
  c.total = INFINITY;
  c.before_memory = INFINITY;
  c.control = 0;
  return c;
}

/* The groups that hold a candidate, a finite part before the memory penalty
 * (dp_offer_to_group), in increasing order into list (for
 * dp_best_over_groups); returns how many. */
DP_INLINE int dp_groups_with_candidates(const dp_real* group_before_memory, int n_groups, int* list) {
  int n = 0;
  for (int k = 0; k < n_groups; ++k)
    if (group_before_memory[k] < INFINITY) list[n++] = k;
  return n;
}

DP_INLINE void dp_offer_candidate(dp_candidate* best, dp_real violation, dp_real before_memory, int control,
                                  dp_real memory_penalty) {
  dp_offer(dp_violation_key(violation), before_memory, control, memory_penalty, &best->violation_key, &best->total,
           &best->before_memory, &best->control);
}

#endif
