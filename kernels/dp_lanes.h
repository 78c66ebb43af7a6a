/*
 * The arithmetic of the line and plane forms (dp_common.h) that runs once per
 * state: locating a next state, blending the cost-to-go, adding the memory
 * penalty and the argmin's order. Written once, generic in the lane type, and
 * stamped once per lane width (no include guard on purpose):
 *   - dp_common.h includes it with one state per lane (dp_lane_real is
 *     dp_real, dp_lane_int is int): the scalar reference, the vectorized CPU
 *     loops (fallback/line_lanes.hpp) and the OpenCL kernels on GPUs;
 *   - the OpenCL program includes it a second time after
 *     kernels/dp_vector_lanes.h, with DP_LANES states per work item as
 *     OpenCL vectors (double8, long8), for CPU devices, whose compiler does
 *     not vectorize across work items around a loop over controls.
 * Every operation is element-wise and the same in both, so each lane gets
 * the bits of the scalar function. The lane macros:
 *   dp_lane_real, dp_lane_int    lane types of values and of masks/indices
 *   DP_LANE_INT(x), DP_LANE_REAL(i)  conversions (toward zero, exact)
 *   DP_LANE_CONSECUTIVE(i)       whether the lanes' indices are one run
 *   DP_LANE_GATHER(row, i, consecutive)  row[i] per lane, one load where
 *                                consecutive (DP_LANE_CONSECUTIVE(i)) says so
 *   DP_LANE_LOAD(v), DP_LANE_STORE(lanes, v)  lanes from/to consecutive values
 *   DP_LANE_FN                   how these functions are declared
 * Masks are what a comparison gives: 0 or 1 in scalars, 0 or -1 in OpenCL
 * vectors; only & | and ?: combine them, which treat both alike.
 */

/* Linear blend that never turns an infinite cost-to-go with zero weight into
 * NaN: weight 0 or 1 returns the end itself. Equal ends return their value
 * too, as the blend of exact arithmetic would: a level-set value that is one
 * constant across the grid stays that constant (dp_line_value_uniform). */
DP_LANE_FN dp_lane_real dp_lerp(dp_lane_real a, dp_lane_real b, dp_lane_real w) {
  dp_lane_real blend = a * ((dp_real)1 - w) + b * w;
  dp_lane_int at_a = (w == (dp_real)0) | (a == b);
  dp_lane_int at_b = w == (dp_real)1;
  return at_a ? a : (at_b ? b : blend);
}

/* The steps of locating a continuous value t (in grid steps from lo) on a
 * dimension of `size` nodes, shared by dp_locate and the line form. Loops
 * over them vectorize only without branches, and the compiler may not
 * evaluate a comparison or an operation the source does not (it could raise
 * a floating-point flag): hence selects of values computed up front and & |
 * instead of && ||, here and in the model's line form. Converting t + 0.5
 * truncates toward zero, which is rounding for t > -0.5. */
DP_LANE_FN dp_lane_int dp_on_dimension(dp_lane_real t, int size) {
  return (t >= (dp_real)(-DP_SNAP_STEPS)) & (t <= (dp_real)(size - 1) + (dp_real)DP_SNAP_STEPS);
}
DP_LANE_FN dp_lane_real dp_snap_to_node(dp_lane_real t) {
  dp_lane_real nearest = DP_LANE_REAL(DP_LANE_INT(t + (dp_real)0.5));
  dp_lane_int snaps = (t - nearest <= (dp_real)DP_SNAP_STEPS) & (nearest - t <= (dp_real)DP_SNAP_STEPS);
  return snaps ? nearest : t;
}
DP_LANE_FN dp_lane_int dp_lower_node(dp_lane_real t, int size) {
  dp_lane_int i0 = DP_LANE_INT(t);
  return i0 > size - 2 ? (dp_lane_int)(size - 2) : i0;
}

/* Where a continuous value x lies on a dimension of `size` nodes from lo:
 * the lower node of its interval and the weight of the upper one. A value
 * past an edge is located at that edge, and *outside is how far past it lies
 * (its steps past times violation_per_step: the dimension's own units times
 * its edge weight, dp_state_grid; -INFINITY on the grid, so that
 * dp_past_edge is one maximum): the level-set method counts
 * that distance as a constraint violation instead of making the cost-to-go
 * infinite there (docs/dp_engine.md). *valid is false for INFINITY or NaN
 * (an infeasible pair); the index arithmetic then runs on the stand-in
 * coordinate 0, so that every load stays inside the row. Branch-free for
 * loops over x. */
DP_LANE_FN dp_lane_int dp_line_node(dp_real lo, dp_real violation_per_step, dp_real inv_step, int size, dp_lane_real x,
                                    dp_lane_real* weight, dp_lane_real* outside, dp_lane_int* valid) {
  dp_lane_real t = (x - lo) * inv_step;
  *valid = (t > -INFINITY) & (t < INFINITY);
  t = dp_snap_to_node(*valid ? t : (dp_lane_real)0);
  dp_real top = (dp_real)(size - 1);
  dp_lane_int below = t < (dp_real)0;
  dp_lane_int above = t > top;
  dp_lane_real past = below ? -t : t - top;
  *outside = (below | above) ? past * violation_per_step : (dp_lane_real)(-INFINITY);
  t = below ? (dp_lane_real)0 : (above ? (dp_lane_real)top : t);
  dp_lane_int i0 = dp_lower_node(t, size);
  *weight = t - DP_LANE_REAL(i0);
  return i0;
}

/* The level-set value of a pair (Elbert, Ebbesen, Guzzella 2013): the next
 * stage's violation interpolated at the next state, or, past a grid edge,
 * the larger of that and the distance past the edge. <= 0: the constraints
 * can still be met from the next state. */
DP_LANE_FN dp_lane_real dp_past_edge(dp_lane_real violation, dp_lane_real outside) {
  return outside > violation ? outside : violation;
}

/* The second half of the line form's interpolation, after the two loads of
 * each value function at the nodes dp_line_node found: the cost-to-go
 * (INFINITY for an infeasible pair) and, in *violation, the level-set value
 * (INFINITY where the cost-to-go is), as dp_evaluate_pair. */
DP_LANE_FN dp_lane_real dp_line_value(dp_lane_real at_node, dp_lane_real at_next_node, dp_lane_real violation_at_node,
                                      dp_lane_real violation_at_next_node, dp_lane_real weight, dp_lane_real outside,
                                      dp_lane_int valid, dp_lane_real* violation) {
  dp_lane_real value = valid ? dp_lerp(at_node, at_next_node, weight) : (dp_lane_real)INFINITY;
  dp_lane_real h = dp_past_edge(dp_lerp(violation_at_node, violation_at_next_node, weight), outside);
  *violation = value < INFINITY ? h : (dp_lane_real)INFINITY;
  return value;
}

/* dp_line_value with the same bits where the violation at the next stage is
 * one value, `uniform`, at every state: its blend at the nodes is that value
 * (dp_lerp), so the violation needs no loads. Far from the final constraint
 * every state can still meet it, and the least violation is the same at all
 * of them: most stages of a mission. */
DP_LANE_FN dp_lane_real dp_line_value_uniform(dp_lane_real at_node, dp_lane_real at_next_node, dp_lane_real weight,
                                              dp_real uniform, dp_lane_real outside, dp_lane_int valid,
                                              dp_lane_real* violation) {
  dp_lane_real value = valid ? dp_lerp(at_node, at_next_node, weight) : (dp_lane_real)INFINITY;
  dp_lane_real h = dp_past_edge((dp_lane_real)uniform, outside);
  *violation = value < INFINITY ? h : (dp_lane_real)INFINITY;
  return value;
}

/* The plane form's interpolation (dp_common.h), two continuous dimensions:
 * where a next state (x0, x1) lies, as dp_locate finds it on a grid whose
 * only dimensions these are. Returns the flat index of its lowest corner,
 * node0 * stride0 + node1 * stride1 (the dimensions' strides in the rows
 * read, the grid's or a padded copy's); *outside is the larger of the two
 * dimensions' distances past an edge (dp_locate's maximum, from -INFINITY);
 * *valid is false when either value is not a number. */
DP_LANE_FN dp_lane_int dp_plane_node(const dp_state_grid* g, int stride0, int stride1, dp_lane_real x0, dp_lane_real x1,
                                     dp_lane_real* weight0, dp_lane_real* weight1, dp_lane_real* outside,
                                     dp_lane_int* valid) {
  dp_lane_real outside0;
  dp_lane_real outside1;
  dp_lane_int valid0;
  dp_lane_int valid1;
  dp_lane_int node0 =
      dp_line_node(g->lo[0], g->violation_per_step[0], g->inv_step[0], g->size[0], x0, weight0, &outside0, &valid0);
  dp_lane_int node1 =
      dp_line_node(g->lo[1], g->violation_per_step[1], g->inv_step[1], g->size[1], x1, weight1, &outside1, &valid1);
  *outside = outside1 > outside0 ? outside1 : outside0;
  *valid = valid0 & valid1;
  return node0 * stride0 + node1 * stride1;
}

/* The bilinear blend of dp_blend with two continuous dimensions: corners
 * c<i0><i1> (c10 one step along dimension 0), along dimension 0 first. */
DP_LANE_FN dp_lane_real dp_bilerp(dp_lane_real c00, dp_lane_real c10, dp_lane_real c01, dp_lane_real c11,
                                  dp_lane_real weight0, dp_lane_real weight1) {
  return dp_lerp(dp_lerp(c00, c10, weight0), dp_lerp(c01, c11, weight0), weight1);
}

/* dp_line_value for the plane form, after the loads of both value functions
 * at the four corners dp_plane_node found: the blends along dimension 0,
 * then dp_line_value's along dimension 1 (dp_bilerp's order). */
DP_LANE_FN dp_lane_real dp_plane_value(dp_lane_real c00, dp_lane_real c10, dp_lane_real c01, dp_lane_real c11,
                                       dp_lane_real v00, dp_lane_real v10, dp_lane_real v01, dp_lane_real v11,
                                       dp_lane_real weight0, dp_lane_real weight1, dp_lane_real outside,
                                       dp_lane_int valid, dp_lane_real* violation) {
  return dp_line_value(dp_lerp(c00, c10, weight0), dp_lerp(c01, c11, weight0), dp_lerp(v00, v10, weight0),
                       dp_lerp(v01, v11, weight0), weight1, outside, valid, violation);
}

/* dp_plane_value where the next stage's violation is one value everywhere
 * (dp_line_value_uniform): its bilinear blend is that value. */
DP_LANE_FN dp_lane_real dp_plane_value_uniform(dp_lane_real c00, dp_lane_real c10, dp_lane_real c01,
                                               dp_lane_real c11, dp_lane_real weight0, dp_lane_real weight1,
                                               dp_real uniform, dp_lane_real outside, dp_lane_int valid,
                                               dp_lane_real* violation) {
  return dp_line_value_uniform(dp_lerp(c00, c10, weight0), dp_lerp(c01, c11, weight0), weight1, uniform, outside,
                               valid, violation);
}

/* Total of a pair from the part before the memory penalty. */
DP_LANE_FN dp_lane_real dp_add_memory_penalty(dp_lane_real before_memory, dp_real memory_penalty) {
  dp_lane_real total = before_memory + memory_penalty;
  return before_memory < INFINITY ? total : (dp_lane_real)INFINITY;
}

/* The argmin's order (see the top of dp_common.h): whether a candidate beats
 * the best so far. Keys in turn: the violation key (0 for every candidate
 * that keeps the constraints, dp_violation_key), the total, the part before
 * the memory penalty, the flat control index. Infinite or NaN totals never
 * win. Every comparison up front, so that loops over candidates vectorize. */
DP_LANE_FN dp_lane_int dp_better(dp_lane_real violation_key, dp_lane_real total, dp_lane_real before_memory,
                                 dp_lane_int control, dp_lane_real best_violation_key, dp_lane_real best_total,
                                 dp_lane_real best_before_memory, dp_lane_int best_control) {
  dp_lane_int finite = total < INFINITY;
  dp_lane_int violation_differs = violation_key != best_violation_key;
  dp_lane_int violation_less = violation_key < best_violation_key;
  dp_lane_int total_differs = total != best_total;
  dp_lane_int total_less = total < best_total;
  dp_lane_int before_differs = before_memory != best_before_memory;
  dp_lane_int before_less = before_memory < best_before_memory;
  dp_lane_int control_less = control < best_control;
  dp_lane_int later_keys = before_differs ? before_less : control_less;
  dp_lane_int cost_keys = total_differs ? total_less : later_keys;
  return finite & (violation_differs ? violation_less : cost_keys);
}

/* A pair's violation key: among pairs that keep the constraints (level-set
 * value <= 0) only the cost counts; otherwise the least violation wins. */
DP_LANE_FN dp_lane_real dp_violation_key(dp_lane_real violation) {
  return violation > (dp_real)0 ? violation : (dp_lane_real)0;
}

/* The per-state reduction of every Bellman stage, in two steps written once
 * here; the loops around them differ between backends, their arithmetic does
 * not.
 * 1. dp_offer_to_group: a pair (in flat control order) against the best so
 *    far among the pairs with its next memory values (its group), by
 *    violation key and then the part before the memory penalty; strict, so
 *    the lowest index stays among equals. Within a group the memory penalty
 *    is one constant and x -> fl(x + p) is monotone, so the group's winner
 *    is also its winner in the full order of dp_better.
 * 2. dp_offer: a candidate (a group's best, or one pair in the full-grid
 *    reference), with the memory penalty into it, against the state's best
 *    in the full order. */
DP_LANE_FN void dp_offer_to_group(dp_lane_real violation_key, dp_lane_real before_memory, dp_lane_int control,
                                  dp_lane_real* group_violation_key, dp_lane_real* group_before_memory,
                                  dp_lane_int* group_control) {
  /* An infinite part before the memory penalty has an infinite violation
   * key (dp_line_value, dp_evaluate_pair), so it never replaces: no check. */
  dp_lane_int violation_differs = violation_key != *group_violation_key;
  dp_lane_int take = violation_differs ? violation_key < *group_violation_key : before_memory < *group_before_memory;
  *group_violation_key = take ? violation_key : *group_violation_key;
  *group_before_memory = take ? before_memory : *group_before_memory;
  *group_control = take ? control : *group_control;
}
DP_LANE_FN void dp_offer(dp_lane_real violation_key, dp_lane_real before_memory, dp_lane_int control,
                         dp_real memory_penalty, dp_lane_real* best_violation_key, dp_lane_real* best_total,
                         dp_lane_real* best_before_memory, dp_lane_int* best_control) {
  dp_lane_real total = dp_add_memory_penalty(before_memory, memory_penalty);
  dp_lane_int take = dp_better(violation_key, total, before_memory, control, *best_violation_key, *best_total,
                               *best_before_memory, *best_control);
  *best_violation_key = take ? violation_key : *best_violation_key;
  *best_total = take ? total : *best_total;
  *best_before_memory = take ? before_memory : *best_before_memory;
  *best_control = take ? control : *best_control;
}

/* The state's level-set value: the least violation over all its pairs. */
DP_LANE_FN dp_lane_real dp_least(dp_lane_real a, dp_lane_real b) { return b < a ? b : a; }

/* The structure-aware reduction around those two steps, for n_lanes states
 * side by side: per group (next memory values) and lane, the best
 * candidate at [group * n_lanes + lane]. Every backend's structure-aware
 * loop calls these three (fallback/structure_aware_stage.hpp,
 * fallback/line_lanes.hpp, kernels/structure_aware_stage.cl,
 * kernels/line_stage.cl); n_lanes is 1 where a lane type holds the states
 * (the scalar and OpenCL-vector kernels), the block's states in the
 * vectorized CPU loops.
 * dp_clear_candidates: no candidate yet in any of n slots (n_groups *
 * n_lanes for the groups). */
DP_LANE_FN void dp_clear_candidates(int n, dp_lane_real* violation_key, dp_lane_real* before_memory,
                                    dp_lane_int* control) {
  for (int i = 0; i < n; ++i) {
    violation_key[i] = (dp_lane_real)INFINITY;
    before_memory[i] = (dp_lane_real)INFINITY;
    control[i] = (dp_lane_int)0;
  }
}

/* A memory combination's argmin: every listed group's best with the memory
 * penalty into it (penalty_row[group]) offered in the full order (dp_offer),
 * groups in increasing order, into best_* (one per lane). Groups that hold
 * no candidate may be left out of the list: an infinite total never wins. */
DP_LANE_FN void dp_best_over_groups(int n_lanes, const int* groups, int n_listed, DP_GLOBAL const dp_real* penalty_row,
                                    const dp_lane_real* group_violation_key, const dp_lane_real* group_before_memory,
                                    const dp_lane_int* group_control, dp_lane_real* best_violation_key,
                                    dp_lane_real* best_total, dp_lane_real* best_before_memory,
                                    dp_lane_int* best_control) {
  dp_clear_candidates(n_lanes, best_violation_key, best_before_memory, best_control);
  for (int l = 0; l < n_lanes; ++l) best_total[l] = (dp_lane_real)INFINITY;
  for (int j = 0; j < n_listed; ++j) {
    int k = groups[j];
    dp_real penalty = penalty_row[k];
    DP_SIMD_LOOP
    for (int l = 0; l < n_lanes; ++l)
      dp_offer(group_violation_key[k * n_lanes + l], group_before_memory[k * n_lanes + l],
               group_control[k * n_lanes + l], penalty, &best_violation_key[l], &best_total[l],
               &best_before_memory[l], &best_control[l]);
  }
}
