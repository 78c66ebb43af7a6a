/*
 * The series hybrid (SHEV) benchmark of F. Miretti's PhD thesis (WLTP class
 * 3, 1800 stages; ../shared/data/shev/README.md, docs/shev.md) at one state
 * and control: shared verbatim by the C++ engine and the OpenCL kernels, in
 * the common subset of C++ and OpenCL C (kernels/dp_common.h).
 *
 *   state    x0 = soc, x1 = battery temperature (degC; the two-state
 *            experiment only)
 *   control  u  = gen-set electric power / its maximum, in [0, 1]
 *   exo      e0 = the e-machine's electric power P_m (W), from the cycle
 *   P_b  = P_m - u P_gen,max
 *   i_b  = 2 P_b / (v_oc + sqrt(v_oc^2 - 4 R P_b))       (> 0: discharge)
 *   soc' = soc - i_b dt / (3600 Q)
 *   T'   = T + dt (h (T_amb - T) + R(T) i_b^2) / C_th
 *   L    = (c2 u^2 + c1 u + c0) dt                         (g of fuel)
 * The root is the published (v_oc - sqrt(...)) / (2R) in the form that has
 * no cancellation at small power (the same in exact arithmetic). The pair is
 * infeasible where the discriminant is negative, and, when the optional
 * current limits are on, where |i_b| passes them. The grid's edges, the
 * temperature ceiling among them, are constraints of the level-set method
 * (dp_common.h), as is the final soc window.
 * Params: SHEV_* below; the open-circuit voltage table follows them.
 */
#ifndef HEVDP_SHEV_PHYSICS_H
#define HEVDP_SHEV_PHYSICS_H

#include "dp_common.h"

#define SHEV_X_SOC 0
#define SHEV_X_TEMPERATURE 1
#define SHEV_U 0
#define SHEV_EXO_MOTOR_POWER_W 0
#define SHEV_N_EXO 1

#define SHEV_DT_S 0
#define SHEV_GEN_POWER_MAX_W 1
#define SHEV_FUEL_C2_G_PER_S 2 /* fuel rate c2 u^2 + c1 u + c0 */
#define SHEV_FUEL_C1_G_PER_S 3
#define SHEV_FUEL_C0_G_PER_S 4
#define SHEV_SOC_PER_AMPERE_STEP 5 /* dt / (3600 Q) */
#define SHEV_R_REF_OHM 6           /* R(T) = R_ref ((a2 T^2 + a1 T) + a0) */
#define SHEV_R_A2 7
#define SHEV_R_A1 8
#define SHEV_R_A0 9
#define SHEV_HEAT_TRANSFER_W_PER_K 10
#define SHEV_STEP_PER_HEAT_CAPACITY 11 /* dt / C_th, s K / J */
#define SHEV_AMBIENT_C 12
#define SHEV_TEMPERATURE_STATE 13 /* 1: x1 is the temperature; 0: fixed at SHEV_FIXED_TEMPERATURE_C */
#define SHEV_FIXED_TEMPERATURE_C 14
#define SHEV_CURRENT_MAX_A 15 /* |i_b| limit; INFINITY: not enforced (the published set-up) */
/* 1: the open-circuit voltage at SHEV_OCV_FIXED_SOC for every state, the
 * published one-state code's backward pass (docs/shev.md, "quirk"). */
#define SHEV_OCV_AT_FIXED_SOC 16
#define SHEV_OCV_FIXED_SOC 17
#define SHEV_OCV_N 18     /* points of the open-circuit voltage table */
#define SHEV_OCV_TABLE 19 /* SHEV_OCV_N soc breakpoints, then as many voltages */

/* Linear interpolation with linear extrapolation on increasing breakpoints
 * (MATLAB's griddedInterpolant 'linear'). Per state only, so a search. */
DP_INLINE dp_real shev_ocv_V(DP_GLOBAL const dp_real* p, dp_real soc) {
  int n = (int)p[SHEV_OCV_N];
  DP_GLOBAL const dp_real* x = p + SHEV_OCV_TABLE;
  DP_GLOBAL const dp_real* v = x + n;
  int i = 0;
  while (i < n - 2 && soc >= x[i + 1]) ++i;
  dp_real w = (soc - x[i]) / (x[i + 1] - x[i]);
  return v[i] + w * (v[i + 1] - v[i]);
}

DP_INLINE dp_real shev_resistance_ohm(DP_GLOBAL const dp_real* p, dp_real temperature_C) {
  dp_real t = temperature_C;
  return p[SHEV_R_REF_OHM] * ((p[SHEV_R_A2] * (t * t) + p[SHEV_R_A1] * t) + p[SHEV_R_A0]);
}

DP_INLINE dp_real shev_fuel_rate_g_per_s(DP_GLOBAL const dp_real* p, dp_real u) {
  return (p[SHEV_FUEL_C2_G_PER_S] * (u * u) + p[SHEV_FUEL_C1_G_PER_S] * u) + p[SHEV_FUEL_C0_G_PER_S];
}

/* Per state: what the battery arithmetic needs of it alone. */
#define SHEV_SINTER_OCV_V 0
#define SHEV_SINTER_OCV_SQUARED 1
#define SHEV_SINTER_FOUR_R 2
#define SHEV_SINTER_R_OHM 3
#define SHEV_SINTER_HEAT_EXCHANGE_W 4 /* h (T_amb - T) */
#define SHEV_N_STATE_INTERMEDIATE 5

DP_INLINE void shev_prepare_state(DP_GLOBAL const dp_real* p, const dp_real* x, dp_real* sinter) {
  dp_real soc = p[SHEV_OCV_AT_FIXED_SOC] != (dp_real)0 ? p[SHEV_OCV_FIXED_SOC] : x[SHEV_X_SOC];
  dp_real temperature = p[SHEV_TEMPERATURE_STATE] != (dp_real)0 ? x[SHEV_X_TEMPERATURE] : p[SHEV_FIXED_TEMPERATURE_C];
  dp_real v_oc = shev_ocv_V(p, soc);
  dp_real r = shev_resistance_ohm(p, temperature);
  sinter[SHEV_SINTER_OCV_V] = v_oc;
  sinter[SHEV_SINTER_OCV_SQUARED] = v_oc * v_oc;
  sinter[SHEV_SINTER_FOUR_R] = (dp_real)4 * r;
  sinter[SHEV_SINTER_R_OHM] = r;
  sinter[SHEV_SINTER_HEAT_EXCHANGE_W] = p[SHEV_HEAT_TRANSFER_W_PER_K] * (p[SHEV_AMBIENT_C] - temperature);
}

/* Per (stage, control). */
#define SHEV_INTER_FUEL_G 0
#define SHEV_INTER_BATTERY_POWER_W 1
#define SHEV_N_INTERMEDIATE 2

DP_INLINE void shev_prepare_control(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* u, dp_real* inter) {
  inter[SHEV_INTER_FUEL_G] = shev_fuel_rate_g_per_s(p, u[SHEV_U]) * p[SHEV_DT_S];
  inter[SHEV_INTER_BATTERY_POWER_W] = exo[SHEV_EXO_MOTOR_POWER_W] - u[SHEV_U] * p[SHEV_GEN_POWER_MAX_W];
}

/* The stage cost depends on the control alone: the line form (one state)
 * and the plane form (two) of dp_common.h. */
DP_INLINE dp_real shev_line_cost(DP_GLOBAL const dp_real* p, const dp_real* inter) {
  (void)p;
  return inter[SHEV_INTER_FUEL_G];
}
DP_INLINE dp_real shev_plane_cost(DP_GLOBAL const dp_real* p, const dp_real* inter) { return shev_line_cost(p, inter); }
DP_INLINE void shev_line_memory(DP_GLOBAL const dp_real* p, const dp_real* inter, const dp_real* u, dp_real* x_next) {
  (void)p;
  (void)inter;
  (void)u;
  (void)x_next; /* no memory dimensions */
}

/* The battery, soc and temperature arithmetic per lane. */
#include "shev_lanes.h"

/* Battery current at a state for a battery power (A), and whether it is
 * feasible: for the trajectory's description, with the DP's arithmetic. */
DP_INLINE int shev_battery_current(DP_GLOBAL const dp_real* p, const dp_real* sinter, dp_real power_W,
                                   dp_real* current_A) {
  int too_much_power;
  dp_real i = shev_battery_root(sinter, 1, power_W, &too_much_power);
  *current_A = i;
  return !too_much_power && !shev_current_out_of_range(p, i);
}

/* ---- the DP model contract (kernels/dp_common.h) ---- */

DP_INLINE dp_real shev_transition(DP_GLOBAL const dp_real* p, const dp_real* exo, const dp_real* inter,
                                  const dp_real* sinter, const dp_real* x, const dp_real* u, dp_real* x_next) {
  (void)exo; /* consumed by shev_prepare_control */
  (void)u;
  dp_real cost = shev_line_cost(p, inter);
  dp_real soc_next;
  if (p[SHEV_TEMPERATURE_STATE] != (dp_real)0) {
    dp_real temperature_next;
    soc_next = shev_plane_next(p, inter, sinter, 1, x[SHEV_X_SOC], x[SHEV_X_TEMPERATURE], &temperature_next);
    x_next[SHEV_X_TEMPERATURE] = temperature_next;
  } else {
    soc_next = shev_line_next(p, inter, sinter, 1, x[SHEV_X_SOC]);
  }
  if (soc_next == INFINITY) return INFINITY;
  x_next[SHEV_X_SOC] = soc_next;
  return cost;
}

DP_INLINE dp_real shev_memory_penalty(DP_GLOBAL const dp_real* p, const dp_real* x, const dp_real* x_next) {
  (void)p;
  (void)x;
  (void)x_next;
  return (dp_real)0;
}

#endif
