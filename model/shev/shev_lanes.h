/*
 * The series hybrid's battery, soc and temperature arithmetic per lane: its
 * line form (soc alone) and plane form (soc and temperature) of
 * kernels/dp_common.h. Generic in the lane type and stamped once per lane
 * width like kernels/dp_lanes.h (no include guard on purpose); selects, not
 * branches, so that loops over states vectorize.
 */

/* Battery current from P_b = (v_oc - R i) i in the cancellation-free form of
 * the root that is zero at zero power; *too_much_power where the
 * discriminant is negative (the result is then meaningless). State
 * intermediate i is sinter[i * sinter_stride]. */
DP_LANE_FN dp_lane_real shev_battery_root(const dp_lane_real* sinter, int sinter_stride, dp_real power_W,
                                          dp_lane_int* too_much_power) {
  dp_lane_real discriminant =
      sinter[SHEV_SINTER_OCV_SQUARED * sinter_stride] - sinter[SHEV_SINTER_FOUR_R * sinter_stride] * power_W;
  *too_much_power = discriminant < (dp_real)0;
  return (dp_real)2 * power_W /
         (sinter[SHEV_SINTER_OCV_V * sinter_stride] + sqrt(*too_much_power ? (dp_lane_real)0 : discriminant));
}
DP_LANE_FN dp_lane_int shev_current_out_of_range(DP_GLOBAL const dp_real* p, dp_lane_real current_A) {
  return (current_A > p[SHEV_CURRENT_MAX_A]) | (current_A < -p[SHEV_CURRENT_MAX_A]);
}

/* The line form's next soc, INFINITY when the pair is infeasible. */
DP_LANE_FN dp_lane_real shev_line_next(DP_GLOBAL const dp_real* p, const dp_real* inter, const dp_lane_real* sinter,
                                       int sinter_stride, dp_lane_real soc) {
  dp_lane_int too_much_power;
  dp_lane_real current_A = shev_battery_root(sinter, sinter_stride, inter[SHEV_INTER_BATTERY_POWER_W], &too_much_power);
  dp_lane_int infeasible = too_much_power | shev_current_out_of_range(p, current_A);
  dp_lane_real soc_next = soc - current_A * p[SHEV_SOC_PER_AMPERE_STEP];
  return infeasible ? (dp_lane_real)INFINITY : soc_next;
}

/* The plane form's next soc (INFINITY when the pair is infeasible) and, in
 * *temperature_next, the next temperature: explicit Euler of the heat
 * balance with the Joule loss R i^2. */
DP_LANE_FN dp_lane_real shev_plane_next(DP_GLOBAL const dp_real* p, const dp_real* inter, const dp_lane_real* sinter,
                                        int sinter_stride, dp_lane_real soc, dp_lane_real temperature,
                                        dp_lane_real* temperature_next) {
  dp_lane_int too_much_power;
  dp_lane_real current_A = shev_battery_root(sinter, sinter_stride, inter[SHEV_INTER_BATTERY_POWER_W], &too_much_power);
  dp_lane_int infeasible = too_much_power | shev_current_out_of_range(p, current_A);
  dp_lane_real joule_W = sinter[SHEV_SINTER_R_OHM * sinter_stride] * current_A * current_A;
  *temperature_next =
      temperature + (sinter[SHEV_SINTER_HEAT_EXCHANGE_W * sinter_stride] + joule_W) * p[SHEV_STEP_PER_HEAT_CAPACITY];
  dp_lane_real soc_next = soc - current_A * p[SHEV_SOC_PER_AMPERE_STEP];
  return infeasible ? (dp_lane_real)INFINITY : soc_next;
}
