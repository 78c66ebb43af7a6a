// The final soc window as a constraint (the level-set method,
// docs/dp_engine.md) on real cycles: no smeared penalty buys soc in the last
// seconds, and coarse grids solve.
#include <gtest/gtest.h>

#include <algorithm>

#include "host/input_error.hpp"
#include "model/cycles/cycle.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "test_support.hpp"

namespace hevdp {
namespace {

// The engine's full-load torque, interpolated here from the vehicle's curve
// (not through the model's lookup).
double full_load_Nm(const Vehicle& v, double speed_rad_s) {
  const Curve& c = v.engine.torque_max_Nm;
  const Eigen::Index n = c.x.size();
  if (speed_rad_s <= c.x[0]) return c.y[0];
  for (Eigen::Index i = 0; i + 1 < n; ++i)
    if (speed_rad_s <= c.x[i + 1])
      return c.y[i] + (speed_rad_s - c.x[i]) / (c.x[i + 1] - c.x[i]) * (c.y[i + 1] - c.y[i]);
  return c.y[n - 1];
}

// With the window as a steep finite penalty, the interpolation smeared it
// into the last stages: the engine ran at 2 % load (1592 g/kWh) in the last
// traction steps of Artemis Urban to buy soc the final braking delivered
// anyway. As a constraint, every engine-on step among the last ten traction
// steps runs at 20 % load or more.
TEST(FinalWindow, NoLowLoadEngineRunsToBuySocAtTheEnd) {
  const Vehicle v = parametric_vehicle();
  P2Options o;  // the default grid
  const P2Run run = solve_p2(v, testing::shared_artemis_urban(), o, testing::cpu_backend(), "fuel_optimal");
  ASSERT_TRUE(run.summary.feasible);
  EXPECT_TRUE(run.summary.soc_final_in_window);
  int traction_steps = 0;
  for (auto st = run.steps.rbegin(); st != run.steps.rend() && traction_steps < 10; ++st) {
    if (!(st->torque_demand_Nm > 0 && st->speed_mps > 0)) continue;
    ++traction_steps;
    if (st->engine_on) {
      EXPECT_GE(st->engine_torque_Nm / full_load_Nm(v, st->engine_speed_rad_s), 0.2) << "t = " << st->time_s << " s";
    }
  }
  EXPECT_EQ(traction_steps, 10);
}

// Grids of 0.01 and 0.005 soc steps, which had no feasible strategy on UDDS
// before the level-set method, solve and end inside the window (Artemis
// Urban: tests/cli_test.cpp).
TEST(FinalWindow, CoarseGridsSolveUdds) {
  const Vehicle v = parametric_vehicle();
  const Cycle udds = load_cycle_csv(std::string(HEVDP_SHARED_DATA) + "/cycles/udds.csv");
  for (const Cycle* cycle : {&udds}) {
    for (double step : {0.01, 0.005}) {
      P2Options o;
      o.soc_grid = {0.4, step, 0.8};
      const P2Run run = solve_p2(v, *cycle, o, testing::cpu_backend(), "fuel_optimal");
      EXPECT_TRUE(run.summary.feasible) << cycle->name << " " << step;
      EXPECT_TRUE(run.summary.soc_final_in_window) << cycle->name << " " << step << ": " << run.summary.soc_final;
    }
  }
}

// A window as a constraint is a level set on the grid's nodes: one that
// holds no node (worked by hand on 0.4:0.004:0.8, whose nodes are 0.4 + 0.004
// i: 0.600 and 0.604 around [0.601, 0.602]) is refused before any solve,
// naming the grid and the window's options; as a penalty it needs no node.
TEST(FinalWindow, AWindowBetweenTwoNodesIsRefusedAsAConstraint) {
  const dp::UniformRange grid{0.4, 0.004, 0.8};
  EXPECT_FALSE(grid.has_node_in(0.601, 0.602));
  EXPECT_TRUE(grid.has_node_in(0.6, 0.601));
  EXPECT_TRUE(grid.has_node_in(0.604 + 1e-13, 0.605));  // an edge a 4e10th of a step past a node keeps it
  EXPECT_FALSE(grid.has_node_in(0.604 + 1e-9, 0.605));  // a 4e6th of a step past does not
  const Vehicle v = parametric_vehicle();
  P2Options o;
  o.soc_grid = grid;
  o.soc_final_min = 0.601;
  o.soc_final_max = 0.602;
  try {
    build_p2_problem(v, testing::shared_artemis_urban(), o);
    ADD_FAILURE() << "a window between two nodes was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.fields(), (std::vector<std::string>{"soc_grid", "soc_final_min", "soc_final_max"}));
    EXPECT_NE(std::string(e.what()).find("[0.601, 0.602] holds no node of soc_grid 0.4:0.004:0.8"), std::string::npos)
        << e.what();
  }
  o.final_soc_penalty_g = 1000;
  EXPECT_NO_THROW(build_p2_problem(v, testing::shared_artemis_urban(), o));
}

}  // namespace
}  // namespace hevdp
