// The memory estimate (host/dp_memory_estimate.hpp) against what a solve
// really takes: the peak RSS of the hevdp process (wait4's ru_maxrss) on each
// backend stays within the estimate it printed before solving; refusals come
// before anything proportional is allocated; flat indices are refused at the
// 32-bit boundary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "host/backend.hpp"
#include "host/dp_memory_estimate.hpp"
#include "host/input_error.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hevdp;

namespace {

struct Measured {
  int exit_code = -1;
  double peak_mib = 0;      // ru_maxrss of the process
  double estimate_mib = 0;  // from its "memory estimate: X MiB" notice
  std::string stderr_text;
};

// Runs hevdp with `args` (split at spaces) as a child and takes its own peak RSS.
Measured run_measured(const std::string& args, const fs::path& scratch) {
  std::vector<std::string> words{HEVDP_BINARY};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const fs::path err = scratch / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen(err.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Measured m;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  m.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  m.peak_mib = usage.ru_maxrss / 1024.0;  // KiB on Linux
  std::ifstream text(err);
  std::stringstream ss;
  ss << text.rdbuf();
  m.stderr_text = ss.str();
  std::smatch match;
  if (std::regex_search(m.stderr_text, match, std::regex("memory estimate: ([0-9.]+) MiB")))
    m.estimate_mib = std::stod(match[1]);
  return m;
}

class MemoryEstimate : public hevdp::testing::ScratchDirTest {
 protected:
  MemoryEstimate() : ScratchDirTest("hevdp_memory") {}

  // The estimate covers the peak, and is no more than twice it: the cost-to-go
  // dominates these grids, and the estimate counts it twice until the
  // constraint-violation value function is in dp::Solution (then the ratio
  // nears 1). The margin in the estimate itself is its runtime allowance:
  // 16 MiB for the process, 128 MiB more for the OpenCL runtime.
  void expect_within(const std::string& backend, const std::string& grid) {
    const std::string cycle = std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv";
    const Measured m =
        run_measured("solve --backend " + backend + " --cycle " + cycle + " " + grid + " --out " + (dir / "o").string(),
                     dir);
    ASSERT_EQ(m.exit_code, 0) << m.stderr_text;
    ASSERT_GT(m.estimate_mib, 0) << m.stderr_text;
    RecordProperty("peak_rss_mib_" + backend, std::to_string(m.peak_mib));
    RecordProperty("estimate_mib_" + backend, std::to_string(m.estimate_mib));
    std::printf("%s: peak RSS %.1f MiB, estimate %.1f MiB (%.0f %%)\n", backend.c_str(), m.peak_mib, m.estimate_mib,
                100 * m.peak_mib / m.estimate_mib);
    EXPECT_LE(m.peak_mib, m.estimate_mib) << m.stderr_text;
    EXPECT_LE(m.estimate_mib, 2 * m.peak_mib) << m.stderr_text;
  }
};

TEST_F(MemoryEstimate, PeakRssOfTheCpuBackendStaysWithinTheEstimate) {
  expect_within("cpu", "--soc-grid 0.4:0.0002:0.8 --alpha-grid 0:0.1:2");  // 20 010 states: 152 MiB of cost-to-go
}

TEST_F(MemoryEstimate, PeakRssOfTheOpenClBackendStaysWithinTheEstimate) {
  expect_within("opencl", "--soc-grid 0.4:0.0002:0.8 --alpha-grid 0:0.1:2");
}

TEST_F(MemoryEstimate, PeakRssOfTheReferenceBackendStaysWithinTheEstimate) {
  expect_within("reference", "--soc-grid 0.4:0.0008:0.8 --alpha-grid 0:1:2");  // 5010 states, 15 controls
}

// Under a limit below the full store's estimate the solve runs checkpointed
// (host/dp_checkpoints.hpp): its peak RSS within its own estimate and below
// the full store's value rows alone, its trajectory byte for byte the full
// store's, and summary.json says which mode ran.
void expect_checkpointed_within(const std::string& backend, const fs::path& dir) {
  const std::string cycle = std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv";
  const std::string common = "solve --backend " + backend + " --cycle " + cycle +
                             " --soc-grid 0.4:0.0002:0.8 --alpha-grid 0:0.1:2 --out ";
  const Measured full = run_measured(common + (dir / "full").string(), dir);
  ASSERT_EQ(full.exit_code, 0) << full.stderr_text;
  ASSERT_GT(full.estimate_mib, 0) << full.stderr_text;
  const int limit = static_cast<int>(full.estimate_mib) - 1;
  const Measured bounded =
      run_measured(common + (dir / "bounded").string() + " --memory-limit-mib " + std::to_string(limit), dir);
  ASSERT_EQ(bounded.exit_code, 0) << bounded.stderr_text;
  ASSERT_GT(bounded.estimate_mib, 0) << bounded.stderr_text;
  std::printf("%s checkpointed: peak RSS %.1f MiB, estimate %.1f MiB; full store: peak %.1f MiB, estimate %.1f MiB\n",
              backend.c_str(), bounded.peak_mib, bounded.estimate_mib, full.peak_mib, full.estimate_mib);
  ::testing::Test::RecordProperty("checkpointed_peak_rss_mib_" + backend, std::to_string(bounded.peak_mib));
  ::testing::Test::RecordProperty("checkpointed_estimate_mib_" + backend, std::to_string(bounded.estimate_mib));
  EXPECT_NE(bounded.stderr_text.find("checkpointed"), std::string::npos) << bounded.stderr_text;
  EXPECT_LE(bounded.peak_mib, bounded.estimate_mib) << bounded.stderr_text;
  // 994 rows x 20 010 states x 8 bytes: 152 MiB of cost-to-go in the full store.
  EXPECT_LT(bounded.peak_mib, 994.0 * 20010 * 8 / 1048576.0) << bounded.stderr_text;
  EXPECT_EQ(hevdp::testing::file_text(dir / "bounded" / "trajectory.csv"), hevdp::testing::file_text(dir / "full" / "trajectory.csv"));
  EXPECT_EQ(hevdp::testing::file_text(dir / "bounded" / "costate.csv"), hevdp::testing::file_text(dir / "full" / "costate.csv"));
  const std::string summary = hevdp::testing::file_text(dir / "bounded" / "summary.json");
  EXPECT_NE(summary.find("\"memory_mode\": \"checkpointed\""), std::string::npos) << summary;
  EXPECT_EQ(hevdp::testing::file_text(dir / "full" / "summary.json").find("memory_mode"), std::string::npos);
  // What the forward pass recomputed: 993 stages in several segments, so a
  // cone or a whole segment at least, each whole one counted with its time.
  const auto recomputed = nlohmann::json::parse(summary).at("recomputed");
  const int whole = recomputed.at("whole_segments").get<int>(), cones = recomputed.at("cones").get<int>();
  EXPECT_GE(whole + cones, 1) << summary;
  EXPECT_EQ(whole > 0, recomputed.at("whole_segment_seconds").get<double>() > 0) << summary;
  EXPECT_EQ(cones > 0, recomputed.at("cone_seconds").get<double>() > 0) << summary;
}

TEST_F(MemoryEstimate, CheckpointedSolveOnTheCpuStaysWithinItsEstimate) { expect_checkpointed_within("cpu", dir); }

TEST_F(MemoryEstimate, CheckpointedSolveOnOpenClStaysWithinItsEstimate) { expect_checkpointed_within("opencl", dir); }

// The export writes every stage's rows, so it keeps the full store: under a
// limit the full store does not fit, refused before solving, naming the
// export and what to do, where the same solve without it runs checkpointed.
TEST_F(MemoryEstimate, AnExportBeyondTheLimitIsRefusedNotCheckpointed) {
  const std::string cycle = std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv";
  const Measured m = run_measured("solve --backend cpu --cycle " + cycle + " --memory-limit-mib 60 --export-dp " +
                                      (dir / "dp.h5").string() + " --out " + (dir / "o").string(),
                                  dir);
  EXPECT_EQ(m.exit_code, 2) << m.stderr_text;
  for (const char* part : {"--export-dp", "every stage", "--memory-limit-mib", "without --export-dp"})
    EXPECT_NE(m.stderr_text.find(part), std::string::npos) << part << "\n" << m.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "o"));
  EXPECT_FALSE(fs::exists(dir / "dp.h5"));
}

// The grids of the issue that allocated gigabytes before the refusal: now the
// refusal comes from the sizes, with the process still small.
TEST_F(MemoryEstimate, RefusalsComeBeforeTheAllocation) {
  const std::string cycle = std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv";
  for (const std::string& args : {std::string("--backend cpu --soc-grid 0.4:4e-8:0.8 --memory-limit-mib 1000"),
                                  std::string("--backend cpu --alpha-grid 0:2e-7:2 --memory-limit-mib 1000"),
                                  std::string("--soc-grid 0:1e-8:0.999")}) {
    const Measured m = run_measured("solve --cycle " + cycle + " " + args + " --out " + (dir / "o").string(), dir);
    EXPECT_EQ(m.exit_code, 2) << args << "\n" << m.stderr_text;
    EXPECT_NE(m.stderr_text.find("grid too large"), std::string::npos) << m.stderr_text;
    EXPECT_LT(m.peak_mib, 64) << args;
    EXPECT_FALSE(fs::exists(dir / "o"));
  }
}

TEST_F(MemoryEstimate, TheRefusalGivesTheBreakdown) {
  const Measured m = run_measured("solve --backend cpu --memory-limit-mib 20 --out " + (dir / "o").string(), dir);
  EXPECT_EQ(m.exit_code, 2);
  for (const char* part : {"cost-to-go", "constraint violation", "policy", "stage", "forward pass", "--soc-grid"})
    EXPECT_NE(m.stderr_text.find(part), std::string::npos) << part << "\n" << m.stderr_text;
}

// The shape estimated from the options is the shape of the problem built from them.
TEST(ProblemShape, P2ShapeAgreesWithTheBuiltProblem) {
  const Vehicle v = parametric_vehicle();
  const Cycle c = nedc();
  const P2Options o = hevdp::testing::coarse_p2_options();
  const dp::ProblemShape expected = p2_problem_shape(v, c, o);
  const dp::ProblemShape built = dp::shape_of(build_p2_problem(v, c, o));
  EXPECT_EQ(expected.n_states(), built.n_states());
  EXPECT_EQ(expected.n_controls(), built.n_controls());
  EXPECT_EQ(expected.n_groups(), built.n_groups());
  EXPECT_EQ(expected.control_sizes, built.control_sizes);
  EXPECT_EQ(expected.n_stages, built.n_stages);
  EXPECT_EQ(expected.n_exo, built.n_exo);
  EXPECT_EQ(expected.n_params, built.n_params);
  // By hand: 0.4:0.00125:0.8 has 321 soc nodes, times gears and 2 engine states; 21 alphas x gears.
  EXPECT_EQ(expected.n_states(), 321LL * v.n_gears() * 2);
  EXPECT_EQ(expected.n_controls(), 21LL * v.n_gears());
}

// Each backend counts its own bytes (StageBytes): what the estimate counts
// before the stage exists (dp::stage_bytes of the choice) is what the stage
// that runs reports, OpenCL's with the batch it really uses: the options',
// capped by the stages. The p2 problem on NEDC, with the line form on cpu.
TEST(StageBytes, TheChoicesEstimateIsTheRunningStagesOwnCount) {
  const P2Model model;
  const dp::Problem problem = build_p2_problem(parametric_vehicle(), nedc(), hevdp::testing::coarse_p2_options());
  const dp::ProblemShape shape = dp::shape_of(problem);
  for (const dp::Backend backend : {dp::Backend::reference, dp::Backend::cpu, dp::Backend::opencl}) {
    for (const int batch : {7, 64, 100000}) {
      dp::BackendChoice choice;
      choice.kind = backend;
      choice.opencl.batch_stages = batch;
      const auto stage = dp::make_bellman_stage(problem, model, choice, {});
      const dp::StageBytes before = dp::stage_bytes(shape, model, choice), running = stage->bytes(shape, model);
      EXPECT_EQ(before.host, running.host) << dp::backend_name(backend) << " batch " << batch;
      EXPECT_EQ(before.device, running.device) << dp::backend_name(backend) << " batch " << batch;
      EXPECT_EQ(before.runtime, running.runtime) << dp::backend_name(backend) << " batch " << batch;
      if (backend != dp::Backend::opencl) continue;
      EXPECT_EQ(stage->batch_stages(), std::min(batch, problem.n_stages));
      // The rings hold a row per stage of the batch, and one more: a larger batch holds more.
      const std::size_t rings = 2 * sizeof(dp_real) * static_cast<std::size_t>(shape.n_states());
      dp::BackendChoice one = choice;
      one.opencl.batch_stages = 1;
      const std::size_t per_stage_policy = sizeof(uint32_t) * static_cast<std::size_t>(shape.n_states());
      EXPECT_EQ(before.device - dp::stage_bytes(shape, model, one).device,
                static_cast<std::size_t>(stage->batch_stages() - 1) * (rings + per_stage_policy + sizeof(uint32_t)));
    }
  }
}

// One continuous dimension of n nodes, one control of one value.
dp::ProblemShape line_of(long long n, int n_stages) {
  dp::ProblemShape s;
  s.state_grid.add_continuous("x", {0, 1, static_cast<double>(n - 1)});
  s.control_sizes = {1};
  s.n_stages = n_stages;
  s.n_exo = 1;
  return s;
}

// DP_MAX_DIMS (4) values per state: 2^29 - 1 states is the last that fits an int.
TEST(IndexRange, StatesTimesDimensionsAtTheBoundary) {
  const P2Model model;
  const long long last = (static_cast<long long>(INT32_MAX) + 1) / DP_MAX_DIMS - 1;
  EXPECT_NO_THROW(dp::check_index_range(line_of(last, 10), model, dp::StageKind::structure_aware, 64));
  EXPECT_THROW(dp::check_index_range(line_of(last + 1, 10), model, dp::StageKind::structure_aware, 64), InputError);
}

// On OpenCL the ring of 65 rows is indexed with int offsets.
TEST(IndexRange, OpenClRingRowsAtTheBoundary) {
  const P2Model model;
  const long long last = INT32_MAX / 65;
  EXPECT_NO_THROW(dp::check_index_range(line_of(last, 100), model, dp::StageKind::opencl, 64));
  EXPECT_THROW(dp::check_index_range(line_of(last + 1, 100), model, dp::StageKind::opencl, 64), InputError);
  EXPECT_NO_THROW(dp::check_index_range(line_of(last + 1, 100), model, dp::StageKind::structure_aware, 64));
}

}  // namespace
