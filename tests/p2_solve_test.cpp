// The p2 problem solved end to end on the NEDC with a coarse grid: the
// trajectory is consistent with the shared physics step by step, the run is
// charge-sustaining and deterministic, and penalties do what they say.
#include <gtest/gtest.h>

#include <cstring>

#include "model/vehicles/parametric_vehicle.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_physics.h"
#include "model/p2/p2_solve.hpp"
#include "run_bits.hpp"
#include "test_support.hpp"

namespace hevdp {
namespace {

using testing::cpu_backend;

P2Options coarse(const Penalties& pen = {}) { return testing::coarse_p2_options(pen); }

TEST(P2Solve, TrajectoryAgreesWithThePhysicsStepByStep) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  const P2Options o = coarse({0.5, 1.0, 0.3});
  const P2Run run = solve_p2(v, c, o, cpu_backend(), "nedc");
  ASSERT_TRUE(run.summary.feasible);
  ASSERT_EQ(run.steps.size(), 1180u);
  const std::vector<dp_real> p = pack_p2_params(v, o.penalties, 1.0);
  double fuel = 0, cost = 0;
  for (size_t k = 0; k < run.steps.size(); ++k) {
    const P2Step& s = run.steps[k];
    // The DP's stage cost is fuel + L_reserve, then the memory penalty L_gear + L_start.
    EXPECT_EQ(s.stage_cost_g, (s.fuel_rate_g_s * 1.0 + s.reserve_penalty_g) + (s.gear_penalty_g + s.start_penalty_g))
        << "step " << k;
    // The next soc follows from this step's battery current.
    const double soc_next = k + 1 < run.steps.size() ? run.steps[k + 1].soc : run.summary.soc_final;
    EXPECT_EQ(soc_next, p2_next_soc(p.data(), s.soc, s.battery_current_A)) << "step " << k;
    fuel += s.fuel_rate_g_s;
    cost += s.stage_cost_g;
  }
  EXPECT_EQ(run.summary.fuel_g, fuel);
  EXPECT_EQ(run.summary.total_cost_g, cost);
  EXPECT_GE(run.summary.soc_final, o.soc_init);  // charge-sustaining
  EXPECT_TRUE(run.summary.soc_final_in_window);
  const ModeShares& m = run.summary.mode_shares;
  EXPECT_NEAR(m.pure_electric + m.pure_thermal + m.power_split + m.battery_charging, 1.0, 1e-12);
}

TEST(P2Solve, ForwardCostMatchesTheCostToGoOfTheInitialState) {
  // The value-based forward pass re-evaluates controls at the true soc; its
  // cost must stay within interpolation error of the backward optimum. The
  // cpu stage's backward pass (the reference's bits, held by StructureAware):
  // 0.35 s here against the reference's 12 s.
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  const P2Options o = coarse();
  const dp::Problem problem = build_p2_problem(v, c, o);
  const P2Model model;
  auto stage = model.make_structure_aware_stage(problem);
  const dp::Solution sol = dp::solve_backward(problem, model, *stage, std::size_t(1) << 32);
  const dp_state_grid g = problem.states.to_shared();
  const std::vector<dp_real> x0 = p2_initial_state(o);
  const double j0 = dp_interpolate(&g, sol.cost_to_go_at(0), x0.data());
  for (auto forward : {dp::forward_value_based, dp::forward_stored_policy}) {
    const dp::ForwardResult r = forward(problem, model, sol, x0, {});
    ASSERT_TRUE(r.feasible);
    EXPECT_NEAR(r.total_cost, j0, 0.03 * j0);
  }
}

TEST(P2Solve, DeterministicToTheBit) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  const P2Run a = solve_p2(v, c, coarse({1, 1, 1}), cpu_backend(), "a");
  const P2Run b = solve_p2(v, c, coarse({1, 1, 1}), cpu_backend(), "b");
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_EQ(std::memcmp(&a.steps[k].soc, &b.steps[k].soc, sizeof(double)), 0);
    EXPECT_EQ(a.steps[k].gear, b.steps[k].gear);
    EXPECT_EQ(a.steps[k].alpha, b.steps[k].alpha);
  }
  EXPECT_EQ(std::memcmp(&a.summary.fuel_g, &b.summary.fuel_g, sizeof(double)), 0);
}

// A sweep solves many points on one P2Solver: each must give the bits a fresh
// solver gives, whatever was solved before (params_changed re-prepares the stage).
// The reference backend runs the full state x control grid: a coarser grid
// keeps its three solves short (the property does not depend on the grid).
void expect_reuse_matches_fresh(const std::string& backend, dp::UniformRange soc_grid) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  SolveSettings settings = cpu_backend();
  settings.backend.kind = hevdp::dp::parse_backend(backend);
  const auto options = [&](const Penalties& p) {
    P2Options o = coarse(p);
    o.soc_grid = soc_grid;
    return o;
  };
  P2Solver solver(v, c, options({}), settings);
  solver.solve({2, 5, 1}, "before");
  const Penalties second{0.5, 0, 3};
  const P2Run reused = solver.solve(second, "x");
  const P2Run fresh = solve_p2(v, c, options(second), settings, "x");
  EXPECT_TRUE(testing::same_step_bits(reused, fresh)) << backend;
  EXPECT_EQ(std::memcmp(&reused.summary.total_cost_g, &fresh.summary.total_cost_g, sizeof(double)), 0) << backend;
  EXPECT_EQ(reused.summary.penalties.reserve_g, 3);
}

TEST(P2Solve, OneSolverForManyPenaltiesGivesFreshBitsOnCpu) { expect_reuse_matches_fresh("cpu", coarse().soc_grid); }
TEST(P2Solve, OneSolverForManyPenaltiesGivesFreshBitsOnTheReference) {
  expect_reuse_matches_fresh("reference", {0.4, 0.005, 0.8});
}

TEST(P2Solve, EachPenaltyReducesItsMetricAndCostsFuel) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  const P2Summary base = solve_p2(v, c, coarse(), cpu_backend(), "a").summary;
  const P2Summary gear = solve_p2(v, c, coarse({2, 0, 0}), cpu_backend(), "b").summary;
  const P2Summary start = solve_p2(v, c, coarse({0, 5, 0}), cpu_backend(), "c").summary;
  const P2Summary reserve = solve_p2(v, c, coarse({0, 0, 2}), cpu_backend(), "d").summary;
  EXPECT_LT(gear.gear_shifts_per_min, base.gear_shifts_per_min);
  EXPECT_LT(start.engine_starts_per_min, base.engine_starts_per_min);
  EXPECT_GT(reserve.torque_reserve_mean, base.torque_reserve_mean);
  for (const P2Summary* s : {&gear, &start, &reserve}) EXPECT_GE(s->fuel_g, base.fuel_g);
}

}  // namespace
}  // namespace hevdp
