// The plane-form stages (fallback/plane_stage.hpp on every instruction set
// the CPU has, kernels/plane_stage.cl on the OpenCL device) against the
// scalar full-grid reference and the generic structure-aware stage, on the
// tiny two-state model: cost-to-go and violation of every stage and the
// policy, byte for byte; and the bilinear blend against a hand calculation.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "host/opencl_stage.hpp"
#include "instruction_sets.hpp"
#include "plane_problem.hpp"
#include "solution_bits.hpp"

namespace hevdp::dp {
namespace {

// The same model without the plane form: the generic structure-aware stage.
HEVDP_SHARED_HEADER_FUNCTIONS(CellGenericFunctions, cell, CELL_N_INTERMEDIATE, CELL_N_STATE_INTERMEDIATE,
                              "plane_model.h", hevdp_embedded_plane_model_h);

Solution solve_with(const Problem& p, const Model& model, BellmanStage& stage) {
  return solve_backward(p, model, stage, std::size_t(1) << 34);
}

const std::vector<dp_real> kDemand = {0.3, 1.2, -0.4, 0.9, 1.5, 0.0, 0.6, 1.1, -0.2, 0.8, 1.4, 0.2};

// Grids whose dimensions are not multiples of 32 (cpu lanes) nor of 8
// (OpenCL vector lanes): one partial block, two blocks with a partial
// last, and fewer states than one block along dimension 1, and two blocks
// with a partial last along dimension 0 (the cpu stage's lanes run along
// either); the last with the temperature's edges weighted in the level-set
// value (host/dp_grid.hpp).
struct Grid {
  int first, second;  // charge and temperature nodes
  double temperature_edge_weight = 1;
};
const Grid kGrids[] = {{13, 37}, {7, 70}, {5, 3}, {70, 9}, {13, 37, 0.37}};

Problem grid_problem(Grid grid) {
  Problem p = cell_problem(grid.first, grid.second, kDemand, grid.temperature_edge_weight);
  EXPECT_EQ(p.states.dims()[0].size, grid.first);
  EXPECT_EQ(p.states.dims()[1].size, grid.second);
  return p;
}

TEST(PlaneStage, ProblemExercisesEveryCase) {
  // Every case of the blend must occur, or the bit tests prove less: pairs
  // off the grid past each dimension's edges, infeasible pairs, controls
  // infeasible everywhere, and states that cannot meet the terminal window.
  const Problem p = grid_problem(kGrids[0]);
  const CellModel model;
  const dp_state_grid g = p.states.to_shared();
  std::vector<dp_real> inter(CELL_N_INTERMEDIATE), sinter(CELL_N_STATE_INTERMEDIATE);
  int below[2] = {0, 0}, above[2] = {0, 0}, infeasible = 0, everywhere = 0;
  for (int k = 0; k < p.n_stages; ++k)
    for (int c = 0; c < p.controls.n_controls(); ++c) {
      const std::vector<dp_real> u = {p.controls.flat_values()[c]};
      model.prepare_control(p.params.data(), p.exo_at(k), u.data(), inter.data());
      if (!(cell_plane_cost(p.params.data(), inter.data()) < INFINITY)) {
        ++everywhere;
        continue;
      }
      for (int s = 0; s < g.n_states; ++s) {
        const dp_real x[2] = {dp_state_value(&g, 0, dp_state_index(&g, s, 0)),
                              dp_state_value(&g, 1, dp_state_index(&g, s, 1))};
        dp_real x_next[DP_MAX_DIMS] = {0, 0, 0, 0};
        model.prepare_state(p.params.data(), x, sinter.data());
        model.transition(p.params.data(), p.exo_at(k), inter.data(), sinter.data(), x, u.data(), x_next);
        if (!(x_next[0] < INFINITY)) {
          ++infeasible;
          continue;
        }
        for (int d = 0; d < 2; ++d) {
          below[d] += x_next[d] < g.lo[d];
          above[d] += x_next[d] > g.lo[d] + g.step[d] * (g.size[d] - 1);
        }
      }
    }
  EXPECT_GT(infeasible, 0);
  EXPECT_GT(everywhere, 0);
  for (int d = 0; d < 2; ++d) {
    EXPECT_GT(below[d], 0) << "dimension " << d;
    EXPECT_GT(above[d], 0) << "dimension " << d;
  }
  auto reference = model.make_reference_stage(p);
  const Solution a = solve_with(p, model, *reference);
  int violating = 0, meeting = 0;
  for (int s = 0; s < g.n_states; ++s) (a.violation_at(0)[s] > 0 ? violating : meeting) += 1;
  EXPECT_GT(violating, 0);
  EXPECT_GT(meeting, 0);
}

TEST(PlaneStage, CpuIdenticalToTheReferenceOnEveryInstructionSet) {
  hevdp::testing::on_every_instruction_set([](line::Isa isa, const char* name) {
    for (const auto& grid : kGrids) {
      const Problem p = grid_problem(grid);
      const CellModel model;
      auto reference = model.make_reference_stage(p);
      const Solution a = solve_with(p, model, *reference);
      for (int along : {0, 1}) {  // lanes along either dimension
        StructureAwareStage<CellFunctions> stage(p, isa, along);
        EXPECT_STREQ(stage.form(), "plane");
        const Solution b = solve_with(p, model, stage);
        EXPECT_TRUE(hevdp::testing::same_solution_bits(a, b))
            << name << " grid " << grid.first << "x" << grid.second << " lanes along " << along;
      }
    }
  });
}

TEST(PlaneStage, LanesAlongADimensionThePlaneHasNotAreRefused) {
  const Problem p = grid_problem(kGrids[0]);
  for (int along : {-2, 2})
    EXPECT_THROW(StructureAwareStage<CellFunctions>(p, line::best_isa(), along), std::invalid_argument) << along;
}

TEST(PlaneStage, OneStageAtATimeAndTheGenericStageGiveTheSameBits) {
  // run() (one stage, rows from outside) against run_backward(), and the
  // generic structure-aware stage (dp_locate, dp_blend) against both.
  for (const auto& grid : kGrids) {
    const Problem p = grid_problem(grid);
    const CellModel model;
    StructureAwareStage<CellFunctions> plane(p);
    const Solution a = solve_with(p, model, plane);
    for (int along : {0, 1}) {
      StructureAwareStage<CellFunctions> one_stage(p, line::best_isa(), along);
      Solution b = a;
      for (int k = p.n_stages - 1; k >= 0; --k) {
        std::vector<uint32_t> policy(static_cast<std::size_t>(b.n_states));
        one_stage.run(k, {b.cost_to_go.data() + (k + 1) * b.n_states, b.violation.data() + (k + 1) * b.n_states,
                          b.cost_to_go.data() + k * b.n_states, b.violation.data() + k * b.n_states, policy.data()});
        b.policy.set_stage(k, policy.data());
      }
      EXPECT_TRUE(hevdp::testing::same_solution_bits(a, b))
          << "run() grid " << grid.first << "x" << grid.second << " lanes along " << along;
    }
    const SharedHeaderModel<CellGenericFunctions> generic_model;
    StructureAwareStage<CellGenericFunctions> generic(p);
    EXPECT_STREQ(generic.form(), "general");
    const Solution c = solve_with(p, generic_model, generic);
    EXPECT_TRUE(hevdp::testing::same_solution_bits(a, c)) << "generic grid " << grid.first << "x" << grid.second;
  }
}

TEST(PlaneStage, IdenticalWhateverTheThreadCount) {
  const Problem p = grid_problem(kGrids[1]);
  const CellModel model;
  const int max_threads = omp_get_max_threads();
  std::vector<Solution> solutions;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    for (int along : {0, 1}) {
      StructureAwareStage<CellFunctions> stage(p, line::best_isa(), along);
      solutions.push_back(solve_with(p, model, stage));
    }
  }
  omp_set_num_threads(max_threads);
  for (size_t i = 1; i < solutions.size(); ++i)
    EXPECT_TRUE(hevdp::testing::same_solution_bits(solutions[0], solutions[i]))
        << "threads " << i / 2 + 1 << " lanes along " << i % 2;
}

TEST(PlaneStage, OpenClIdenticalToTheReference) {
  for (const auto& grid : kGrids) {
    const Problem p = grid_problem(grid);
    const CellModel model;
    auto reference = model.make_reference_stage(p);
    const Solution a = solve_with(p, model, *reference);
    for (int lanes : {1, 8})
      for (int local : {0, 1, 16})
        for (int batch : {1, 5, 64}) {
          OpenClOptions options;
          options.lanes = lanes;
          options.local_size = local;
          options.batch_stages = batch;
          OpenClStage stage(p, model, select_opencl_device(-1), options);
          EXPECT_STREQ(stage.form(), "plane");
          const Solution b = solve_with(p, model, stage);
          EXPECT_TRUE(hevdp::testing::same_solution_bits(a, b))
              << fmt::format("grid {}x{} lanes {} local {} batch {}", grid.first, grid.second, lanes, local, batch);
        }
  }
}

TEST(PlaneStage, BlendIsBilinear) {
  // One stage with the power 0 alone (no current: the charge stays, the
  // temperature relaxes toward the ambient), a bilinear terminal cost
  // f = 1 + 2 q + 3 T + 4 q T and a zero terminal violation: the cost-to-go
  // of every state is the stage cost plus f at the next state (bilinear
  // interpolation is exact for f), and its violation is 0.
  Problem p = cell_problem(4, 6, {0.5});
  p.controls = ControlGrid();
  p.controls.add("power", {0.0});
  p.params[CELL_COOLING] = 0.1;  // every next temperature on the grid
  p.params[CELL_AMBIENT] = -5.0;
  const dp_state_grid g = p.states.to_shared();
  for (int s = 0; s < g.n_states; ++s) {
    const double q = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    const double t = dp_state_value(&g, 1, dp_state_index(&g, s, 1));
    p.terminal_cost[s] = 1 + 2 * q + 3 * t + 4 * q * t;
    p.terminal_violation[s] = 0.0;
  }
  const CellModel model;
  StructureAwareStage<CellFunctions> stage(p);
  const Solution a = solve_with(p, model, stage);
  const double stage_cost = 2.5 * 0.5;  // fuel for the whole demand
  for (int s = 0; s < g.n_states; ++s) {
    const double q = dp_state_value(&g, 0, dp_state_index(&g, s, 0));
    const double t = dp_state_value(&g, 1, dp_state_index(&g, s, 1));
    const double t_next = t - 0.1 * (t + 5.0);
    EXPECT_NEAR(a.cost_to_go_at(0)[s], stage_cost + 1 + 2 * q + 3 * t_next + 4 * q * t_next, 1e-12) << s;
    EXPECT_EQ(a.violation_at(0)[s], 0.0) << s;
  }
}

TEST(PlaneStage, AnEdgeWeightScalesTheDistancePastThatEdge) {
  // One stage with the power 0 alone: no current, the temperature relaxes
  // toward an ambient of -30, so the coldest rows' next temperature lies
  // below the grid's -10 by (-10 - T') C; every terminal violation is -1
  // (the window met). A state's level-set value is then -1 where its next
  // temperature is on the grid and the distance past the edge times the
  // temperature's edge weight where it is not (dp_past_edge, docs/dp_engine.md).
  for (const double weight : {1.0, 0.25, 3.0}) {
    Problem p = cell_problem(4, 7, {0.5}, weight);
    p.controls = ControlGrid();
    p.controls.add("power", {0.0});
    p.params[CELL_COOLING] = 0.1;
    p.params[CELL_AMBIENT] = -30.0;
    std::fill(p.terminal_violation.begin(), p.terminal_violation.end(), -1.0);
    const dp_state_grid g = p.states.to_shared();
    const CellModel model;
    auto reference = model.make_reference_stage(p);
    StructureAwareStage<CellFunctions> plane(p);
    const Solution a = solve_with(p, model, *reference);
    EXPECT_TRUE(hevdp::testing::same_solution_bits(a, solve_with(p, model, plane))) << weight;
    int past = 0;
    for (int s = 0; s < g.n_states; ++s) {
      const double t = dp_state_value(&g, 1, dp_state_index(&g, s, 1));
      const double t_next = t - 0.1 * (t + 30.0);
      const double expected = t_next < -10 ? (-10 - t_next) * weight : -1.0;
      past += t_next < -10;
      EXPECT_NEAR(a.violation_at(0)[s], expected, 1e-12) << "weight " << weight << " state " << s;
    }
    EXPECT_GT(past, 0);
  }
}

}  // namespace
}  // namespace hevdp::dp
