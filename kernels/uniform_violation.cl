/*
 * Whether a violation row of the ring is one value at every state
 * (one_value in host/dp_value_array.hpp: every value == the first, which is
 * a number): then the stage before needs no loads of it
 * (dp_line_value_uniform, dp_plane_value_uniform). Run once per row, after
 * the line- or plane-stage kernel that writes it, one work item per state, rather than in every
 * work item of the stage before: uniform_mismatch[row] must be 0 before
 * (that kernel, or the host for a row it uploads, sets it), and any work
 * item that finds a state unlike the first sets it to 1. Those stores race
 * but all store the same value.
 */
#pragma OPENCL FP_CONTRACT OFF

__kernel void dp_check_uniform_violation(int row, __global const dp_real* violation_ring, int n_states,
                                         __global int* uniform_mismatch) {
  int s = get_global_id(0);
  if (s >= n_states) return;
  __global const dp_real* values = violation_ring + (long)row * n_states;
  if (!(values[s] == values[0])) uniform_mismatch[row] = 1;
}
