/*
 * The Bellman stage on an OpenCL device, generic in the model. The host
 * builds one program from dp_common.h, the model's shared header and this
 * file, and names the model's functions with
 *   DP_MODEL_PREPARE_CONTROL, DP_MODEL_PREPARE_STATE, DP_MODEL_TRANSITION,
 *   DP_MODEL_MEMORY_PENALTY,
 *   DP_MODEL_N_INTERMEDIATE, DP_MODEL_N_STATE_INTERMEDIATE.
 * Each kernel does, per work item, exactly what its twin on the CPU does per
 * loop iteration, in the same order, with the same shared functions:
 *   dp_bellman_stage             fallback/bellman_stage.hpp (the reference)
 *   dp_bellman_stage_structured  fallback/structure_aware_stage.hpp
 *   dp_bellman_stage_line        fallback/line_lanes.hpp
 * Argument order: the per-stage arguments first (the stage for the prepare
 * kernels; the ring offsets for the Bellman kernels), then those bound once
 * (host/opencl_bellman_stage.cpp). The cost-to-go and violation rings share
 * their offsets.
 */
#pragma OPENCL FP_CONTRACT OFF

/* Control c's state-independent part at this stage, into inter[c] and out;
 * u gets the control's values. */
inline void dp_prepare_one_control(__global const dp_real* params, __global const dp_real* exo, int n_exo, int stage,
                                   __global const dp_real* controls, int n_u, int c, __global dp_real* inter,
                                   dp_real* u, dp_real* out) {
  dp_real e[DP_MAX_EXO];
  for (int i = 0; i < n_exo; ++i) e[i] = exo[stage * n_exo + i];
  for (int j = 0; j < n_u; ++j) u[j] = controls[c * n_u + j];
  DP_MODEL_PREPARE_CONTROL(params, e, u, out);
  for (int i = 0; i < DP_MODEL_N_INTERMEDIATE; ++i) inter[c * DP_MODEL_N_INTERMEDIATE + i] = out[i];
}

/* Once per stage: the state-independent part of every control, and the
 * stage's exogenous inputs for the Bellman kernel (stage_exo). */
__kernel void dp_prepare_controls(int stage, __global const dp_real* params, __global const dp_real* exo, int n_exo,
                                  __global const dp_real* controls, int n_u, int n_controls,
                                  __global dp_real* inter, __global dp_real* stage_exo) {
  int c = get_global_id(0);
  if (c == 0)
    for (int i = 0; i < n_exo; ++i) stage_exo[i] = exo[stage * n_exo + i];
  if (c >= n_controls) return;
  dp_real u[DP_MAX_CONTROL_DIMS];
  dp_real out[DP_MAX_INTERMEDIATE];
  dp_prepare_one_control(params, exo, n_exo, stage, controls, n_u, c, inter, u, out);
}

/* Once per solve: state values and their state-only intermediates. */
__kernel void dp_prepare_states(__global const dp_real* params, __global const dp_state_grid* grid_in,
                                __global dp_real* states, __global dp_real* sinter) {
  int s = get_global_id(0);
  dp_state_grid g = *grid_in;
  if (s >= g.n_states) return;
  dp_real x[DP_MAX_DIMS];
  for (int d = 0; d < g.n_dims; ++d) {
    x[d] = dp_state_value(&g, d, dp_state_index(&g, s, d));
    states[s * DP_MAX_DIMS + d] = x[d];
  }
  dp_real out[DP_MAX_STATE_INTERMEDIATE];
  DP_MODEL_PREPARE_STATE(params, x, out);
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) sinter[s * DP_MODEL_N_STATE_INTERMEDIATE + i] = out[i];
}

/* A pair's total before the memory penalty (INFINITY if infeasible), its
 * violation and its next state: the shared loop body of both stage kernels. */
inline dp_real dp_pair_before_memory(__global const dp_real* params, const dp_real* e,
                                     __global const dp_real* controls, int n_u, __global const dp_real* inter, int c,
                                     const dp_real* si, const dp_real* x, const dp_state_grid* g,
                                     __global const dp_real* cost_to_go_next, __global const dp_real* violation_next,
                                     dp_real* x_next, dp_real* violation) {
  dp_real u[DP_MAX_CONTROL_DIMS];
  for (int j = 0; j < n_u; ++j) u[j] = controls[c * n_u + j];
  dp_real in[DP_MAX_INTERMEDIATE];
  for (int i = 0; i < DP_MODEL_N_INTERMEDIATE; ++i) in[i] = inter[c * DP_MODEL_N_INTERMEDIATE + i];
  dp_real cost = DP_MODEL_TRANSITION(params, e, in, si, x, u, x_next);
  return dp_evaluate_pair(cost, g, cost_to_go_next, violation_next, x_next, violation);
}

/* One work item per state: min and argmin over all controls in the order of
 * dp_better, and the least violation. */
__kernel void dp_bellman_stage(int next_offset, int out_offset, int policy_offset, __global const dp_real* params,
                               __global const dp_state_grid* grid_in, __global const dp_real* stage_exo, int n_exo,
                               __global const dp_real* controls, int n_u, int n_controls,
                               __global const dp_real* inter, __global const dp_real* states,
                               __global const dp_real* sinter, __global dp_real* cost_to_go_ring,
                               __global dp_real* violation_ring, __global uint* policy_ring) {
  int s = get_global_id(0);
  dp_state_grid g = *grid_in;
  if (s >= g.n_states) return;
  dp_real e[DP_MAX_EXO];
  for (int i = 0; i < n_exo; ++i) e[i] = stage_exo[i];
  dp_real x[DP_MAX_DIMS];
  for (int d = 0; d < g.n_dims; ++d) x[d] = states[s * DP_MAX_DIMS + d];
  dp_real si[DP_MAX_STATE_INTERMEDIATE];
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) si[i] = sinter[s * DP_MODEL_N_STATE_INTERMEDIATE + i];
  __global const dp_real* cost_to_go_next = cost_to_go_ring + next_offset;
  __global const dp_real* violation_next = violation_ring + next_offset;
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
  cost_to_go_ring[out_offset + s] = best.total;
  violation_ring[out_offset + s] = least_violation;
  policy_ring[policy_offset + s] = (uint)best.control;
}

/* The structure-aware stage: one work item per base state (memory dimensions
 * at 0). Every control is evaluated once and offered to its group (next
 * memory values); then each memory combination offers every group's best
 * with the memory penalty into it, which reads only memory dimensions and so
 * comes as a table, memory_penalty[m * DP_N_GROUPS + k] from memory
 * combination m into group k; a combination whose row equals an earlier
 * one's, same_penalty_rows[m] < m (first_equal_penalty_rows in
 * host/dp_memory_layout.hpp), copies that one's argmin. memory_layout = [n_memory_dims, dims.., group
 * strides.., group offsets..] (DP_N_GROUPS offsets, one per memory
 * combination), host/dp_memory_layout.hpp. */
__kernel void dp_bellman_stage_structured(int next_offset, int out_offset, int policy_offset,
                                          __global const dp_real* params, __global const dp_state_grid* grid_in,
                                          __global const dp_real* stage_exo, int n_exo,
                                          __global const dp_real* controls, int n_u, int n_controls,
                                          __global const dp_real* inter, __global const dp_real* states,
                                          __global const dp_real* sinter, __global const int* base_states,
                                          int n_base, __global const int* memory_layout,
                                          __global const dp_real* memory_penalty,
                                          __global const int* same_penalty_rows,
                                          __global dp_real* cost_to_go_ring, __global dp_real* violation_ring,
                                          __global uint* policy_ring) {
  int b = get_global_id(0);
  if (b >= n_base) return;
  dp_state_grid g = *grid_in;
  int n_mem = memory_layout[0];
  __global const int* mem_dims = memory_layout + 1;
  __global const int* group_strides = memory_layout + 1 + n_mem;
  __global const int* mem_offsets = memory_layout + 1 + 2 * n_mem;
  dp_real e[DP_MAX_EXO];
  for (int i = 0; i < n_exo; ++i) e[i] = stage_exo[i];
  int base = base_states[b];
  dp_real x[DP_MAX_DIMS] = {0, 0, 0, 0};
  for (int d = 0; d < g.n_dims; ++d) x[d] = states[base * DP_MAX_DIMS + d];
  dp_real si[DP_MAX_STATE_INTERMEDIATE];
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) si[i] = sinter[base * DP_MODEL_N_STATE_INTERMEDIATE + i];
  __global const dp_real* cost_to_go_next = cost_to_go_ring + next_offset;
  __global const dp_real* violation_next = violation_ring + next_offset;

  dp_real group_violation_key[DP_N_GROUPS];
  dp_real group_before[DP_N_GROUPS];
  int group_control[DP_N_GROUPS];
  for (int k = 0; k < DP_N_GROUPS; ++k) {
    group_violation_key[k] = INFINITY;
    group_before[k] = INFINITY;
    group_control[k] = 0;
  }
  dp_real least_violation = INFINITY;
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  for (int c = 0; c < n_controls; ++c) {
    dp_real violation;
    dp_real before = dp_pair_before_memory(params, e, controls, n_u, inter, c, si, x, &g, cost_to_go_next,
                                           violation_next, x_next, &violation);
    least_violation = dp_least(least_violation, violation);
    if (!(before < INFINITY)) continue; /* its next memory values may be off the grid */
    int k = 0;
    for (int j = 0; j < n_mem; ++j) k += (int)x_next[mem_dims[j]] * group_strides[j];
    dp_offer_to_group(dp_violation_key(violation), before, c, &group_violation_key[k], &group_before[k],
                      &group_control[k]);
  }
  for (int m = 0; m < DP_N_GROUPS; ++m) {
    int s = base + mem_offsets[m];
    violation_ring[out_offset + s] = least_violation;
    if (same_penalty_rows[m] != m) {
      int same = base + mem_offsets[same_penalty_rows[m]];
      cost_to_go_ring[out_offset + s] = cost_to_go_ring[out_offset + same];
      policy_ring[policy_offset + s] = policy_ring[policy_offset + same];
      continue;
    }
    dp_candidate best = dp_no_candidate();
    for (int k = 0; k < DP_N_GROUPS; ++k) {
      if (!(group_before[k] < INFINITY)) continue; /* no candidate: an infinite total never wins (dp_better) */
      dp_offer(group_violation_key[k], group_before[k], group_control[k], memory_penalty[m * DP_N_GROUPS + k],
               &best.violation_key, &best.total, &best.before_memory, &best.control);
    }
    cost_to_go_ring[out_offset + s] = best.total;
    policy_ring[policy_offset + s] = (uint)best.control;
  }
}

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
  int n_mem = memory_layout[0];
  __global const int* mem_dims = memory_layout + 1;
  __global const int* group_strides = memory_layout + 1 + n_mem;
  dp_real u[DP_MAX_CONTROL_DIMS];
  dp_real out[DP_MAX_INTERMEDIATE];
  dp_prepare_one_control(params, exo, n_exo, stage, controls, n_u, c, inter, u, out);
  dp_real cost = DP_MODEL_LINE_COST(params, out);
  dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
  DP_MODEL_LINE_MEMORY(params, out, u, x_next);
  int k = 0;
  for (int j = 0; j < n_mem; ++j) {
    if (!dp_is_index(x_next[mem_dims[j]], g.size[mem_dims[j]])) {
      cost = INFINITY;
      k = 0;
      break;
    }
    k += (int)x_next[mem_dims[j]] * group_strides[j];
  }
  line[2 * c] = cost < INFINITY ? cost : INFINITY;
  line[2 * c + 1] = (dp_real)k;
}

/* The structure-aware stage for models in line form (dp_common.h): one work
 * item per DP_LANES consecutive base states (lanes of dp_lanes.h), whose
 * only non-memory dimension line_dim is continuous. A control infeasible at
 * this stage, or whose next memory values are off the grid
 * (dp_prepare_line_controls), is skipped by every work item alike; the rest
 * is the line form's selects. The memory penalty comes as a table, as in
 * dp_bellman_stage_structured. Lanes past the last base state repeat it and
 * are not stored. */
__kernel void dp_bellman_stage_line(int next_offset, int out_offset, int policy_offset, __global const dp_real* params,
                                    __global const dp_state_grid* grid_in, int n_controls,
                                    __global const dp_real* inter, __global const dp_real* states,
                                    __global const dp_real* sinter, __global const int* base_states, int n_base,
                                    __global const int* memory_layout, __global const dp_real* memory_penalty,
                                    __global const int* same_penalty_rows,
                                    __global dp_real* cost_to_go_ring, __global dp_real* violation_ring,
                                    __global uint* policy_ring, int line_dim, __global const dp_real* line,
                                    __global dp_real* block_violation_ring) {
  int first = get_global_id(0) * DP_LANES;
  if (first >= n_base) return;
  dp_state_grid g = *grid_in;
  /* Per ring row, per work item: its states' violation where they all have
   * the same, NaN otherwise (the host writes the row it uploads). When every
   * work item of the next stage has the same, the violation needs no
   * gathers (dp_line_value_uniform, as fallback/line_lanes.hpp). */
  int n_items = (n_base + DP_LANES - 1) / DP_LANES;
  __global const dp_real* next_blocks = block_violation_ring + next_offset / g.n_states * n_items;
  dp_real uniform = next_blocks[0];
  int is_uniform = uniform == uniform;
  for (int i = 1; i < n_items; ++i) is_uniform = is_uniform && next_blocks[i] == uniform;
  int n_mem = memory_layout[0];
  __global const int* mem_offsets = memory_layout + 1 + 2 * n_mem;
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
  dp_real step = g.step[line_dim];
  dp_real inv_step = g.inv_step[line_dim];
  int size = g.size[line_dim];

  dp_lane_real group_violation_key[DP_N_GROUPS];
  dp_lane_real group_before[DP_N_GROUPS];
  dp_lane_int group_control[DP_N_GROUPS];
  for (int k = 0; k < DP_N_GROUPS; ++k) {
    group_violation_key[k] = (dp_lane_real)INFINITY;
    group_before[k] = (dp_lane_real)INFINITY;
    group_control[k] = (dp_lane_int)0;
  }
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
    dp_lane_int node = dp_line_node(lo, step, inv_step, size, x_next, &weight, &outside, &valid);
    __global const dp_real* row = cost_to_go_ring + next_offset + mem_offsets[k];
    __global const dp_real* violation_row = violation_ring + next_offset + mem_offsets[k];
    dp_lane_real at_node = DP_LANE_GATHER(row, node * stride);
    dp_lane_real at_next_node = DP_LANE_GATHER(row, (node + 1) * stride);
    dp_lane_real violation;
    dp_lane_real value;
    if (is_uniform)
      value = dp_line_value_uniform(at_node, at_next_node, weight, uniform, outside, valid, &violation);
    else
      value = dp_line_value(at_node, at_next_node, DP_LANE_GATHER(violation_row, node * stride),
                            DP_LANE_GATHER(violation_row, (node + 1) * stride), weight, outside, valid, &violation);
    dp_lane_real before = cost + value;
    least_violation = dp_least(least_violation, violation);
    dp_offer_to_group(dp_violation_key(violation), before, (dp_lane_int)c, &group_violation_key[k], &group_before[k],
                      &group_control[k]);
  }
  dp_real least_values[DP_LANES];
  DP_LANE_STORE(least_violation, least_values);
  int same_violation = 1;
  for (int l = 1; l < DP_LANES && first + l < n_base; ++l) same_violation = same_violation && least_values[l] == least_values[0];
  block_violation_ring[out_offset / g.n_states * n_items + get_global_id(0)] = same_violation ? least_values[0] : NAN;
  for (int m = 0; m < DP_N_GROUPS; ++m) {
    if (same_penalty_rows[m] != m) { /* the argmin of an earlier combination (dp_bellman_stage_structured) */
      int same = mem_offsets[same_penalty_rows[m]];
      for (int l = 0; l < DP_LANES && first + l < n_base; ++l) {
        int s = base[l] + mem_offsets[m];
        cost_to_go_ring[out_offset + s] = cost_to_go_ring[out_offset + base[l] + same];
        violation_ring[out_offset + s] = least_values[l];
        policy_ring[policy_offset + s] = policy_ring[policy_offset + base[l] + same];
      }
      continue;
    }
    dp_lane_real best_violation_key = (dp_lane_real)INFINITY;
    dp_lane_real best_total = (dp_lane_real)INFINITY;
    dp_lane_real best_before = (dp_lane_real)INFINITY;
    dp_lane_int best_control = (dp_lane_int)0;
    for (int k = 0; k < DP_N_GROUPS; ++k)
      if (group_used[k])
        dp_offer(group_violation_key[k], group_before[k], group_control[k], memory_penalty[m * DP_N_GROUPS + k],
                 &best_violation_key, &best_total, &best_before, &best_control);
    dp_real totals[DP_LANES];
    dp_real controls_taken[DP_LANES];
    DP_LANE_STORE(best_total, totals);
    DP_LANE_STORE(DP_LANE_REAL(best_control), controls_taken);
    for (int l = 0; l < DP_LANES && first + l < n_base; ++l) {
      int s = base[l] + mem_offsets[m];
      cost_to_go_ring[out_offset + s] = totals[l];
      violation_ring[out_offset + s] = least_values[l];
      policy_ring[policy_offset + s] = (uint)controls_taken[l];
    }
  }
}
#endif
