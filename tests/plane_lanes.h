/*
 * The plane form of the tiny two-state model (plane_model.h) per lane: the
 * battery current and both next states. Generic in the lane type and
 * stamped once per lane width, like kernels/dp_lanes.h (no include guard on
 * purpose): once with one state per lane by plane_model.h, once more with
 * OpenCL vectors by the OpenCL program for CPU devices. Selects, not
 * branches (kernels/dp_common.h).
 */

/* The next charge (INFINITY when the pair is infeasible: more power than
 * the cell gives, or a current past the limit) and, in *temperature_next,
 * the next temperature. */
DP_LANE_FN dp_lane_real cell_plane_next(DP_GLOBAL const dp_real* p, const dp_real* inter, const dp_lane_real* sinter,
                                         int sinter_stride, dp_lane_real charge, dp_lane_real temperature,
                                         dp_lane_real* temperature_next) {
  dp_real power = inter[CELL_INTER_POWER];
  dp_lane_real r = sinter[CELL_SINTER_R * sinter_stride];
  dp_lane_real ocv = sinter[CELL_SINTER_OCV * sinter_stride];
  dp_lane_real discriminant = ocv * ocv - (dp_real)4 * r * power;
  dp_lane_int too_much_power = discriminant < (dp_real)0;
  dp_lane_real current = (dp_real)2 * power / (ocv + sqrt(too_much_power ? (dp_lane_real)0 : discriminant));
  dp_lane_int too_much_current = (current > p[CELL_CURRENT_MAX]) | (current < -p[CELL_CURRENT_MAX]);
  *temperature_next = temperature + (p[CELL_HEATING] * r * current * current -
                                     p[CELL_COOLING] * (temperature - p[CELL_AMBIENT]));
  dp_lane_real charge_next = charge - current * p[CELL_CHARGE_PER_CURRENT];
  return (too_much_power | too_much_current) ? (dp_lane_real)INFINITY : charge_next;
}
