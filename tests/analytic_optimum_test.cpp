// The DP engine against a closed form: the minimum-energy integrator of
// tests/min_energy_model.h (x' = x + u dt, cost u^2 dt, x(T) >= 1 from
// x(0) = 0), whose optimum x_target^2 / T is known. Its next states fall
// between grid nodes, so the DP answer carries the interpolation error of
// the cost-to-go; the final constraint goes through the level-set method.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "fallback/shared_header_model.hpp"
#include "host/dp_solver.hpp"
#include "min_energy_model.h"
#include "solution_bits.hpp"

const char* hevdp_embedded_min_energy_model_h();

namespace hevdp::dp {
namespace {

HEVDP_SHARED_HEADER_FUNCTIONS(MinEnergyFunctions, min_energy, MIN_ENERGY_N_INTERMEDIATE,
                              MIN_ENERGY_N_STATE_INTERMEDIATE, "min_energy_model.h",
                              hevdp_embedded_min_energy_model_h);
using MinEnergyModel = SharedHeaderModel<MinEnergyFunctions>;

constexpr int kStages = 10;
constexpr double kDt = 1.0;
constexpr double kTarget = 1.0;
constexpr double kOptimum = kTarget * kTarget / (kStages * kDt);  // constant velocity 0.1

// The state grid's lowest node lies `offset` steps (and 0.013) below the
// start, so the optimal path's points (0.1 k) fall between nodes.
// Velocities from 0 to 0.3 in steps fine enough that their own error is far
// below the state grid's.
Problem min_energy_problem(double state_step, double offset = 0) {
  Problem p;
  const double lo = -0.013 - offset * state_step;
  p.states.add_continuous("position", {lo, state_step, lo + state_step * std::ceil(1.6 / state_step)});
  std::vector<double> u;
  for (int i = 0; i <= 30000; ++i) u.push_back(i * 1e-5);
  p.controls.add("velocity", u);
  p.n_stages = kStages;
  p.n_exo = 0;
  p.params = {kDt};
  const dp_state_grid g = p.states.to_shared();
  for (int s = 0; s < g.n_states; ++s) {
    const double x = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    p.terminal_cost.push_back(0.0);
    p.terminal_violation.push_back(kTarget - x);  // the level-set function of x >= 1
  }
  return p;
}

struct Answer {
  double backward;  // the DP's optimal cost at x(0) = 0 (interpolated cost-to-go)
  ForwardResult forward;
};

Answer solve_min_energy(double state_step, double offset) {
  const Problem p = min_energy_problem(state_step, offset);
  const MinEnergyModel model;
  auto stage = model.make_structure_aware_stage(p);
  const Solution sol = solve_backward(p, model, *stage, std::size_t(1) << 32);
  const dp_state_grid g = p.states.to_shared();
  const dp_real x0[1] = {0.0};
  return {dp_interpolate(&g, sol.cost_to_go_at(0), x0), forward_value_based(p, model, sol, {0.0})};
}

TEST(AnalyticOptimum, MinimumEnergyConvergesAtLeastAtSecondOrderInTheStateStep) {
  // Linear interpolation of a convex cost-to-go overestimates it by
  // w (1 - w) h^2 J'' / 2 at weight w (J'' = 2 dt / (T - t) here), so the
  // error falls at least with the square of the step h; the DP may do
  // better by steering onto nodes, where interpolation is exact (measured:
  // a slope of about 3). Where the path falls between the nodes scatters the
  // error, so each step's error is the mean over four grid offsets, and the
  // rate a least-squares slope over five steps.
  const double steps[] = {0.04, 0.028, 0.02, 0.014, 0.01};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const int n = 5;
  for (double h : steps) {
    double error = 0;
    for (double offset : {0.0, 0.25, 0.5, 0.75}) {
      const Answer a = solve_min_energy(h, offset);
      const double e = a.backward - kOptimum;
      EXPECT_GT(e, 0) << "step " << h << ": interpolation of a convex function overestimates";
      EXPECT_LT(e, h * h) << "step " << h;
      // The forward pass meets the final constraint and costs no less than
      // the optimum (to rounding).
      ASSERT_TRUE(a.forward.feasible) << h;
      EXPECT_LE(a.forward.final_violation, 1e-12) << h;
      EXPECT_GE(a.forward.state_at(kStages)[0], kTarget - 1e-12) << h;
      EXPECT_GE(a.forward.total_cost, kOptimum - 1e-12) << h;
      EXPECT_LE(a.forward.total_cost, kOptimum + h * h) << h;
      error += e / 4;
    }
    std::printf("state step %g: mean error %.3e\n", h, error);
    const double x = std::log(h), y = std::log(error);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("error against the state step: slope %.2f on log-log axes\n", slope);
  EXPECT_GT(slope, 1.8);  // first order (a cruder interpolation, or none) fails here
}

TEST(AnalyticOptimum, EveryCpuBackendGivesTheSameBits) {
  const Problem p = min_energy_problem(0.02);
  const MinEnergyModel model;
  auto reference = model.make_reference_stage(p);
  auto structured = model.make_structure_aware_stage(p);
  const Solution a = solve_backward(p, model, *reference, std::size_t(1) << 32);
  const Solution b = solve_backward(p, model, *structured, std::size_t(1) << 32);
  EXPECT_TRUE(hevdp::testing::same_solution_bits(a, b));
}

}  // namespace
}  // namespace hevdp::dp
