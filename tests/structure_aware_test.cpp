// The structure-aware CPU stage against the scalar full-grid reference:
// cost-to-go of every stage and the whole policy, byte for byte, on the tiny
// model and on the p2 problem (coarse and default grids, all four strategies).
#include <gtest/gtest.h>

#include <algorithm>

#include <omp.h>

#include <cstring>
#include <iostream>
#include <string>
#include <utility>

#include "instruction_sets.hpp"
#include "integrator_problem.hpp"
#include "model/vehicles/builtin_vehicles.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/studies/p2_study.hpp"
#include "test_support.hpp"

namespace hevdp::dp {
namespace {

void expect_identical(const Problem& p, const Model& model, const std::string& what) {
  auto reference = model.make_reference_stage(p);
  auto structured = model.make_structure_aware_stage(p);
  const Solution a = solve_backward(p, model, *reference, std::size_t(1) << 34);
  const Solution b = solve_backward(p, model, *structured, std::size_t(1) << 34);
  ASSERT_TRUE(hevdp::testing::same_solution_bits(a, b)) << what;
}

TEST(StructureAware, TinyModelIdenticalToTheFullGrid) {
  const IntegratorModel model;
  for (double switch_cost : {0.0, 0.7, 3.0})
    expect_identical(integrator_problem({1, -2, 0, 2, 1, -1, 1, 1, -2, 0, 1}, switch_cost), model, "integrator");
}

// The paper's strategies `which` (0: fuel-optimal, 1-3: one penalty each).
void expect_p2_identical(const dp::UniformRange& soc, const dp::UniformRange& alpha,
                         const std::vector<std::size_t>& which = {0, 1, 2, 3}) {
  const Cycle urban = testing::shared_artemis_urban();
  const Vehicle v = parametric_vehicle();
  const P2Model model;
  const std::vector<Strategy> all = paper_strategies(stored_study_factors(v.name));
  for (std::size_t i : which) {
    const Strategy& s = all.at(i);
    P2Options o;
    o.soc_grid = soc;
    o.alpha_grid = alpha;
    o.penalties = s.penalties;
    expect_identical(build_p2_problem(v, urban, o), model, s.name + " " + soc.to_string());
  }
}

TEST(StructureAware, P2CoarseGridIdenticalToTheFullGrid) {
  const P2Options coarse = testing::coarse_p2_options();
  expect_p2_identical(coarse.soc_grid, coarse.alpha_grid);
}

// Artemis Urban on the coarse grid with every penalty on.
Problem urban_coarse_problem() {
  return build_p2_problem(parametric_vehicle(), testing::shared_artemis_urban(), testing::coarse_p2_options({0.3, 8, 1}));
}

// The default grid (401 soc states: the last lanes are padding) with the
// gear penalty, a memory dimension's penalty; every penalty is compared on
// the coarse grid above, where the reference takes a quarter of the time.
TEST(StructureAware, P2DefaultGridIdenticalToTheFullGrid) {
  expect_p2_identical({0.4, 0.001, 0.8}, {0.0, 0.05, 2.0}, {1});
}

TEST(StructureAware, P2IdenticalOnEveryInstructionSet) {
  // The vectorized loops exist once per instruction set: every build this
  // CPU can run (instruction_sets.hpp).
  const Problem p = urban_coarse_problem();
  const P2Model model;
  auto reference = model.make_reference_stage(p);
  const Solution a = solve_backward(p, model, *reference, std::size_t(1) << 34);
  hevdp::testing::on_every_instruction_set([&](line::Isa isa, const char* name) {
    StructureAwareStage<P2Functions> stage(p, isa);
    const Solution b = solve_backward(p, model, stage, std::size_t(1) << 34);
    EXPECT_TRUE(hevdp::testing::same_solution_bits(a, b)) << "instruction set " << name;
  });
}

TEST(StructureAware, IdenticalWhateverTheThreadCount) {
  const Problem p = urban_coarse_problem();
  const P2Model model;
  std::vector<Solution> solutions;
  const int max_threads = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    auto stage = model.make_structure_aware_stage(p);
    solutions.push_back(solve_backward(p, model, *stage, std::size_t(1) << 34));
  }
  omp_set_num_threads(max_threads);
  for (size_t i = 1; i < solutions.size(); ++i) {
    EXPECT_TRUE(hevdp::testing::same_solution_bits(solutions[0], solutions[i])) << "threads " << i + 1;
  }
}

TEST(StructureAware, TiesAcrossGroupsKeepTheLowestControlIndex) {
  // Zero costs: every feasible control ties on total and on the part before
  // the memory penalty, so both stages must pick the lowest flat index.
  Problem p = integrator_problem({0, 0, 0}, 0.0);
  p.params = {0.0, 0.0, 0.0};
  const IntegratorModel model;
  expect_identical(p, model, "all ties");
}

}  // namespace
}  // namespace hevdp::dp
