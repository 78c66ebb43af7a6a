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
 * with these shapes (see model/p2_physics.h):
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
 * penalty). Candidates are ordered by total, then by the part before the
 * memory penalty, then by flat control index. This order lets a
 * structure-aware stage evaluate each pair once per non-memory state, keep
 * the best per next memory value, and add the penalties per state, with the
 * same bits as the full grid.
 *
 * Line form (optional, used by the vectorized CPU stage). A model whose only
 * state dimension besides the memory dimensions is continuous, whose stage
 * cost does not depend on that dimension and whose next memory values depend
 * on the control only may also provide
 *   dp_real <model>_line_cost(params, inter)
 *             the stage cost without the memory penalty; not below INFINITY
 *             when the control is infeasible at this stage for every state.
 *   dp_real <model>_line_next(params, inter, sinter, sinter_stride, x)
 *             the next value of the continuous dimension from its value x,
 *             INFINITY when the pair is infeasible; state intermediate i is
 *             sinter[i * sinter_stride] (lanes of states side by side).
 *             Written with selects, not branches, so that a loop over x
 *             vectorizes.
 *   void    <model>_line_memory(params, inter, u, x_next)
 *             the next memory values.
 * Its transition must be exactly these three put together (p2_transition).
 */
#ifndef HEVDP_DP_COMMON_H
#define HEVDP_DP_COMMON_H

#ifdef __OPENCL_VERSION__
#pragma OPENCL FP_CONTRACT OFF
#define DP_GLOBAL __global
#define DP_INLINE inline
#else
#include <math.h> /* INFINITY and sqrt, the C names the kernels use too */
#define DP_GLOBAL
#define DP_INLINE static inline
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
} dp_state_grid;

DP_INLINE int dp_state_index(const dp_state_grid* g, int flat, int d) {
  return (flat / g->stride[d]) % g->size[d];
}

DP_INLINE dp_real dp_state_value(const dp_state_grid* g, int d, int i) {
  if (g->kind[d] == DP_DISCRETE) return (dp_real)i;
  return g->lo[d] + (dp_real)i * g->step[d];
}

/* Linear blend that never turns an infinite cost-to-go with zero weight into
 * NaN: weight 0 or 1 returns the end itself. */
DP_INLINE dp_real dp_lerp(dp_real a, dp_real b, dp_real w) {
  dp_real blend = a * ((dp_real)1 - w) + b * w;
  int at_a = w == (dp_real)0;
  int at_b = w == (dp_real)1;
  return at_a ? a : (at_b ? b : blend);
}

/* The steps of locating a continuous value t (in grid steps from lo) on a
 * dimension of `size` nodes, shared by dp_interpolate and
 * dp_interpolate_line. Loops over them vectorize only without branches, and
 * the compiler may not evaluate a comparison or an operation the source does
 * not (it could raise a floating-point flag): hence selects of values
 * computed up front and & | instead of && ||, here and in the model's line
 * form. (int)(t + 0.5) truncates toward zero, which is rounding for
 * t > -0.5. */
DP_INLINE int dp_on_dimension(dp_real t, int size) {
  return (t >= (dp_real)(-DP_SNAP_STEPS)) & (t <= (dp_real)(size - 1) + (dp_real)DP_SNAP_STEPS);
}
DP_INLINE dp_real dp_snap_to_node(dp_real t) {
  int nearest = (int)(t + (dp_real)0.5);
  int snaps = (t - (dp_real)nearest <= (dp_real)DP_SNAP_STEPS) & ((dp_real)nearest - t <= (dp_real)DP_SNAP_STEPS);
  return snaps ? (dp_real)nearest : t;
}
DP_INLINE int dp_lower_node(dp_real t, int size) {
  int i0 = (int)t;
  return i0 > size - 2 ? size - 2 : i0;
}
/* A discrete next value must be an exact index. */
DP_INLINE int dp_is_index(dp_real x, int size) {
  return x >= (dp_real)0 && x <= (dp_real)(size - 1) && (dp_real)(int)x == x;
}

/* Cost-to-go at an arbitrary next state: multilinear in the continuous
 * dimensions, exact index in the discrete ones. A next state off the grid
 * (or a discrete value that is not an exact index) costs INFINITY.
 * Corners are reduced along the continuous dimensions in increasing order. */
DP_INLINE dp_real dp_interpolate(const dp_state_grid* g, DP_GLOBAL const dp_real* cost_to_go,
                                 const dp_real* x) {
  int base = 0;
  int n_cont = 0;
  int cont_stride[DP_MAX_DIMS];
  dp_real cont_weight[DP_MAX_DIMS];
  for (int d = 0; d < g->n_dims; ++d) {
    if (g->kind[d] == DP_DISCRETE) {
      if (!dp_is_index(x[d], g->size[d])) return INFINITY;
      base += (int)x[d] * g->stride[d];
    } else {
      dp_real t = (x[d] - g->lo[d]) * g->inv_step[d];
      if (!dp_on_dimension(t, g->size[d])) return INFINITY;
      t = dp_snap_to_node(t);
      int i0 = dp_lower_node(t, g->size[d]);
      base += i0 * g->stride[d];
      cont_stride[n_cont] = g->stride[d];
      cont_weight[n_cont] = t - (dp_real)i0;
      ++n_cont;
    }
  }
  /* Shortcuts with the same arithmetic as the general reduction below. */
  if (n_cont == 0) return cost_to_go[base];
  if (n_cont == 1) return dp_lerp(cost_to_go[base], cost_to_go[base + cont_stride[0]], cont_weight[0]);
  dp_real corner[DP_MAX_CORNERS];
  int n_corners = 1 << n_cont;
  for (int c = 0; c < n_corners; ++c) {
    int offset = base;
    for (int j = 0; j < n_cont; ++j)
      if ((c >> j) & 1) offset += cont_stride[j];
    corner[c] = cost_to_go[offset];
  }
  for (int j = 0; j < n_cont; ++j) {
    int n_pairs = n_corners >> (j + 1); /* not "half": a type in OpenCL C */
    for (int c = 0; c < n_pairs; ++c) corner[c] = dp_lerp(corner[2 * c], corner[2 * c + 1], cont_weight[j]);
  }
  return corner[0];
}

/* dp_interpolate on a grid with one continuous dimension (of `size` nodes
 * from lo, flat stride `stride`), at its value x, where `row` is the cost-to-go
 * shifted by the discrete dimensions' part of the flat index: the same bits.
 * In two halves around its two loads, for callers that gather them
 * separately: dp_line_node gives the lower node and the weight, and whether x
 * lies on the grid; dp_line_value blends the two loaded values. Branch-free
 * for loops over x: off the grid the index arithmetic runs on the stand-in
 * coordinate 0, so that every load stays inside the row. */
DP_INLINE int dp_line_node(dp_real lo, dp_real inv_step, int size, dp_real x, dp_real* weight, int* on) {
  dp_real t = (x - lo) * inv_step;
  *on = dp_on_dimension(t, size);
  t = dp_snap_to_node(*on ? t : (dp_real)0);
  int i0 = dp_lower_node(t, size);
  *weight = t - (dp_real)i0;
  return i0;
}
DP_INLINE dp_real dp_line_value(dp_real at_node, dp_real at_next_node, dp_real weight, int on) {
  dp_real value = dp_lerp(at_node, at_next_node, weight);
  return on ? value : INFINITY;
}
DP_INLINE dp_real dp_interpolate_line(DP_GLOBAL const dp_real* row, int stride, dp_real lo, dp_real inv_step,
                                      int size, dp_real x) {
  dp_real weight;
  int on;
  int i0 = dp_line_node(lo, inv_step, size, x, &weight, &on);
  return dp_line_value(row[i0 * stride], row[(i0 + 1) * stride], weight, on);
}

/* Stage cost plus cost-to-go; INFINITY when either is. */
DP_INLINE dp_real dp_total_cost(dp_real stage_cost, const dp_state_grid* g,
                                DP_GLOBAL const dp_real* cost_to_go_next, const dp_real* x_next) {
  if (!(stage_cost < INFINITY)) return INFINITY;
  return stage_cost + dp_interpolate(g, cost_to_go_next, x_next);
}

/* Total of a pair from the part before the memory penalty. */
DP_INLINE dp_real dp_add_memory_penalty(dp_real before_memory, dp_real memory_penalty) {
  dp_real total = before_memory + memory_penalty;
  return before_memory < INFINITY ? total : INFINITY;
}

/* The argmin's order (see the top of this file). Infinite or NaN totals never
 * win; the initial best is {INFINITY, INFINITY, 0}. */
typedef struct {
  dp_real total;
  dp_real before_memory;
  int control;
} dp_candidate;

DP_INLINE dp_candidate dp_no_candidate(void) {
  dp_candidate c;
  c.total = INFINITY;
  c.before_memory = INFINITY;
  c.control = 0;
  return c;
}

/* Every comparison up front, so that loops over candidates vectorize. */
DP_INLINE int dp_better(dp_real total, dp_real before_memory, int control, dp_real best_total,
                        dp_real best_before_memory, int best_control) {
  int finite = total < INFINITY;
  int total_differs = total != best_total;
  int total_less = total < best_total;
  int before_differs = before_memory != best_before_memory;
  int before_less = before_memory < best_before_memory;
  int control_less = control < best_control;
  int later_keys = before_differs ? before_less : control_less;
  return finite & (total_differs ? total_less : later_keys);
}

DP_INLINE int dp_is_better(dp_real total, dp_real before_memory, int control, const dp_candidate* best) {
  return dp_better(total, before_memory, control, best->total, best->before_memory, best->control);
}

DP_INLINE void dp_take(dp_candidate* best, dp_real total, dp_real before_memory, int control) {
  best->total = total;
  best->before_memory = before_memory;
  best->control = control;
}

#endif
