/*
 * A tiny second model for the generic DP engine, in the same common subset
 * of C++ and OpenCL C as the p2 model: a disturbed integrator with a
 * quadratic cost and a switch-on charge.
 *   state  x0: position (continuous), x1: was the previous control non-zero (discrete 0/1)
 *   control u0: step
 *   exo    e0: disturbance added to the position
 *   x0' = x0 + u0 + e0,  x1' = (u0 != 0)
 *   L   = q x0^2 + r u0^2 + (u0 != 0 and x1 == 0 ? s : 0)
 * x1 is a memory dimension: the switch-on charge is the memory penalty.
 * params: [q, r, s]. With integer grids every transition lands on a node.
 */
#ifndef HEVDP_TEST_INTEGRATOR_MODEL_H
#define HEVDP_TEST_INTEGRATOR_MODEL_H

#include "dp_common.h"

#define INTEGRATOR_N_INTERMEDIATE 1
#define INTEGRATOR_N_STATE_INTERMEDIATE 1

DP_INLINE void integrator_prepare_control(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* u,
                                          dp_real* inter) {
  (void)exo;
  inter[0] = p[1] * u[0] * u[0];
}

DP_INLINE void integrator_prepare_state(DP_GLOBAL const dp_real* p, const dp_real* x, dp_real* sinter) {
  sinter[0] = p[0] * x[0] * x[0];
}

DP_INLINE dp_real integrator_transition(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* inter,
                                        const dp_real* sinter, const dp_real* x, const dp_real* u,
                                        dp_real* x_next) {
  (void)p;
  x_next[0] = x[0] + u[0] + exo[0];
  x_next[1] = (dp_real)(u[0] != (dp_real)0);
  return sinter[0] + inter[0];
}

DP_INLINE dp_real integrator_memory_penalty(DP_GLOBAL const dp_real* p, const dp_real* x, const dp_real* x_next) {
  return (x_next[1] != (dp_real)0 && x[1] == (dp_real)0) ? p[2] : (dp_real)0;
}

#endif
