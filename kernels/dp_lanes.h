/*
 * The arithmetic of the line form (dp_common.h) that runs once per state:
 * locating a value on the line, blending the cost-to-go, adding the memory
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
 *   DP_LANE_GATHER(row, i)       row[i] per lane
 *   DP_LANE_LOAD(v), DP_LANE_STORE(lanes, v)  lanes from/to consecutive values
 *   DP_LANE_FN                   how these functions are declared
 * Masks are what a comparison gives: 0 or 1 in scalars, 0 or -1 in OpenCL
 * vectors; only & | and ?: combine them, which treat both alike.
 */

/* Linear blend that never turns an infinite cost-to-go with zero weight into
 * NaN: weight 0 or 1 returns the end itself. */
DP_LANE_FN dp_lane_real dp_lerp(dp_lane_real a, dp_lane_real b, dp_lane_real w) {
  dp_lane_real blend = a * ((dp_real)1 - w) + b * w;
  dp_lane_int at_a = w == (dp_real)0;
  dp_lane_int at_b = w == (dp_real)1;
  return at_a ? a : (at_b ? b : blend);
}

/* The steps of locating a continuous value t (in grid steps from lo) on a
 * dimension of `size` nodes, shared by dp_interpolate and
 * dp_interpolate_line. Loops over them vectorize only without branches, and
 * the compiler may not evaluate a comparison or an operation the source does
 * not (it could raise a floating-point flag): hence selects of values
 * computed up front and & | instead of && ||, here and in the model's line
 * form. Converting t + 0.5 truncates toward zero, which is rounding for
 * t > -0.5. */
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

/* dp_interpolate on a grid with one continuous dimension (of `size` nodes
 * from lo, flat stride `stride`), at its value x, where `row` is the cost-to-go
 * shifted by the discrete dimensions' part of the flat index: the same bits.
 * In two halves around its two loads, for callers that gather them
 * separately: dp_line_node gives the lower node and the weight, and whether x
 * lies on the grid; dp_line_value blends the two loaded values. Branch-free
 * for loops over x: off the grid the index arithmetic runs on the stand-in
 * coordinate 0, so that every load stays inside the row. */
DP_LANE_FN dp_lane_int dp_line_node(dp_real lo, dp_real inv_step, int size, dp_lane_real x, dp_lane_real* weight,
                                    dp_lane_int* on) {
  dp_lane_real t = (x - lo) * inv_step;
  *on = dp_on_dimension(t, size);
  t = dp_snap_to_node(*on ? t : (dp_lane_real)0);
  dp_lane_int i0 = dp_lower_node(t, size);
  *weight = t - DP_LANE_REAL(i0);
  return i0;
}
DP_LANE_FN dp_lane_real dp_line_value(dp_lane_real at_node, dp_lane_real at_next_node, dp_lane_real weight,
                                      dp_lane_int on) {
  dp_lane_real value = dp_lerp(at_node, at_next_node, weight);
  return on ? value : (dp_lane_real)INFINITY;
}
DP_LANE_FN dp_lane_real dp_interpolate_line(DP_GLOBAL const dp_real* row, int stride, dp_real lo, dp_real inv_step,
                                            int size, dp_lane_real x) {
  dp_lane_real weight;
  dp_lane_int on;
  dp_lane_int i0 = dp_line_node(lo, inv_step, size, x, &weight, &on);
  return dp_line_value(DP_LANE_GATHER(row, i0 * stride), DP_LANE_GATHER(row, (i0 + 1) * stride), weight, on);
}

/* Total of a pair from the part before the memory penalty. */
DP_LANE_FN dp_lane_real dp_add_memory_penalty(dp_lane_real before_memory, dp_real memory_penalty) {
  dp_lane_real total = before_memory + memory_penalty;
  return before_memory < INFINITY ? total : (dp_lane_real)INFINITY;
}

/* The argmin's order (see the top of dp_common.h): whether a candidate beats
 * the best so far. Infinite or NaN totals never win. Every comparison up
 * front, so that loops over candidates vectorize. */
DP_LANE_FN dp_lane_int dp_better(dp_lane_real total, dp_lane_real before_memory, dp_lane_int control,
                                 dp_lane_real best_total, dp_lane_real best_before_memory, dp_lane_int best_control) {
  dp_lane_int finite = total < INFINITY;
  dp_lane_int total_differs = total != best_total;
  dp_lane_int total_less = total < best_total;
  dp_lane_int before_differs = before_memory != best_before_memory;
  dp_lane_int before_less = before_memory < best_before_memory;
  dp_lane_int control_less = control < best_control;
  dp_lane_int later_keys = before_differs ? before_less : control_less;
  return finite & (total_differs ? total_less : later_keys);
}
