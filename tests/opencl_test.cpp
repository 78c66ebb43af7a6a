// The OpenCL backend (on PoCL in CI) against the scalar reference: cost-to-go
// of every stage and the whole policy byte for byte, then the forward
// trajectories and summaries; and the fallback paths. Nothing here skips: a
// machine without a usable OpenCL device fails these tests.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/backend.hpp"
#include "host/opencl_stage.hpp"
#include "integrator_problem.hpp"
#include "model/vehicles/builtin_vehicles.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_solve.hpp"
#include "model/studies/p2_study.hpp"
#include "run_bits.hpp"
#include "test_support.hpp"

namespace hevdp::dp {
namespace {

void expect_same_bits(const Solution& a, const Solution& b, const std::string& what) {
  ASSERT_TRUE(hevdp::testing::same_solution_bits(a, b)) << what;
}

Solution solve_with(const Problem& p, const Model& model, BellmanStage& stage) {
  return solve_backward(p, model, stage, std::size_t(1) << 34);
}

Solution reference(const Problem& p, const Model& model) {
  auto stage = model.make_reference_stage(p);
  return solve_with(p, model, *stage);
}

Solution opencl(const Problem& p, const Model& model, int local_size, int batch = 64, bool structure_aware = true,
                int lanes = OpenClOptions::kAuto) {
  OpenClOptions options;
  options.lanes = lanes;
  options.local_size = local_size;
  options.batch_stages = batch;
  options.structure_aware = structure_aware;
  OpenClStage stage(p, model, select_opencl_device(-1), options);
  return solve_with(p, model, stage);
}

TEST(OpenCl, DeviceWithDoublePrecisionIsThere) {
  const std::vector<OpenClDeviceInfo> devices = list_opencl_devices();
  ASSERT_FALSE(devices.empty()) << "no OpenCL device: install pocl-opencl-icd (scripts/install-deps.sh)";
  EXPECT_TRUE(select_opencl_device(-1).fp64);
}

TEST(OpenCl, TinyModelBitIdenticalAcrossWorkGroupSizesAndBatches) {
  const Problem p = integrator_problem({1, -2, 0, 2, 1, -1, 1, 1, -2, 0, 1}, 0.7);
  const IntegratorModel model;
  const Solution ref = reference(p, model);
  for (bool structured : {true, false})
    for (int local : {0, 1, 16})
      for (int batch : {1, 4, 64})
        expect_same_bits(ref, opencl(p, model, local, batch, structured),
                         fmt::format("structure-aware {} local {} batch {}", structured, local, batch));
}

using testing::coarse_p2_options;
Cycle artemis_urban() { return testing::shared_artemis_urban(); }

// Which bits the OpenCL runs are compared with: the scalar reference's, or
// the cpu structure-aware stage's (the default grid, where the reference
// alone would take most of this test's time): structure_aware_test compares
// that one with the reference there for the fuel-optimal strategy and the
// gear penalty, and for every strategy on the coarse grid.
enum class Against { reference, cpu_compared_with_the_reference };

// lanes: of the line-form kernel (structure-aware only): 1 as on GPUs, 8 as on CPU devices.
// One p2 problem and the solution and forward pass the OpenCL runs must give, solved once.
struct P2Expected {
  P2Options options;
  Problem problem;
  Solution solution;
  ForwardResult forward;
  P2Expected(const P2Options& o, Against against)
      : options(o), problem(build_p2_problem(parametric_vehicle(), artemis_urban(), o)) {
    const P2Model model;
    solution = against == Against::reference ? reference(problem, model)
                                             : solve_with(problem, model, *model.make_structure_aware_stage(problem));
    forward = forward_value_based(problem, model, solution, p2_initial_state(o));
  }
};

void expect_p2_identical(const P2Expected& e, const std::vector<int>& local_sizes, bool structured,
                         const std::vector<int>& lanes = {OpenClOptions::kAuto}) {
  const P2Options& o = e.options;
  const Problem& p = e.problem;
  const P2Model model;
  const Solution& ref = e.solution;
  const std::vector<dp_real> x0 = p2_initial_state(o);
  const ForwardResult& fref = e.forward;
  const std::string what = fmt::format("penalties {}/{}/{} soc {} alpha {}", o.penalties.gear_g, o.penalties.start_g,
                                       o.penalties.reserve_g, o.soc_grid.to_string(), o.alpha_grid.to_string());
  for (int local : local_sizes) {
    for (int lane : lanes) {
      const std::string config = what + fmt::format(" local {} structure-aware {} lanes {}", local, structured, lane);
      const Solution ocl = opencl(p, model, local, 64, structured, lane);
      expect_same_bits(ref, ocl, config);
      const ForwardResult f = forward_value_based(p, model, ocl, x0);
      ASSERT_EQ(f.states.size(), fref.states.size()) << config;
      EXPECT_EQ(std::memcmp(f.states.data(), fref.states.data(), f.states.size() * sizeof(dp_real)), 0) << config;
      EXPECT_EQ(f.controls, fref.controls) << config;
      EXPECT_EQ(std::memcmp(&f.total_cost, &fref.total_cost, sizeof(double)), 0) << config;
    }
  }
}

std::vector<Penalties> four_strategies() {
  std::vector<Penalties> out;
  for (const Strategy& s : paper_strategies(stored_study_factors("p2-table1-parametric"))) out.push_back(s.penalties);
  return out;
}

TEST(OpenCl, P2CoarseGridArtemisUrbanAllStrategies) {
  // Every strategy with the runtime's work-group size; the work-group sizes
  // (bits must not depend on them) and the full-grid kernel with one
  // strategy, the gear shift penalty, against the full-grid reference. The
  // others against the cpu stage, which StructureAware.P2CoarseGridIdenticalToTheFullGrid
  // holds to the reference's bits on the same grid for every strategy.
  const std::vector<Penalties> strategies = four_strategies();
  for (size_t k = 0; k < strategies.size(); ++k) {
    const P2Expected expected(coarse_p2_options(strategies[k]),
                              k == 1 ? Against::reference : Against::cpu_compared_with_the_reference);
    expect_p2_identical(expected, k == 1 ? std::vector<int>{64, 0, 3} : std::vector<int>{0}, true, {1, 8});
    if (k == 1) expect_p2_identical(expected, {64}, false);
  }
}

TEST(OpenCl, P2DefaultGridArtemisUrbanAllStrategies) {
  const std::vector<Penalties> strategies = four_strategies();
  for (size_t k = 0; k < strategies.size(); ++k) {
    P2Options o;  // the default grid
    o.penalties = strategies[k];
    const P2Expected expected(o, Against::cpu_compared_with_the_reference);
    // 401 soc states: the last lanes of 8 are padding. (The full-grid
    // kernel, one work item per state whatever the grid, is compared on the
    // coarse grid above, at three work-group sizes: here it took three
    // quarters of this test's time.)
    expect_p2_identical(expected, {2}, true, {1, 8});
  }
}

TEST(OpenCl, SummariesEqualThroughTheSolvePath) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = artemis_urban();
  const P2Options o = coarse_p2_options({0.3, 8, 1});
  const SolveSettings cpu = testing::cpu_backend();
  SolveSettings ocl;
  ocl.backend.kind = hevdp::dp::Backend::opencl;
  const P2Run a = solve_p2(v, c, o, cpu, "x");
  const P2Run b = solve_p2(v, c, o, ocl, "x");
  EXPECT_EQ(a.summary.backend, "cpu");
  EXPECT_EQ(b.summary.backend, "opencl");
  EXPECT_EQ(std::memcmp(&a.summary.fuel_g, &b.summary.fuel_g, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.summary.soc_final, &b.summary.soc_final, sizeof(double)), 0);
  EXPECT_EQ(a.summary.gear_shifts, b.summary.gear_shifts);
  EXPECT_EQ(a.summary.engine_starts, b.summary.engine_starts);
  EXPECT_EQ(std::memcmp(&a.summary.torque_reserve_mean, &b.summary.torque_reserve_mean, sizeof(double)), 0);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t k = 0; k < a.steps.size(); ++k)
    ASSERT_EQ(std::memcmp(&a.steps[k].soc, &b.steps[k].soc, sizeof(double)), 0) << "step " << k;
}

TEST(OpenCl, OneSolverForManyPenaltiesGivesTheCpuBits) {
  // A sweep keeps the device program and buffers; params_changed re-uploads the factors.
  const Vehicle v = parametric_vehicle();
  const Cycle c = artemis_urban();
  SolveSettings ocl;
  ocl.backend.kind = hevdp::dp::Backend::opencl;
  P2Solver solver(v, c, coarse_p2_options(), ocl);
  for (const Penalties& pen : four_strategies()) {
    const P2Run on_device = solver.solve(pen, "x");
    const P2Run on_cpu = solve_p2(v, c, coarse_p2_options(pen), testing::cpu_backend(), "x");
    EXPECT_EQ(on_device.summary.backend, "opencl");
    EXPECT_TRUE(testing::same_step_bits(on_device, on_cpu));
  }
}

// ---- fallback paths, through the program as a user runs it ----

testing::ProgramRun hevdp_with_env(const std::string& env, const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path() / ("hevdp_ocl_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string cycle = (dir / "short.csv").string();
  std::ofstream(cycle) << "time_s,speed_kmh\n0,0\n1,8\n2,16\n3,24\n4,30\n5,30\n6,20\n7,10\n8,0\n";
  const testing::ProgramRun r = testing::run_hevdp(
      env, args + " --cycle " + cycle + " --out " + (dir / "out").string() + " --soc-grid 0.5:0.002:0.7 --alpha-grid 0:0.25:2",
      dir);
  std::filesystem::remove_all(dir);
  return r;
}

TEST(OpenCl, NoPlatformFallsBackWithAutoAndFailsWithOpencl) {
  const auto empty = std::filesystem::temp_directory_path() / ("hevdp_no_icd_" + std::to_string(getpid()));
  std::filesystem::create_directories(empty);
  const std::string env = "OCL_ICD_VENDORS=" + empty.string();
  const testing::ProgramRun a = hevdp_with_env(env, "solve --backend auto");
  EXPECT_EQ(a.exit_code, 0) << a.stderr_text;
  EXPECT_NE(a.stderr_text.find("OpenCL is not usable"), std::string::npos) << a.stderr_text;
  const testing::ProgramRun o = hevdp_with_env(env, "solve --backend opencl");
  EXPECT_EQ(o.exit_code, 2) << o.stderr_text;
  EXPECT_NE(o.stderr_text.find("no OpenCL platform"), std::string::npos) << o.stderr_text;
  std::filesystem::remove_all(empty);
}

TEST(OpenCl, UnknownDeviceFallsBackWithAutoAndFailsWithOpencl) {
  const testing::ProgramRun a = hevdp_with_env("", "solve --backend auto --device 99");
  EXPECT_EQ(a.exit_code, 0) << a.stderr_text;
  EXPECT_NE(a.stderr_text.find("--device 99"), std::string::npos) << a.stderr_text;
  const testing::ProgramRun o = hevdp_with_env("", "solve --backend opencl --device 99");
  EXPECT_EQ(o.exit_code, 2) << o.stderr_text;
}

// The same choice in the engine itself, as a library user makes it (and the
// sanitizer's run, which does not run the program, checks it).
TEST(OpenCl, UnknownDeviceFallsBackWithAutoAndFailsWithOpenclInTheEngine) {
  const Problem p = integrator_problem({1, -1}, 0);
  const IntegratorModel model;
  BackendChoice choice;
  choice.device = 99;
  std::vector<std::pair<std::string, bool>> notices;
  const auto notice = [&](const std::string& text, bool warning) { notices.emplace_back(text, warning); };
  const std::unique_ptr<BellmanStage> fallback = make_bellman_stage(p, model, choice, notice);
  EXPECT_EQ(fallback->kind(), StageKind::structure_aware);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_TRUE(notices[0].second);  // a warning, named with the field's id for the front end to word
  EXPECT_NE(notices[0].first.find("{device} 99"), std::string::npos) << notices[0].first;
  choice.kind = Backend::opencl;
  try {
    make_bellman_stage(p, model, choice, notice);
    ADD_FAILURE() << "an unknown device was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.fields().front(), "backend") << e.what();
  }
}

TEST(OpenCl, GridTooLargeForTheDeviceIsRefused) {
  Problem p = integrator_problem({1, 2}, 0);
  const IntegratorModel model;
  OpenClDevice d = select_opencl_device(-1);
  d.global_memory_bytes = 1024;  // pretend a tiny device
  EXPECT_THROW(OpenClStage(p, model, d), OpenClUnavailable);
}

}  // namespace
}  // namespace hevdp::dp
