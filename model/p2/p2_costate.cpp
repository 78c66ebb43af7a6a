#include "model/p2/p2_costate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/p2/p2_physics.h"

namespace hevdp {

P2CostateSample p2_costate_at(const dp::Problem& problem, const dp::Solution& solution,
                              const dp::ForwardResult& forward, int k, double dt_s) {
  const dp_state_grid grid = problem.states.to_shared();
  const double step = grid.step[P2_X_SOC];
  const double lo = grid.lo[P2_X_SOC];
  const double hi = lo + (grid.size[P2_X_SOC] - 1) * step;
  const double h = kCostateStencilSteps * step;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // The stencil reads within 2 h of the state step k reaches (it slides
  // inward near an edge), one node more for its cell and one for rounding;
  // both engine states.
  constexpr int kMarginNodes = 2 * kCostateStencilSteps + 2;
  dp::NodeBox reads = dp::NodeBox::whole(grid);
  const int node = static_cast<int>(std::floor((forward.state_at(k + 1)[P2_X_SOC] - lo) / step));
  reads.lo[P2_X_SOC] = reads.hi[P2_X_SOC] = std::max(0, std::min(node, grid.size[P2_X_SOC] - 1));
  reads.widen(grid, kMarginNodes);
  const dp::Solution::ValueRows next = solution.rows_on(k + 1, reads);
  const dp_real* J = next.cost_to_go;
  const dp_real* V = next.violation;
  P2CostateSample s;
  s.time_s = k * dt_s;
  s.soc = forward.state_at(k)[P2_X_SOC];
  s.costate_g = s.curvature_g = s.engine_on_value_g = nan;
  // The state step k reaches: its soc and the memory values of its control
  // (the gear and engine state chosen, p2_line_memory).
  dp_real x[3];
  for (int d = 0; d < 3; ++d) x[d] = forward.state_at(k + 1)[d];
  const double centre = x[P2_X_SOC];
  {
    dp_real on[3] = {x[0], x[1], 1}, off[3] = {x[0], x[1], 0};
    const double j_on = dp_interpolate(&grid, J, on), j_off = dp_interpolate(&grid, J, off);
    if (dp_interpolate(&grid, V, on) <= 0 && dp_interpolate(&grid, V, off) <= 0 && std::isfinite(j_on) &&
        std::isfinite(j_off))
      s.engine_on_value_g = j_on - j_off;
  }
  // Keep the stencil on the grid: near an edge it slides inward (a
  // one-sided difference there rather than the edge's clamped values).
  double c = centre;
  if (c - h < lo) c = lo + h;
  if (c + h > hi) c = hi - h;
  if (c - h >= lo && c + h <= hi) {
    double values[3];
    bool feasible = true;
    for (int j = 0; j < 3; ++j) {
      x[P2_X_SOC] = c + (j - 1) * h;
      values[j] = dp_interpolate(&grid, J, x);
      if (!(dp_interpolate(&grid, V, x) <= 0) || !std::isfinite(values[j])) feasible = false;
    }
    if (feasible) {
      s.costate_g = (values[2] - values[0]) / (2 * h);
      s.curvature_g = (values[2] - 2 * values[1] + values[0]) / (h * h);
    }
  }
  return s;
}

std::vector<P2CostateSample> p2_costate_along(const dp::Problem& problem, const dp::Solution& solution,
                                              const dp::ForwardResult& forward, double dt_s) {
  std::vector<P2CostateSample> out;
  for (int k = 0; k < static_cast<int>(forward.controls.size()); ++k)
    out.push_back(p2_costate_at(problem, solution, forward, k, dt_s));
  return out;
}


}  // namespace hevdp
