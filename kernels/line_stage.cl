/*
 * The structure-aware stage for models in line form (dp_common.h) on an
 * OpenCL device; its twin is fallback/line_stage.hpp with the loops of
 * fallback/line_lanes.hpp.
 */
#pragma OPENCL FP_CONTRACT OFF

#ifdef DP_MODEL_LINE_NEXT
/* dp_prepare_controls for the line stage, plus per control what every work
 * item would otherwise repeat: line[2c] the line cost, INFINITY also when
 * the next memory values are off the grid; line[2c + 1] the group. */
__kernel void dp_prepare_line_controls(int stage, __global const dp_real* params, __global const dp_real* exo,
                                       int n_exo, __global const dp_real* controls, int n_u, int n_controls,
                                       __global dp_real* inter, __global const dp_state_grid* grid_in,
                                       __global const int* memory_layout, __global dp_real* line) {
  int c = get_global_id(0);
  if (c >= n_controls) return;
  dp_state_grid g = *grid_in;
  dp_real u[DP_MAX_CONTROL_DIMS];
  dp_real out[DP_MAX_INTERMEDIATE];
  dp_prepare_one_control(params, exo, n_exo, stage, controls, n_u, c, inter, u, out);
  dp_real cost = DP_MODEL_LINE_COST(params, out);
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  DP_MODEL_LINE_MEMORY(params, out, u, x_next);
  int k = dp_group_of(memory_layout, &g, x_next);
  line[2 * c] = k >= 0 && cost < INFINITY ? cost : INFINITY;
  line[2 * c + 1] = (dp_real)(k >= 0 ? k : 0);
}

/* One work item per DP_LANES consecutive base states (lanes of dp_lanes.h),
 * whose only non-memory dimension line_dim is continuous. A control
 * infeasible at this stage, or whose next memory values are off the grid
 * (dp_prepare_line_controls), is skipped by every work item alike; the rest
 * is the line form's selects. The memory penalty comes as a table, as in
 * dp_structure_aware_stage. Lanes past the last base state repeat it and
 * are not stored. */
__kernel void dp_line_stage(dp_ring_rows rows, __global const dp_real* params, __global const dp_state_grid* grid_in,
                            int n_controls, __global const dp_real* inter, __global const dp_real* states,
                            __global const dp_real* sinter, __global const int* base_states, int n_base,
                            __global const int* memory_layout, __global const dp_real* memory_penalty,
                            __global const int* same_penalty_rows, __global dp_real* cost_to_go_ring,
                            __global dp_real* violation_ring, __global uint* policy_ring, int line_dim,
                            __global const dp_real* line, __global int* uniform_mismatch) {
  int first = get_global_id(0) * DP_LANES;
  if (first >= n_base) return;
  dp_state_grid g = *grid_in;
  /* Where the next stage's violation is one value (uniform_mismatch, set by
   * dp_check_uniform_violation once per row), it needs no gathers
   * (dp_line_value_uniform, as fallback/line_lanes.hpp); state 0 is a base
   * state and holds that value. */
  if (first == 0) uniform_mismatch[rows.out / g.n_states] = 0; /* for the check that follows this kernel */
  int is_uniform = uniform_mismatch[rows.next / g.n_states] == 0;
  dp_real uniform = violation_ring[rows.next];
  __global const int* mem_offsets = dp_memory_offsets(memory_layout);
  int base[DP_LANES];
  dp_real x_values[DP_LANES];
  dp_real si_values[DP_MAX_STATE_INTERMEDIATE][DP_LANES];
  for (int l = 0; l < DP_LANES; ++l) {
    base[l] = base_states[min(first + l, n_base - 1)];
    x_values[l] = states[base[l] * DP_MAX_DIMS + line_dim];
    for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i)
      si_values[i][l] = sinter[base[l] * DP_MODEL_N_STATE_INTERMEDIATE + i];
  }
  dp_lane_real x = DP_LANE_LOAD(x_values);
  dp_lane_real si[DP_MAX_STATE_INTERMEDIATE];
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) si[i] = DP_LANE_LOAD(si_values[i]);
  int stride = g.stride[line_dim];
  dp_real lo = g.lo[line_dim];
  dp_real violation_per_step = g.violation_per_step[line_dim];
  dp_real inv_step = g.inv_step[line_dim];
  int size = g.size[line_dim];

  dp_lane_real group_violation_key[DP_N_GROUPS];
  dp_lane_real group_before[DP_N_GROUPS];
  dp_lane_int group_control[DP_N_GROUPS];
  dp_clear_candidates(DP_N_GROUPS, group_violation_key, group_before, group_control);
  /* Groups that no control of this stage leads to hold no candidate. */
  int group_used[DP_N_GROUPS];
  for (int k = 0; k < DP_N_GROUPS; ++k) group_used[k] = 0;
  dp_lane_real least_violation = (dp_lane_real)INFINITY;
  for (int c = 0; c < n_controls; ++c) {
    dp_real cost = line[2 * c];
    if (!(cost < INFINITY)) continue;
    int k = (int)line[2 * c + 1];
    group_used[k] = 1;
    dp_real in[DP_MAX_INTERMEDIATE];
    for (int i = 0; i < DP_MODEL_N_INTERMEDIATE; ++i) in[i] = inter[c * DP_MODEL_N_INTERMEDIATE + i];
    dp_lane_real x_next = DP_MODEL_LINE_NEXT(params, in, si, 1, x);
    dp_lane_real weight;
    dp_lane_real outside;
    dp_lane_int valid;
    dp_lane_int node = dp_line_node(lo, violation_per_step, inv_step, size, x_next, &weight, &outside, &valid);
    __global const dp_real* row = cost_to_go_ring + rows.next + mem_offsets[k];
    __global const dp_real* violation_row = violation_ring + rows.next + mem_offsets[k];
    int run = DP_LANE_CONSECUTIVE(node * stride);
    dp_lane_real at_node = DP_LANE_GATHER(row, node * stride, run);
    dp_lane_real at_next_node = DP_LANE_GATHER(row, (node + 1) * stride, run);
    dp_lane_real violation;
    dp_lane_real value;
    if (is_uniform)
      value = dp_line_value_uniform(at_node, at_next_node, weight, uniform, outside, valid, &violation);
    else
      value = dp_line_value(at_node, at_next_node, DP_LANE_GATHER(violation_row, node * stride, run),
                            DP_LANE_GATHER(violation_row, (node + 1) * stride, run), weight, outside, valid,
                            &violation);
    dp_lane_real before = cost + value;
    least_violation = dp_least(least_violation, violation);
    dp_offer_to_group(dp_violation_key(violation), before, (dp_lane_int)c, &group_violation_key[k], &group_before[k],
                      &group_control[k]);
  }
  int used_groups[DP_N_GROUPS];
  int n_used = 0;
  for (int k = 0; k < DP_N_GROUPS; ++k)
    if (group_used[k]) used_groups[n_used++] = k;
  dp_real least_values[DP_LANES];
  DP_LANE_STORE(least_violation, least_values);
  for (int m = 0; m < DP_N_GROUPS; ++m) {
    if (same_penalty_rows[m] != m) { /* the argmin of an earlier combination (dp_structure_aware_stage) */
      int same = mem_offsets[same_penalty_rows[m]];
      for (int l = 0; l < DP_LANES && first + l < n_base; ++l) {
        int s = base[l] + mem_offsets[m];
        cost_to_go_ring[rows.out + s] = cost_to_go_ring[rows.out + base[l] + same];
        violation_ring[rows.out + s] = least_values[l];
        policy_ring[rows.policy + s] = policy_ring[rows.policy + base[l] + same];
      }
      continue;
    }
    dp_lane_real best_violation_key, best_total, best_before;
    dp_lane_int best_control;
    dp_best_over_groups(1, used_groups, n_used, memory_penalty + m * DP_N_GROUPS, group_violation_key, group_before,
                        group_control, &best_violation_key, &best_total, &best_before, &best_control);
    dp_real totals[DP_LANES];
    dp_real controls_taken[DP_LANES];
    DP_LANE_STORE(best_total, totals);
    DP_LANE_STORE(DP_LANE_REAL(best_control), controls_taken);
    for (int l = 0; l < DP_LANES && first + l < n_base; ++l) {
      int s = base[l] + mem_offsets[m];
      cost_to_go_ring[rows.out + s] = totals[l];
      violation_ring[rows.out + s] = least_values[l];
      policy_ring[rows.policy + s] = (uint)controls_taken[l];
    }
  }
}
#endif
