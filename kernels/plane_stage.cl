/*
 * The stage for models in plane form (dp_common.h) on an OpenCL device; its
 * twin is fallback/plane_stage.hpp with the loops of fallback/plane_lanes.hpp.
 */
#pragma OPENCL FP_CONTRACT OFF

#ifdef DP_MODEL_PLANE_NEXT
/* dp_prepare_controls for the plane stage, plus each control's plane cost in
 * plane_cost[c], which every work item would otherwise repeat. */
__kernel void dp_prepare_plane_controls(int stage, __global const dp_real* params, __global const dp_real* exo,
                                        int n_exo, __global const dp_real* controls, int n_u, int n_controls,
                                        __global dp_real* inter, __global dp_real* plane_cost) {
  int c = get_global_id(0);
  if (c >= n_controls) return;
  dp_real u[DP_MAX_CONTROL_DIMS];
  dp_real out[DP_MAX_INTERMEDIATE];
  dp_prepare_one_control(params, exo, n_exo, stage, controls, n_u, c, inter, u, out);
  plane_cost[c] = DP_MODEL_PLANE_COST(params, out);
}

/* One work item per DP_LANES consecutive states (lanes of dp_lanes.h) of a
 * grid of two continuous dimensions: neighbouring work items hold
 * neighbouring states along dimension 1, whose next states mostly lie on
 * neighbouring nodes, so that a GPU's loads of the next stage's rows
 * coalesce. A control infeasible at this stage (dp_prepare_plane_controls) is
 * skipped by every work item alike. The next stage's violation is one value
 * where uniform_mismatch says so (dp_check_uniform_violation, run once per
 * row); then it needs no loads (dp_plane_value_uniform). Lanes past the last
 * state repeat it and are not stored. memory_penalty: the one entry of the
 * penalty table (no memory dimension). */
__kernel void dp_plane_stage(dp_ring_rows rows, __global const dp_real* params, __global const dp_state_grid* grid_in,
                             int n_controls, __global const dp_real* inter, __global const dp_real* states,
                             __global const dp_real* sinter, __global const dp_real* memory_penalty,
                             __global dp_real* cost_to_go_ring, __global dp_real* violation_ring,
                             __global uint* policy_ring, __global const dp_real* plane_cost,
                             __global int* uniform_mismatch) {
  int first = get_global_id(0) * DP_LANES;
  dp_state_grid g = *grid_in;
  if (first >= g.n_states) return;
  if (first == 0) uniform_mismatch[rows.out / g.n_states] = 0; /* for the check that follows this kernel */
  int is_uniform = uniform_mismatch[rows.next / g.n_states] == 0;
  dp_real uniform = violation_ring[rows.next];
  dp_real x0_values[DP_LANES];
  dp_real x1_values[DP_LANES];
  dp_real si_values[DP_MAX_STATE_INTERMEDIATE][DP_LANES];
  for (int l = 0; l < DP_LANES; ++l) {
    int s = min(first + l, g.n_states - 1);
    x0_values[l] = states[s * DP_MAX_DIMS];
    x1_values[l] = states[s * DP_MAX_DIMS + 1];
    for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i)
      si_values[i][l] = sinter[s * DP_MODEL_N_STATE_INTERMEDIATE + i];
  }
  dp_lane_real x0 = DP_LANE_LOAD(x0_values);
  dp_lane_real x1 = DP_LANE_LOAD(x1_values);
  dp_lane_real si[DP_MAX_STATE_INTERMEDIATE];
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) si[i] = DP_LANE_LOAD(si_values[i]);
  int stride0 = g.stride[0];
  __global const dp_real* row = cost_to_go_ring + rows.next;
  __global const dp_real* violation_row = violation_ring + rows.next;

  dp_lane_real group_violation_key;
  dp_lane_real group_before;
  dp_lane_int group_control;
  dp_clear_candidates(1, &group_violation_key, &group_before, &group_control);
  dp_lane_real least_violation = (dp_lane_real)INFINITY;
  for (int c = 0; c < n_controls; ++c) {
    dp_real cost = plane_cost[c];
    if (!(cost < INFINITY)) continue;
    dp_real in[DP_MAX_INTERMEDIATE];
    for (int i = 0; i < DP_MODEL_N_INTERMEDIATE; ++i) in[i] = inter[c * DP_MODEL_N_INTERMEDIATE + i];
    dp_lane_real x1_next;
    dp_lane_real x0_next = DP_MODEL_PLANE_NEXT(params, in, si, 1, x0, x1, &x1_next);
    dp_lane_real weight0;
    dp_lane_real weight1;
    dp_lane_real outside;
    dp_lane_int valid;
    dp_lane_int corner = dp_plane_node(&g, stride0, 1, x0_next, x1_next, &weight0, &weight1, &outside, &valid);
    int run = DP_LANE_CONSECUTIVE(corner);
    dp_lane_real c00 = DP_LANE_GATHER(row, corner, run);
    dp_lane_real c10 = DP_LANE_GATHER(row, corner + stride0, run);
    dp_lane_real c01 = DP_LANE_GATHER(row, corner + 1, run);
    dp_lane_real c11 = DP_LANE_GATHER(row, corner + stride0 + 1, run);
    dp_lane_real violation;
    dp_lane_real value;
    if (is_uniform)
      value = dp_plane_value_uniform(c00, c10, c01, c11, weight0, weight1, uniform, outside, valid, &violation);
    else
      value = dp_plane_value(c00, c10, c01, c11, DP_LANE_GATHER(violation_row, corner, run),
                             DP_LANE_GATHER(violation_row, corner + stride0, run),
                             DP_LANE_GATHER(violation_row, corner + 1, run),
                             DP_LANE_GATHER(violation_row, corner + stride0 + 1, run), weight0, weight1, outside,
                             valid, &violation);
    dp_lane_real before = cost + value;
    least_violation = dp_least(least_violation, violation);
    dp_offer_to_group(dp_violation_key(violation), before, (dp_lane_int)c, &group_violation_key, &group_before,
                      &group_control);
  }
  int group = 0;
  dp_lane_real best_violation_key, best_total, best_before;
  dp_lane_int best_control;
  dp_best_over_groups(1, &group, 1, memory_penalty, &group_violation_key, &group_before, &group_control,
                      &best_violation_key, &best_total, &best_before, &best_control);
  dp_real totals[DP_LANES];
  dp_real least_values[DP_LANES];
  dp_real controls_taken[DP_LANES];
  DP_LANE_STORE(best_total, totals);
  DP_LANE_STORE(least_violation, least_values);
  DP_LANE_STORE(DP_LANE_REAL(best_control), controls_taken);
  for (int l = 0; l < DP_LANES && first + l < g.n_states; ++l) {
    cost_to_go_ring[rows.out + first + l] = totals[l];
    violation_ring[rows.out + first + l] = least_values[l];
    policy_ring[rows.policy + first + l] = (uint)controls_taken[l];
  }
}
#endif
