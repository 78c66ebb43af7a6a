/*
 * What every stage kernel reads besides the cost-to-go, generic in the
 * model: per stage each control's state-independent part, once per solve
 * each state's values and state-only part; the twin of
 * fallback/prepared_controls.hpp. The host builds one program from
 * dp_common.h, the model's shared header, this file and the stage kernels
 * (host/opencl_program_source.cpp), and names the model's functions with
 *   DP_MODEL_PREPARE_CONTROL, DP_MODEL_PREPARE_STATE, DP_MODEL_TRANSITION,
 *   DP_MODEL_MEMORY_PENALTY,
 *   DP_MODEL_N_INTERMEDIATE, DP_MODEL_N_STATE_INTERMEDIATE.
 * Each stage kernel does, per work item, exactly what its twin on the CPU
 * does per loop iteration, in the same order, with the same shared
 * functions; twins share their names:
 *   dp_reference_stage        kernels/reference_stage.cl        fallback/reference_stage.hpp
 *   dp_structure_aware_stage  kernels/structure_aware_stage.cl  fallback/structure_aware_stage.hpp
 *   dp_line_stage             kernels/line_stage.cl             fallback/line_stage.hpp, line_lanes.hpp
 * The first argument of a prepare kernel is the stage, of a stage kernel
 * the ring rows (dp_ring_rows); the others are bound once, each kernel's in
 * one list (host/opencl_stage_kernels.cpp).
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
 * stage's exogenous inputs for the stage kernel (stage_exo). */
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
  dp_state_values(&g, s, x);
  for (int d = 0; d < g.n_dims; ++d) states[s * DP_MAX_DIMS + d] = x[d];
  dp_real out[DP_MAX_STATE_INTERMEDIATE];
  DP_MODEL_PREPARE_STATE(params, x, out);
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) sinter[s * DP_MODEL_N_STATE_INTERMEDIATE + i] = out[i];
}

/* A stage kernel's own copies of what it reads per state: the stage's
 * exogenous inputs, state s's values and its state intermediates. */
inline void dp_load_state(__global const dp_real* stage_exo, int n_exo, __global const dp_real* states,
                          __global const dp_real* sinter, int s, int n_dims, dp_real* e, dp_real* x, dp_real* si) {
  for (int i = 0; i < n_exo; ++i) e[i] = stage_exo[i];
  for (int d = 0; d < n_dims; ++d) x[d] = states[s * DP_MAX_DIMS + d];
  for (int i = 0; i < DP_MODEL_N_STATE_INTERMEDIATE; ++i) si[i] = sinter[s * DP_MODEL_N_STATE_INTERMEDIATE + i];
}

/* A pair's total before the memory penalty (INFINITY if infeasible), its
 * violation and its next state: the loop body of the reference and the
 * structure-aware kernels (PreparedControls::evaluate on the CPU). */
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

/* memory_layout = [n_memory_dims, dims.., group strides.., group offsets..]
 * (DP_N_GROUPS offsets, one per memory combination; host/dp_memory_layout.hpp),
 * as the structure-aware kernels read it: the group of next memory values
 * x_next (MemoryLayout::group_of), -1 when one is not an index of its
 * dimension; and the flat offset of each memory combination. */
inline int dp_group_of(__global const int* memory_layout, const dp_state_grid* g, const dp_real* x_next) {
  int n_mem = memory_layout[0];
  int k = 0;
  for (int j = 0; j < n_mem; ++j) {
    int d = memory_layout[1 + j];
    if (!dp_is_index(x_next[d], g->size[d])) return -1;
    k += (int)x_next[d] * memory_layout[1 + n_mem + j];
  }
  return k;
}
inline __global const int* dp_memory_offsets(__global const int* memory_layout) {
  return memory_layout + 1 + 2 * memory_layout[0];
}
