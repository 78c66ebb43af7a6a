/*
 * The structure-aware stage on an OpenCL device; its twin is
 * fallback/structure_aware_stage.hpp. One work item per base state (memory
 * dimensions at 0): every control is evaluated once and offered to its
 * group (next memory values); then each memory combination takes the
 * groups' best with the memory penalty into them (dp_best_over_groups). The
 * penalty reads only memory dimensions and so comes as a table,
 * memory_penalty[m * DP_N_GROUPS + k] from memory combination m into group
 * k; a combination whose row equals an earlier one's, same_penalty_rows[m]
 * < m (first_equal_penalty_rows in host/dp_memory_layout.hpp), copies that
 * one's argmin. memory_layout: dp_group_of.
 */
#pragma OPENCL FP_CONTRACT OFF

__kernel void dp_structure_aware_stage(dp_ring_rows rows, __global const dp_real* params,
                                       __global const dp_state_grid* grid_in, __global const dp_real* stage_exo,
                                       int n_exo, __global const dp_real* controls, int n_u, int n_controls,
                                       __global const dp_real* inter, __global const dp_real* states,
                                       __global const dp_real* sinter, __global const int* base_states, int n_base,
                                       __global const int* memory_layout, __global const dp_real* memory_penalty,
                                       __global const int* same_penalty_rows, __global dp_real* cost_to_go_ring,
                                       __global dp_real* violation_ring, __global uint* policy_ring) {
  int b = get_global_id(0);
  if (b >= n_base) return;
  dp_state_grid g = *grid_in;
  __global const int* mem_offsets = dp_memory_offsets(memory_layout);
  int base = base_states[b];
  dp_real e[DP_MAX_EXO];
  dp_real x[DP_MAX_DIMS] = {0, 0, 0, 0};
  dp_real si[DP_MAX_STATE_INTERMEDIATE];
  dp_load_state(stage_exo, n_exo, states, sinter, base, g.n_dims, e, x, si);
  __global const dp_real* cost_to_go_next = cost_to_go_ring + rows.next;
  __global const dp_real* violation_next = violation_ring + rows.next;

  dp_real group_violation_key[DP_N_GROUPS];
  dp_real group_before[DP_N_GROUPS];
  int group_control[DP_N_GROUPS];
  dp_clear_candidates(DP_N_GROUPS, group_violation_key, group_before, group_control);
  dp_real least_violation = INFINITY;
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  for (int c = 0; c < n_controls; ++c) {
    dp_real violation;
    dp_real before = dp_pair_before_memory(params, e, controls, n_u, inter, c, si, x, &g, cost_to_go_next,
                                           violation_next, x_next, &violation);
    least_violation = dp_least(least_violation, violation);
    if (!(before < INFINITY)) continue; /* its next memory values may be off the grid */
    int k = dp_group_of(memory_layout, &g, x_next); /* an index: the pair was located */
    dp_offer_to_group(dp_violation_key(violation), before, c, &group_violation_key[k], &group_before[k],
                      &group_control[k]);
  }
  int used_groups[DP_N_GROUPS];
  int n_used = dp_groups_with_candidates(group_before, DP_N_GROUPS, used_groups);
  for (int m = 0; m < DP_N_GROUPS; ++m) {
    int s = base + mem_offsets[m];
    violation_ring[rows.out + s] = least_violation;
    if (same_penalty_rows[m] != m) {
      int same = base + mem_offsets[same_penalty_rows[m]];
      cost_to_go_ring[rows.out + s] = cost_to_go_ring[rows.out + same];
      policy_ring[rows.policy + s] = policy_ring[rows.policy + same];
      continue;
    }
    dp_real best_violation_key, best_total, best_before;
    int best_control;
    dp_best_over_groups(1, used_groups, n_used, memory_penalty + m * DP_N_GROUPS, group_violation_key, group_before,
                        group_control, &best_violation_key, &best_total, &best_before, &best_control);
    cost_to_go_ring[rows.out + s] = best_total;
    policy_ring[rows.policy + s] = (uint)best_control;
  }
}
