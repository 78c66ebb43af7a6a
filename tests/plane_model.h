/*
 * A tiny model in plane form (kernels/dp_common.h) for the generic DP
 * engine, in the common subset of C++ and OpenCL C: a cell with a charge and
 * a temperature, whose resistance rises in the cold, serving the part of a
 * power demand that an engine does not.
 *   state   x0: charge (continuous), x1: temperature (continuous)
 *   control u0: battery power
 *   exo     e0: demanded power
 *   current i = 2 u0 / (ocv + sqrt(ocv^2 - 4 r u0)), ocv = 1 + charge,
 *           r = r20 + r_slope (20 - temperature)
 *   x0' = x0 - i q,  x1' = x1 + heating r i^2 - cooling (x1 - ambient)
 *   L   = fuel max(e0 - u0, 0) + wear u0^2; INFINITY (for every state) where
 *         the engine cannot give e0 - u0; the pair is infeasible where the
 *         discriminant is negative or |i| exceeds current_max.
 * params: CELL_* below. Next states leave the grid on both dimensions and
 * fall between nodes (a square root and a division), so every branch of the
 * bilinear blend and of the level-set violation runs.
 */
#ifndef HEVDP_TEST_PLANE_MODEL_H
#define HEVDP_TEST_PLANE_MODEL_H

#include "dp_common.h"

#define CELL_FUEL 0
#define CELL_WEAR 1
#define CELL_ENGINE_MAX 2
#define CELL_R20 3
#define CELL_R_SLOPE 4
#define CELL_CURRENT_MAX 5
#define CELL_CHARGE_PER_CURRENT 6
#define CELL_HEATING 7
#define CELL_COOLING 8
#define CELL_AMBIENT 9
#define CELL_N_PARAMS 10

#define CELL_INTER_POWER 0
#define CELL_INTER_COST 1
#define CELL_N_INTERMEDIATE 2

#define CELL_SINTER_OCV 0
#define CELL_SINTER_R 1
#define CELL_N_STATE_INTERMEDIATE 2

DP_INLINE void cell_prepare_control(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* u,
                                     dp_real* inter) {
  dp_real engine = exo[0] - u[0];
  dp_real fuel = engine > (dp_real)0 ? p[CELL_FUEL] * engine : (dp_real)0;
  inter[CELL_INTER_POWER] = u[0];
  inter[CELL_INTER_COST] = engine > p[CELL_ENGINE_MAX] ? INFINITY : fuel + p[CELL_WEAR] * u[0] * u[0];
}

DP_INLINE void cell_prepare_state(DP_GLOBAL const dp_real* p, const dp_real* x, dp_real* sinter) {
  sinter[CELL_SINTER_OCV] = (dp_real)1 + x[0];
  sinter[CELL_SINTER_R] = p[CELL_R20] + p[CELL_R_SLOPE] * ((dp_real)20 - x[1]);
}

#include "plane_lanes.h"

DP_INLINE dp_real cell_plane_cost(DP_GLOBAL const dp_real* p, const dp_real* inter) {
  (void)p;
  return inter[CELL_INTER_COST];
}

/* The plane form put together. */
DP_INLINE dp_real cell_transition(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* inter,
                                   const dp_real* sinter, const dp_real* x, const dp_real* u, dp_real* x_next) {
  (void)exo;
  (void)u;
  x_next[0] = cell_plane_next(p, inter, sinter, 1, x[0], x[1], &x_next[1]);
  return x_next[0] < INFINITY ? cell_plane_cost(p, inter) : INFINITY;
}

DP_INLINE dp_real cell_memory_penalty(DP_GLOBAL const dp_real* p, const dp_real* x, const dp_real* x_next) {
  (void)p;
  (void)x;
  (void)x_next;
  return (dp_real)0;
}

#endif
