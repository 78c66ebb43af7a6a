/*
 * A model with a closed-form optimum, for the convergence test of the DP
 * engine: the minimum-energy integrator.
 *   state   x0: position (continuous)
 *   control u0: velocity
 *   x0' = x0 + u0 dt,  L = u0^2 dt,  final constraint x(T) >= x_target
 * From x(0) = 0 the optimum is the constant velocity x_target / T, at a cost
 * of x_target^2 / T. Its next states fall between grid nodes, so the
 * interpolated cost-to-go carries an error that vanishes with the state
 * step; the final constraint is met through the level-set method.
 * params: [dt]. Common subset of C++ and OpenCL C, like the p2 model.
 */
#ifndef HEVDP_TEST_MIN_ENERGY_MODEL_H
#define HEVDP_TEST_MIN_ENERGY_MODEL_H

#include "dp_common.h"

#define MIN_ENERGY_N_INTERMEDIATE 2
#define MIN_ENERGY_N_STATE_INTERMEDIATE 1

DP_INLINE void min_energy_prepare_control(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* u,
                                          dp_real* inter) {
  (void)exo;
  inter[0] = u[0] * u[0] * p[0];
  inter[1] = u[0] * p[0];
}

DP_INLINE void min_energy_prepare_state(DP_GLOBAL const dp_real* p, const dp_real* x, dp_real* sinter) {
  (void)p;
  (void)x;
  sinter[0] = (dp_real)0;
}

DP_INLINE dp_real min_energy_transition(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* inter,
                                        const dp_real* sinter, const dp_real* x, const dp_real* u, dp_real* x_next) {
  (void)p;
  (void)exo;
  (void)sinter;
  (void)u;
  x_next[0] = x[0] + inter[1];
  return inter[0];
}

DP_INLINE dp_real min_energy_memory_penalty(DP_GLOBAL const dp_real* p, const dp_real* x, const dp_real* x_next) {
  (void)p;
  (void)x;
  (void)x_next;
  return (dp_real)0;
}

#endif
