/*
 * The full-grid reference stage on an OpenCL device; its twin is
 * fallback/reference_stage.hpp. One work item per state: the min and argmin
 * over all controls in the order of dp_better, and the least violation.
 */
#pragma OPENCL FP_CONTRACT OFF

__kernel void dp_reference_stage(dp_ring_rows rows, __global const dp_real* params,
                                 __global const dp_state_grid* grid_in, __global const dp_real* stage_exo, int n_exo,
                                 __global const dp_real* controls, int n_u, int n_controls,
                                 __global const dp_real* inter, __global const dp_real* states,
                                 __global const dp_real* sinter, __global dp_real* cost_to_go_ring,
                                 __global dp_real* violation_ring, __global uint* policy_ring) {
  int s = get_global_id(0);
  dp_state_grid g = *grid_in;
  if (s >= g.n_states) return;
  dp_real e[DP_MAX_EXO];
  dp_real x[DP_MAX_DIMS];
  dp_real si[DP_MAX_STATE_INTERMEDIATE];
  dp_load_state(stage_exo, n_exo, states, sinter, s, g.n_dims, e, x, si);
  __global const dp_real* cost_to_go_next = cost_to_go_ring + rows.next;
  __global const dp_real* violation_next = violation_ring + rows.next;
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  dp_candidate best = dp_no_candidate();
  dp_real least_violation = INFINITY;
  for (int c = 0; c < n_controls; ++c) {
    dp_real violation;
    dp_real before = dp_pair_before_memory(params, e, controls, n_u, inter, c, si, x, &g, cost_to_go_next,
                                           violation_next, x_next, &violation);
    least_violation = dp_least(least_violation, violation);
    dp_offer_candidate(&best, violation, before, c, DP_MODEL_MEMORY_PENALTY(params, x, x_next));
  }
  cost_to_go_ring[rows.out + s] = best.total;
  violation_ring[rows.out + s] = least_violation;
  policy_ring[rows.policy + s] = (uint)best.control;
}
