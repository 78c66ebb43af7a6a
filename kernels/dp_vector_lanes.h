/*
 * The lane types of kernels/dp_lanes.h as OpenCL vectors: DP_LANES (8)
 * states per work item. The OpenCL program includes this, then dp_lanes.h
 * and the model's lanes header a second time, for CPU devices: their
 * compilers (PoCL) keep work items scalar around a loop over controls, but
 * compile vector types to vector instructions. Conversions truncate toward
 * zero, as the scalar casts do; sqrt and / are correctly rounded in double.
 */
#if DP_LANES != 8
#error "vector lanes are built for DP_LANES 8"
#endif
#undef dp_lane_real
#undef dp_lane_int
#undef DP_LANE_INT
#undef DP_LANE_REAL
#undef DP_LANE_CONSECUTIVE
#undef DP_LANE_GATHER
#undef DP_LANE_LOAD
#undef DP_LANE_STORE
#define dp_lane_real double8
#define dp_lane_int long8
#define DP_LANE_INT(x) convert_long8(x)
#define DP_LANE_REAL(i) convert_double8(i)
#define DP_LANE_CONSECUTIVE(i) dp_consecutive8(i)
#define DP_LANE_GATHER(row, i, consecutive) ((consecutive) ? vload8(0, (row) + (i).s0) : dp_gather8(row, i))
#define DP_LANE_LOAD(values) vload8(0, values)
#define DP_LANE_STORE(lanes, values) vstore8(lanes, 0, values)

inline double8 dp_gather8(__global const double* row, long8 i) {
  return (double8)(row[i.s0], row[i.s1], row[i.s2], row[i.s3], row[i.s4], row[i.s5], row[i.s6], row[i.s7]);
}
/* Whether the lanes' indices are consecutive (neighbouring states on
 * neighbouring nodes): then DP_LANE_GATHER loads them
 * as one run, the same addresses in one vector load. */
inline int dp_consecutive8(long8 i) { return !any(i - (long8)(i.s0) != (long8)(0, 1, 2, 3, 4, 5, 6, 7)); }
