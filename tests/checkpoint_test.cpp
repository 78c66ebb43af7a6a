// The checkpointed solve (host/dp_checkpoints.hpp) against the full store on
// every backend: the rows of every stage and the policy, read back through
// the checkpoints, memcmp-equal to the full store's, and the forward
// trajectories (value-based and stored-policy) with the same bits; spacings
// that divide the stages, that do not, 1 and the whole horizon. A counting
// stage checks the time formula: the forward pass recomputes each segment
// at most once, all but the first, which the backward pass leaves in memory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "host/dp_checkpoints.hpp"
#include "host/dp_memory_estimate.hpp"
#include "host/dp_state_bellman.hpp"
#include "host/input_error.hpp"
#include "host/opencl_stage.hpp"
#include "integrator_problem.hpp"
#include "plane_problem.hpp"
#include "model/p2/p2_costate.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/p2/p2_solve.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "run_bits.hpp"
#include "test_support.hpp"

namespace hevdp::dp {
namespace {

// Runs another stage and counts the stages it was asked for.
class CountingStage : public BellmanStage {
 public:
  explicit CountingStage(BellmanStage& inner) : inner_(inner) {}
  std::string backend_name() const override { return inner_.backend_name(); }
  std::string device_name() const override { return inner_.device_name(); }
  StageKind kind() const override { return inner_.kind(); }
  int batch_stages() const override { return inner_.batch_stages(); }
  StageBytes bytes(const ProblemShape& shape, const Model& model) const override { return inner_.bytes(shape, model); }
  void run(int stage, const StageRows& rows) override {
    ++stages_run;
    inner_.run(stage, rows);
  }
  void params_changed() override { inner_.params_changed(); }
  void run_backward(const StageRange& range, const Progress& progress) override {
    stages_run += range.n_stages();
    inner_.run_backward(range, progress);
  }
  long long stages_run = 0;

 private:
  BellmanStage& inner_;
};

bool same_bits(const dp_real* a, const dp_real* b, long long n) { return std::memcmp(a, b, sizeof(dp_real) * n) == 0; }

bool same_trajectory(const ForwardResult& a, const ForwardResult& b) {
  return a.states.size() == b.states.size() && same_bits(a.states.data(), b.states.data(), a.states.size()) &&
         a.controls == b.controls && a.stage_costs.size() == b.stage_costs.size() &&
         same_bits(a.stage_costs.data(), b.stage_costs.data(), a.stage_costs.size()) &&
         std::memcmp(&a.total_cost, &b.total_cost, sizeof(double)) == 0 &&
         same_bits(&a.initial_violation, &b.initial_violation, 1) && same_bits(&a.final_violation, &b.final_violation, 1) &&
         a.feasible == b.feasible && a.first_infeasible_stage == b.first_infeasible_stage;
}

// The stages a checkpointed solve runs when every row is read forward, from
// the spacing alone: the backward pass, then once more every segment but the
// first that holds a row besides its checkpoint (a segment of one stage holds
// none).
long long expected_stages_run(int n_stages, int spacing) {
  spacing = std::min(spacing, n_stages);
  long long stages = n_stages;
  for (int first = spacing; first < n_stages; first += spacing) {
    const int length = std::min(spacing, n_stages - first);
    if (length > 1) stages += length;
  }
  return stages;
}

// What the value-based forward pass reads at step k from state x: every
// node a pair loads, one node more along the continuous dimensions.
NodeBox reads_of_step(const Problem& p, const Model& model, int k, const dp_real* x) {
  const dp_state_grid grid = p.states.to_shared();
  const std::vector<dp_real> u = p.controls.flat_values();
  const int nc = static_cast<int>(p.controls.n_controls()), nu = p.controls.n_dims(), ni = model.n_intermediate();
  std::vector<dp_real> inter(static_cast<std::size_t>(nc * ni));
  for (int c = 0; c < nc; ++c) model.prepare_control(p.params.data(), p.exo_at(k), &u[c * nu], &inter[c * ni]);
  std::vector<dp_real> sinter(DP_MAX_STATE_INTERMEDIATE);
  model.prepare_state(p.params.data(), x, sinter.data());
  NodeBox reads = NodeBox::empty(grid.n_dims);
  include_loads({p, model, grid, k, u.data(), inter.data()}, x, sinter.data(), reads);
  reads.widen(grid, Solution::kReadMarginNodes);
  return reads;
}

// The value-based forward pass of a checkpointed solve that recomputes only
// the cones of what it can reach (host/dp_reach_cone.hpp): the full store's
// trajectory without running the stage again, and on every box a cone
// claims, the full store's rows; recomputing whole segments instead runs
// the stage as expected_stages_run counts.
void expect_cones_give_the_full_store(const Problem& p, const Model& model, BellmanStage& stage, int spacing,
                                      const std::vector<dp_real>& x0, const Solution& full,
                                      const ForwardResult& full_value, const std::string& where) {
  const int n = p.n_stages;
  const dp_state_grid grid = p.states.to_shared();
  {
    CountingStage counting(stage);
    const Solution bounded = solve_backward_with(p, model, counting, spacing);
    bounded.checkpoints->set_recompute(CheckpointRecompute::reachable);
    const long long backward = counting.stages_run;
    EXPECT_TRUE(same_trajectory(forward_value_based(p, model, bounded, x0), full_value)) << where;
    EXPECT_EQ(counting.stages_run, backward) << where;
    EXPECT_EQ(bounded.recompute_counts().whole_segments, 0) << where;
    // A segment holds a stage the cone serves when it has one besides its
    // checkpoint, past the first segment (in memory).
    bool some_cone = false;
    for (int first = std::min(spacing, n); first < n; first += spacing) some_cone |= std::min(spacing, n - first) > 1;
    EXPECT_EQ(bounded.recompute_counts().cones > 0, some_cone) << where;
    // Along the trajectory, every node of each box the cone holds.
    for (int k = 0; k < n; ++k) {
      const Solution::ValueRows rows = bounded.rows_on(k + 1, reads_of_step(p, model, k, full_value.state_at(k)));
      const NodeBox box = bounded.checkpoints->nodes_in_memory(k + 1);
      ASSERT_FALSE(box.is_empty()) << where << " stage " << k + 1;
      for (long long i = 0; i < box.n_states(); ++i) {
        const long long s = box.flat_state(grid, i);
        ASSERT_TRUE(same_bits(rows.cost_to_go + s, full.cost_to_go_at(k + 1) + s, 1)) << where << " stage " << k + 1;
        ASSERT_TRUE(same_bits(rows.violation + s, full.violation_at(k + 1) + s, 1)) << where << " stage " << k + 1;
      }
    }
    // Cones off with one in memory (as automatic turns them off): a reader
    // asks for no node (rows_on_reads_nodes) and still gets whole rows.
    bounded.checkpoints->set_recompute(CheckpointRecompute::whole_segments);
    ASSERT_FALSE(bounded.rows_on_reads_nodes()) << where;
    for (int k = n; k >= 1; --k) {
      const Solution::ValueRows rows = bounded.rows_on(k, NodeBox::empty(grid.n_dims));
      ASSERT_TRUE(same_bits(rows.cost_to_go, full.cost_to_go_at(k), p.states.n_states())) << where << " stage " << k;
      ASSERT_TRUE(same_bits(rows.violation, full.violation_at(k), p.states.n_states())) << where << " stage " << k;
    }
  }
  {
    CountingStage counting(stage);
    const Solution bounded = solve_backward_with(p, model, counting, spacing);
    bounded.checkpoints->set_recompute(CheckpointRecompute::whole_segments);
    EXPECT_TRUE(same_trajectory(forward_value_based(p, model, bounded, x0), full_value)) << where;
    EXPECT_EQ(counting.stages_run, expected_stages_run(n, spacing)) << where;
    EXPECT_EQ(bounded.recompute_counts().cones, 0) << where;
  }
}

// Every spacing against the full store of the same stage, with x0 on the grid.
void expect_checkpointed_equals_full(const Problem& p, const Model& model, BellmanStage& stage,
                                     const std::vector<dp_real>& x0, const std::string& what) {
  const Solution full = solve_backward_with(p, model, stage, 0);
  ASSERT_TRUE(full.full_store());
  const ForwardResult full_value = forward_value_based(p, model, full, x0);
  const ForwardResult full_policy = forward_stored_policy(p, model, full, x0);
  const int n = p.n_stages;
  for (int spacing : {1, 2, 3, n / 2 + 1, n, n + 4}) {
    const std::string where = what + ", spacing " + std::to_string(spacing);
    CountingStage counting(stage);
    const Solution bounded = solve_backward_with(p, model, counting, spacing);
    ASSERT_FALSE(bounded.full_store()) << where;
    // Every stage's rows, read forward as the forward pass does.
    for (int k = 0; k <= n; ++k) {
      const Solution::ValueRows rows = bounded.rows_at(k);
      ASSERT_TRUE(same_bits(rows.cost_to_go, full.cost_to_go_at(k), p.states.n_states())) << where << " stage " << k;
      ASSERT_TRUE(same_bits(rows.violation, full.violation_at(k), p.states.n_states())) << where << " stage " << k;
    }
    EXPECT_EQ(counting.stages_run, expected_stages_run(n, spacing)) << where;
    for (int k = 0; k < n; ++k)
      for (long long s = 0; s < p.states.n_states(); ++s)
        ASSERT_EQ(bounded.policy_at(k, s), full.policy.get(k, s)) << where << " stage " << k << " state " << s;
    EXPECT_TRUE(same_trajectory(forward_value_based(p, model, bounded, x0), full_value)) << where;
    EXPECT_TRUE(same_trajectory(forward_stored_policy(p, model, bounded, x0), full_policy)) << where;
    expect_cones_give_the_full_store(p, model, stage, spacing, x0, full, full_value, where);
  }
}

const std::vector<dp_real> kDisturbance = {1, -2, 0, 2, 1, -1, 1, 1, -2, 0, 1};  // 11 stages: 2, 3 and 6 divide none

TEST(Checkpoints, TinyModelOnTheReference) {
  const IntegratorModel model;
  const Problem p = integrator_problem(kDisturbance, 0.7);
  auto stage = model.make_reference_stage(p);
  expect_checkpointed_equals_full(p, model, *stage, {0.0, 0.0}, "integrator reference");
}

TEST(Checkpoints, TinyModelOnTheCpu) {
  const IntegratorModel model;
  const Problem p = integrator_problem(kDisturbance, 0.7);
  auto stage = model.make_structure_aware_stage(p);
  expect_checkpointed_equals_full(p, model, *stage, {0.0, 0.0}, "integrator cpu");
}

TEST(Checkpoints, TinyModelOnOpenCl) {
  const IntegratorModel model;
  const Problem p = integrator_problem(kDisturbance, 0.7);
  for (int batch : {1, 4, 64}) {
    OpenClOptions options;
    options.batch_stages = batch;
    OpenClStage stage(p, model, select_opencl_device(-1), options);
    expect_checkpointed_equals_full(p, model, stage, {0.0, 0.0}, "integrator opencl batch " + std::to_string(batch));
  }
}

// Two continuous dimensions, no memory dimension: the plane stage's cones.
TEST(Checkpoints, PlaneModelOnTheCpuAndOpenCl) {
  const CellModel model;
  const Problem p = cell_problem(41, 21, {0.3, 0.5, 0.1, -0.2, 0.4, 0.6, 0.0, 0.2, 0.5, -0.1, 0.3});
  auto cpu = model.make_structure_aware_stage(p);
  expect_checkpointed_equals_full(p, model, *cpu, {0.5, -10.0}, "cell cpu");
  OpenClStage opencl(p, model, select_opencl_device(-1), OpenClOptions{});
  expect_checkpointed_equals_full(p, model, opencl, {0.5, -10.0}, "cell opencl");
}

// The first seconds of Artemis Urban on the coarse grid, every penalty on:
// the line-form stages (cpu and OpenCL) run there.
Problem short_p2_problem(int stages = 60) {
  Cycle urban = testing::shared_artemis_urban();
  urban.speed_mps.resize(stages + 1);
  urban.phases.clear();
  return build_p2_problem(parametric_vehicle(), urban, testing::coarse_p2_options({0.3, 8, 1}));
}

std::vector<dp_real> p2_x0() { return p2_initial_state(testing::coarse_p2_options({0.3, 8, 1})); }

TEST(Checkpoints, P2OnTheReference) {
  const Problem p = short_p2_problem(20);  // the full grid is slow
  const P2Model model;
  auto stage = model.make_reference_stage(p);
  expect_checkpointed_equals_full(p, model, *stage, p2_x0(), "p2 reference");
}

TEST(Checkpoints, P2OnTheCpuLineStage) {
  const Problem p = short_p2_problem();
  const P2Model model;
  auto stage = model.make_structure_aware_stage(p);
  expect_checkpointed_equals_full(p, model, *stage, p2_x0(), "p2 cpu");
}

TEST(Checkpoints, P2OnOpenCl) {
  const Problem p = short_p2_problem();
  const P2Model model;
  for (int batch : {7, 64}) {
    OpenClOptions options;
    options.batch_stages = batch;
    OpenClStage stage(p, model, select_opencl_device(-1), options);
    expect_checkpointed_equals_full(p, model, stage, p2_x0(), "p2 opencl batch " + std::to_string(batch));
  }
}

// p2's costate reads around the trajectory's states (p2_costate.cpp): on
// the cones of a checkpointed solve, within their margin, the full store's
// bits at every step.
TEST(Checkpoints, P2CostateOnTheConesIsTheFullStores) {
  const Problem p = short_p2_problem();
  const P2Model model;
  auto stage = model.make_structure_aware_stage(p);
  const Solution full = solve_backward_with(p, model, *stage, 0);
  const Solution bounded = solve_backward_with(p, model, *stage, 7);
  bounded.checkpoints->set_recompute(CheckpointRecompute::reachable);
  const auto costate_along = [&](const Solution& solution) {
    std::vector<P2CostateSample> samples;
    forward_value_based(p, model, solution, p2_x0(), [&](int k, const ForwardResult& so_far) {
      samples.push_back(p2_costate_at(p, solution, so_far, k, 1.0));
    });
    return samples;
  };
  const std::vector<P2CostateSample> a = costate_along(full), b = costate_along(bounded);
  EXPECT_GT(bounded.recompute_counts().cones, 0);
  ASSERT_EQ(a.size(), b.size());
  int finite = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(std::memcmp(&a[k].costate_g, &b[k].costate_g, sizeof(double)), 0) << "step " << k;
    ASSERT_EQ(std::memcmp(&a[k].curvature_g, &b[k].curvature_g, sizeof(double)), 0) << "step " << k;
    ASSERT_EQ(std::memcmp(&a[k].engine_on_value_g, &b[k].engine_on_value_g, sizeof(double)), 0) << "step " << k;
    finite += std::isfinite(a[k].costate_g) && std::isfinite(a[k].engine_on_value_g);
  }
  EXPECT_GT(finite, 40);  // of 60 steps: the comparison covers real values
}

// The estimate picks the mode: the full store where it fits, else
// checkpoints every ceil(sqrt(stages)) stages (half the limit holds no
// shorter spacing here), and refuses when neither fits.
TEST(Checkpoints, TheEstimatePicksTheMode) {
  const Problem p = short_p2_problem();  // 60 stages: spacing 8, 8 checkpoints (7 x 8 + 4)
  const P2Model model;
  const ProblemShape shape = shape_of(p);
  const MemoryEstimate full = estimate_memory(shape, model, structure_aware_stage_bytes(shape, model));
  EXPECT_EQ(plan_memory(shape, model, structure_aware_stage_bytes(shape, model), full.total()).checkpoint_spacing, 0);
  const MemoryEstimate bounded = plan_memory(shape, model, structure_aware_stage_bytes(shape, model), full.total() - 1);
  EXPECT_EQ(bounded.checkpoint_spacing, 8);
  EXPECT_EQ(bounded.checkpoints, 8);
  const std::size_t row = sizeof(dp_real) * static_cast<std::size_t>(p.states.n_states());
  EXPECT_EQ(bounded.cost_to_go_bytes, (8 + 8) * row);
  EXPECT_EQ(full.cost_to_go_bytes - bounded.cost_to_go_bytes, (61 - 16) * row);
  EXPECT_THROW(plan_memory(shape, model, structure_aware_stage_bytes(shape, model), bounded.total() - 1),
               hevdp::InputError);
}

// Without memory dimensions, where half of what the limit leaves above the
// estimate at ceil(sqrt(stages)) (30 for 900 stages, 30 + 30 rows) holds more
// checkpoints, the segments are the shortest that fit there: a limit that
// leaves twice the estimate at spacing 10 (90 + 10 rows) less that one's
// holds spacing 10, not 9 (100 + 9), and one byte less only spacing 11;
// just under the full store's (901 rows of each value function, 900 of
// policy) that half holds 450 + 2 rows, not 900 + 1. p2 (memory
// dimensions) keeps 30.
TEST(Checkpoints, HalfTheLimitHoldsTheShortestSegmentsThatFit) {
  const CellModel model;
  const ProblemShape shape = shape_of(cell_problem(401, 61, std::vector<dp_real>(900, 0.3)));
  const StageBytes stage = structure_aware_stage_bytes(shape, model);
  const std::size_t ten = estimate_memory(shape, model, stage, 10).total();
  const std::size_t least = estimate_memory(shape, model, stage, 30).total();
  const std::size_t full = estimate_memory(shape, model, stage).total();
  ASSERT_LT(2 * ten - least, full);
  EXPECT_EQ(plan_memory(shape, model, stage, 2 * ten - least).checkpoint_spacing, 10);
  EXPECT_EQ(plan_memory(shape, model, stage, 2 * ten - least - 1).checkpoint_spacing, 11);
  EXPECT_EQ(plan_memory(shape, model, stage, full - 1).checkpoint_spacing, 2);
  const Problem p2 = short_p2_problem(900);
  const P2Model p2_model;
  const ProblemShape p2_shape = shape_of(p2);
  const StageBytes p2_stage = structure_aware_stage_bytes(p2_shape, p2_model);
  EXPECT_EQ(plan_memory(p2_shape, p2_model, p2_stage, estimate_memory(p2_shape, p2_model, p2_stage).total() - 1)
                .checkpoint_spacing,
            30);
}

// A P2Solver under a limit the full store does not fit: checkpointed, with
// the full store's steps, summary figures and costate, bit for bit.
TEST(Checkpoints, P2SolverUnderTheLimitGivesTheFullStoresRun) {
  const Cycle urban = testing::shared_artemis_urban();
  const P2Options o = testing::coarse_p2_options({0.3, 8, 1});
  for (const std::string backend : {"cpu", "opencl"})
    for (bool stored_policy : {false, true}) {
      const std::string what = backend + (stored_policy ? ", stored policy" : "");
      SolveSettings full_settings;
      full_settings.backend.kind = hevdp::dp::parse_backend(backend);
      full_settings.stored_policy = stored_policy;
      full_settings.memory_limit_bytes = std::size_t(1) << 34;
      P2Solver full(parametric_vehicle(), urban, o, full_settings);
      ASSERT_EQ(full.memory_estimate().checkpoint_spacing, 0);
      SolveSettings bounded_settings = full_settings;
      bounded_settings.memory_limit_bytes = full.memory_estimate().total() - 1;
      P2Solver bounded(parametric_vehicle(), urban, o, bounded_settings);
      ASSERT_EQ(bounded.memory_estimate().checkpoint_spacing, 32) << what;  // ceil(sqrt(993 stages))
      const P2Run a = full.solve(o.penalties, "a");
      const P2Run b = bounded.solve(o.penalties, "a");
      EXPECT_TRUE(testing::same_step_bits(a, b)) << what;
      EXPECT_EQ(a.summary.checkpoints, 0) << what;
      EXPECT_EQ(b.summary.checkpoints, 32) << what;  // ceil(993 / 32)
      EXPECT_EQ(std::memcmp(&a.summary.fuel_g, &b.summary.fuel_g, sizeof(double)), 0) << what;
      EXPECT_EQ(std::memcmp(&a.summary.total_cost_g, &b.summary.total_cost_g, sizeof(double)), 0) << what;
      ASSERT_EQ(a.costate.size(), b.costate.size());
      for (std::size_t k = 0; k < a.costate.size(); ++k) {
        const P2CostateSample &x = a.costate[k], &y = b.costate[k];
        ASSERT_EQ(std::memcmp(&x.costate_g, &y.costate_g, sizeof(double)), 0) << what << " step " << k;
        ASSERT_EQ(std::memcmp(&x.curvature_g, &y.curvature_g, sizeof(double)), 0) << what << " step " << k;
        ASSERT_EQ(std::memcmp(&x.engine_on_value_g, &y.engine_on_value_g, sizeof(double)), 0) << what << " step " << k;
      }
    }
}

// Each stage says what the estimate counts for it (BellmanStage::kind and
// batch_stages): the OpenCL stage the batch it really moves, capped by the stages.
TEST(StageKinds, EachStageReportsItsKindAndBatch) {
  const IntegratorModel model;
  const Problem p = integrator_problem(kDisturbance, 0.7);
  EXPECT_EQ(model.make_reference_stage(p)->kind(), StageKind::reference);
  EXPECT_EQ(model.make_reference_stage(p)->batch_stages(), 1);
  EXPECT_EQ(model.make_structure_aware_stage(p)->kind(), StageKind::structure_aware);
  for (const auto& [asked, used] : {std::pair{5, 5}, std::pair{64, 11}}) {
    OpenClOptions options;
    options.batch_stages = asked;
    const OpenClStage stage(p, model, select_opencl_device(-1), options);
    EXPECT_EQ(stage.kind(), StageKind::opencl);
    EXPECT_EQ(stage.batch_stages(), used) << asked;
  }
}

// Whatever reads every stage's rows keeps the full store: refused, not checkpointed.
TEST(Checkpoints, AFullStoreSolveIsRefusedRatherThanCheckpointed) {
  const P2Options o = testing::coarse_p2_options();
  SolveSettings s;
  s.backend.kind = hevdp::dp::Backend::cpu;
  s.full_store = true;
  const dp::MemoryEstimate full =
      p2_memory_estimate(parametric_vehicle(), testing::shared_artemis_urban(), o, s.backend);
  s.memory_limit_bytes = full.total() - 1;
  EXPECT_THROW(P2Solver(parametric_vehicle(), testing::shared_artemis_urban(), o, s), hevdp::InputError);
}

}  // namespace
}  // namespace hevdp::dp
