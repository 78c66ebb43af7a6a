// --export-dp end to end: the policy and the value functions read back from
// the HDF5 file drive the library's forward passes to the solve's
// trajectory.csv byte for byte (p2, and the series hybrid's value functions
// to every column's bits); study and sweep write one file per solve,
// tune refuses; a location that cannot take the file, a file-size or memory
// limit it would pass are refused before solving (exit 2, the file named),
// and a write that fails midway leaves no file, partial or whole.
#include <gtest/gtest.h>
#include <signal.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "cli/command_line.hpp"
#include "app/dp_export_files.hpp"
#include "export/dp_export_reader.hpp"
#include "export/dp_export_size.hpp"
#include "app/report.hpp"
#include "model/p2/p2_problem.hpp"
#include "model/shev/shev_problem.hpp"
#include "model/shev/shev_solve.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using namespace hevdp;

// Artemis Urban on a coarse grid: every solve well under a second. Without
// -q the solver says its memory estimate once built: refusals come before.
#define HEVDP_TEST_MISSION " --mission artemis_urban --soc-grid 0.4:0.005:0.8 --alpha-grid 0:0.1:2 --backend cpu "
constexpr const char* kLoud = HEVDP_TEST_MISSION;
constexpr const char* kMission = HEVDP_TEST_MISSION " -q ";
constexpr const char* kPenalties = " --gear-penalty 0.5 --start-penalty 1 ";

// A command line parsed as the program parses it.
struct Parsed {
  cli::CommandLine cl;
  explicit Parsed(const std::string& args) {
    std::istringstream in("hevdp " + args);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    cl.app.parse(static_cast<int>(argv.size()), argv.data());
  }
};

class DpExport : public hevdp::testing::ScratchDirTest {
 protected:
  DpExport() : ScratchDirTest("hevdp_dp_export") {}
  hevdp::testing::ProgramRun hevdp(const std::string& args, const std::string& env = "") {
    return hevdp::testing::run_hevdp(env, args, dir);
  }
  // The files in `dir` besides the test's own stderr capture.
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != "stderr.txt") names.insert(e.path().filename().string());
    return names;
  }
  // trajectory.csv as the library writes it from the file's policy
  // (stored-policy pass) or its cost-to-go and violation (value-based pass),
  // for the problem `solve_args` describe.
  static std::string trajectory_from_file(const fs::path& h5, const std::string& solve_args, bool stored_policy) {
    Parsed p("solve " + solve_args + " --out unused");
    const app::P2Request& o = p.cl.solve_request.p2;
    auto group = app::single_process();
    app::RunListener silent;
    app::Setup setup = app::load_setup(o, silent, *group);
    setup.options.penalties = p.cl.solve_request.penalties;
    const dp::Problem problem = build_p2_problem(setup.vehicle, setup.cycle, setup.options);
    const P2Model model;
    const dp::Solution solution = hdf5_export::read_dp_export(h5.string(), problem);
    const std::vector<dp_real> x0 = p2_initial_state(setup.options);
    const dp::ForwardResult forward = stored_policy ? dp::forward_stored_policy(problem, model, solution, x0)
                                                    : dp::forward_value_based(problem, model, solution, x0);
    return app::trajectory_csv(describe_p2_run(setup.vehicle, setup.cycle, setup.options, problem, forward));
  }
};

TEST_F(DpExport, StoredPolicyFromTheFileReproducesTheTrajectory) {
  const std::string args = std::string(kMission) + kPenalties + " --stored-policy";
  const hevdp::testing::ProgramRun r =
      hevdp("solve" + args + " --export-dp " + (dir / "dp.h5").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(entries(), (std::set<std::string>{"dp.h5", "out"}));  // no temporary file left beside it
  EXPECT_EQ(trajectory_from_file(dir / "dp.h5", args, true), hevdp::testing::file_text(dir / "out" / "trajectory.csv"));
}

TEST_F(DpExport, ValueFunctionsFromTheFileReproduceTheTrajectory) {
  const std::string args = std::string(kMission) + kPenalties;
  const hevdp::testing::ProgramRun r =
      hevdp("solve" + args + " --export-dp " + (dir / "dp.h5").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(trajectory_from_file(dir / "dp.h5", args, false), hevdp::testing::file_text(dir / "out" / "trajectory.csv"));
}

// A series-hybrid export (two states, initial state, window and ambient in
// place of the data's): its value functions read back drive the library's
// forward pass to trajectory.csv's every column, the problem built here from
// the built-in data with the options' values written in (docs/shev.md).
TEST_F(DpExport, AShevExportsValueFunctionsReproduceItsTrajectory) {
  const std::string args =
      " --model shev --experiment two-state --soc-grid 0.4:0.004:0.8 --temperature-grid -10:2:20 --u-grid 0:0.1:1 "
      "--soc-init 0.58 --soc-final-min 0.58 --soc-final-max 0.584 --temperature-init -4 --ambient-temperature 5 "
      "--backend cpu -q";
  const hevdp::testing::ProgramRun r =
      hevdp("solve" + args + " --export-dp " + (dir / "dp.h5").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  shev::ShevData data = shev::builtin_shev_data();
  data.soc_init = 0.58;
  data.soc_final_window = {0.58, 0.584};
  data.temperature_init_two_state_C = -4;
  data.ambient_C = 5;
  shev::ShevOptions options;
  options.experiment = shev::Experiment::two_state;
  options.soc_grid = {0.4, 0.004, 0.8};
  options.temperature_grid = {-10, 2, 20};
  options.u_grid = {0, 0.1, 1};
  const dp::Problem problem = shev::build_shev_problem(data, options);
  const dp::Solution solution = hdf5_export::read_dp_export((dir / "dp.h5").string(), problem);
  const dp::ForwardResult forward =
      dp::forward_value_based(problem, shev::ShevModel{}, solution, shev::shev_initial_state(data, options));
  const shev::ShevRun run = shev::describe_shev_run(data, options, problem, forward);
  const auto csv = hevdp::testing::read_trajectory(dir / "out" / "trajectory.csv");
  ASSERT_EQ(csv.rows, run.steps.size());
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const shev::ShevStep& s = run.steps[k];
    ASSERT_EQ(csv["u"][k], s.u) << k;
    ASSERT_EQ(csv["soc"][k], s.soc) << k;
    ASSERT_EQ(csv["temperature_C"][k], s.temperature_C) << k;
    ASSERT_EQ(csv["battery_current_A"][k], s.battery_current_A) << k;
    ASSERT_EQ(csv["fuel_g"][k], s.fuel_g) << k;
  }
  EXPECT_EQ(csv["soc"][0], 0.58);
  EXPECT_EQ(csv["temperature_C"][0], -4.0);
}

TEST_F(DpExport, ExportLeavesTheResultFolderUnchanged) {
  const std::string args = std::string(kMission) + kPenalties;
  ASSERT_EQ(hevdp("solve" + args + " --out " + (dir / "plain").string()).exit_code, 0);
  ASSERT_EQ(hevdp("solve" + args + " --export-dp " + (dir / "dp.h5").string() + " --out " + (dir / "out").string())
                .exit_code,
            0);
  EXPECT_EQ(hevdp::testing::file_text(dir / "plain" / "trajectory.csv"), hevdp::testing::file_text(dir / "out" / "trajectory.csv"));
}

TEST_F(DpExport, StudyAndSweepWriteOneFilePerSolveTuneRefuses) {
  const hevdp::testing::ProgramRun study =
      hevdp("study" + std::string(kMission) + "--export-dp " + (dir / "s.h5").string() + " --out " +
            (dir / "study").string());
  ASSERT_EQ(study.exit_code, 0) << study.stderr_text;
  const hevdp::testing::ProgramRun sweep =
      hevdp("sweep" + std::string(kMission) + "--gear-penalty 0,2 --export-dp " + (dir / "w.h5").string() +
            " --out " + (dir / "sweep").string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.stderr_text;
  EXPECT_EQ(entries(), (std::set<std::string>{"s_fuel_optimal.h5", "s_gear_shift_penalty.h5",
                                              "s_engine_start_penalty.h5", "s_torque_reserve_penalty.h5", "study",
                                              "w_point1.h5", "w_point2.h5", "sweep"}));
  // Point 2 of the sweep is gear penalty 2 g: its file gives that solve's value-based trajectory.
  const std::string point2 = std::string(kMission) + " --gear-penalty 2";
  ASSERT_EQ(hevdp("solve" + point2 + " --out " + (dir / "p2").string()).exit_code, 0);
  EXPECT_EQ(trajectory_from_file(dir / "w_point2.h5", point2, false), hevdp::testing::file_text(dir / "p2" / "trajectory.csv"));

  const hevdp::testing::ProgramRun tune = hevdp("tune" + std::string(kMission) + "--target 'gear_shifts_per_min<1' "
                                         "--export-dp " + (dir / "t.h5").string() + " --out " + (dir / "tune").string());
  EXPECT_EQ(tune.exit_code, 2);
  EXPECT_NE(tune.stderr_text.find("--export-dp " + (dir / "t.h5").string() + ": not for tune"), std::string::npos)
      << tune.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "tune"));
}

TEST_F(DpExport, LocationsThatCannotTakeTheFileAreRefusedBeforeSolving) {
  std::ofstream(dir / "plain") << "x";
  const std::pair<std::string, std::string> cases[] = {
      {(dir / "missing" / "dp.h5").string(), "does not exist or is not a folder"},
      {(dir / "plain" / "dp.h5").string(), "does not exist or is not a folder"},
      {dir.string(), "is a folder"},
      {"/proc/dp.h5", "cannot create a file in '/proc'"},
  };
  for (const auto& [path, why] : cases) {
    const hevdp::testing::ProgramRun r =
        hevdp("solve" + std::string(kLoud) + "--export-dp " + path + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << path;
    EXPECT_NE(r.stderr_text.find("--export-dp " + path + ": "), std::string::npos) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(why), std::string::npos) << r.stderr_text;
    EXPECT_EQ(r.stderr_text.find("memory estimate"), std::string::npos);  // refused before the solve's notices
    EXPECT_EQ(entries(), (std::set<std::string>{"plain"})) << path;
  }
}

TEST_F(DpExport, FileSizeAndMemoryLimitsAreRefusedBeforeSolving) {
  const std::string h5 = (dir / "dp.h5").string();
  // dash's ulimit -f counts 512-byte blocks: 200 KiB, below the export's bound (about 13 MiB here).
  const hevdp::testing::ProgramRun small_file =
      hevdp("solve" + std::string(kLoud) + "--export-dp " + h5 + " --out " + (dir / "out").string(), "ulimit -f 400;");
  EXPECT_EQ(small_file.exit_code, 2);
  EXPECT_NE(small_file.stderr_text.find("--export-dp " + h5 + ": the export takes at most"), std::string::npos)
      << small_file.stderr_text;
  EXPECT_NE(small_file.stderr_text.find("file-size limit"), std::string::npos) << small_file.stderr_text;
  EXPECT_EQ(small_file.stderr_text.find("memory estimate"), std::string::npos) << small_file.stderr_text;

  // A memory limit the solve fits but the solve and the writing together do not.
  Parsed p("solve" + std::string(kMission) + "--out unused");
  auto group = app::single_process();
  app::RunListener silent;
  const app::P2Request& o = p.cl.solve_request.p2;
  const app::Setup setup = app::load_setup(o, silent, *group);
  const P2Solver solver(setup.vehicle, setup.cycle, setup.options, hevdp::testing::cpu_backend());
  const double limit_mib =
      (solver.memory_estimate().total() +
       hdf5_export::estimate_dp_export(p2_problem_shape(setup.vehicle, setup.cycle, setup.options)).memory_bytes / 2) /
      1048576.0;
  const hevdp::testing::ProgramRun tight = hevdp("solve" + std::string(kLoud) + fmt::format("--memory-limit-mib {} ", limit_mib) +
                                          "--export-dp " + h5 + " --out " + (dir / "out").string());
  EXPECT_EQ(tight.exit_code, 2);
  EXPECT_NE(tight.stderr_text.find("--export-dp " + h5 + ": writing it needs"), std::string::npos) << tight.stderr_text;
  EXPECT_EQ(tight.stderr_text.find("memory estimate"), std::string::npos) << tight.stderr_text;
  EXPECT_TRUE(entries().empty());
}

TEST_F(DpExport, AWriteThatFailsMidwayLeavesNoFile) {
  const std::string h5 = (dir / "dp.h5").string();
  Parsed p("solve" + std::string(kMission) + "--export-dp " + h5 + " --out unused");
  auto group = app::single_process();
  app::RunListener silent;
  const app::P2Request& o = p.cl.solve_request.p2;
  const app::Setup setup = app::load_setup(o, silent, *group);
  P2Solver solver(setup.vehicle, setup.cycle, setup.options, hevdp::testing::cpu_backend());
  std::string message;
  {
    app::DpExportFiles exports(o, setup, 1, silent, *group);  // checked with no file-size limit yet
    // The disk fills up after the check: a file-size limit of 256 KiB from here on.
    rlimit before{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
    rlimit small = before;
    small.rlim_cur = 256 * 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    const auto old_handler = signal(SIGXFSZ, SIG_IGN);  // the write fails instead of the process (as hevdp does)
    try {
      solver.solve(p.cl.solve_request.penalties, "solve", {}, exports.sink(""));
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &before);
    signal(SIGXFSZ, old_handler);
  }  // the exports were never committed
  EXPECT_NE(message.find("cannot write '" + (dir / ".dp.h5.partial-").string()), std::string::npos) << message;
  EXPECT_TRUE(entries().empty());
}

}  // namespace
