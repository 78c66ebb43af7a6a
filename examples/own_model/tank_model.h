/*
 * A pumped water tank, in the common subset of C++ and OpenCL C that the
 * engine compiles both as C++ (reference and cpu backends) and as OpenCL C.
 *   state   x0: level (continuous), x1: was the pump on (discrete 0/1, memory)
 *   control u0: pump rate
 *   exo     e0: demand drawn this stage, e1: energy price this stage
 *   x0' = x0 + u0 - e0,  x1' = (u0 > 0)
 *   L   = e1 u0 + p0 x0 (holding cost), INFINITY if the tank runs dry;
 *         the memory penalty p1 is the cost of starting the pump.
 * params: [p0, p1].
 */
#ifndef TANK_MODEL_H
#define TANK_MODEL_H

#include "dp_common.h"

#define TANK_N_INTERMEDIATE 1
#define TANK_N_STATE_INTERMEDIATE 1

DP_INLINE void tank_prepare_control(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* u,
                                    dp_real* inter) {
  (void)p;
  inter[0] = exo[1] * u[0];
}

DP_INLINE void tank_prepare_state(DP_GLOBAL const dp_real* p, const dp_real* x, dp_real* sinter) {
  sinter[0] = p[0] * x[0];
}

DP_INLINE dp_real tank_transition(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* inter,
                                  const dp_real* sinter, const dp_real* x, const dp_real* u, dp_real* x_next) {
  (void)p;
  x_next[0] = x[0] + u[0] - exo[0];
  x_next[1] = (dp_real)(u[0] > (dp_real)0);
  if (x_next[0] < (dp_real)0) return INFINITY;
  return inter[0] + sinter[0];
}

DP_INLINE dp_real tank_memory_penalty(DP_GLOBAL const dp_real* p, const dp_real* x, const dp_real* x_next) {
  return (x_next[1] != (dp_real)0 && x[1] == (dp_real)0) ? p[1] : (dp_real)0;
}

#endif
