// The series-hybrid benchmark (model/shev/, docs/shev.md): its data against
// the shared files it came from, its physics against the README's equations
// computed here independently, every backend's bits on all three
// experiments, and the published numbers.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "host/opencl_device.hpp"
#include "host/opencl_stage.hpp"
#include "model/files/numeric_csv.hpp"
#include "model/shev/shev_driveline.hpp"
#include "model/shev/shev_problem.hpp"
#include "model/shev/shev_solve.hpp"
#include "solution_bits.hpp"
#include "test_support.hpp"

namespace hevdp::shev {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(HEVDP_SHARED_DATA) / "shev";

const ShevData& shared_data() {
  static const ShevData d = load_shev_data_dir(kData.string());
  return d;
}

TEST(ShevData, BuiltInCopyIsTheGeneratorsOutputForTheSharedFolder) {
  const std::string committed = hevdp::testing::file_text(fs::path(HEVDP_SOURCE_DIR) / "model/shev/shev-wltp3.json");
  EXPECT_EQ(shev_data_json_text(shared_data()), committed)
      << "run build/hevdp-make-shev-data ../shared/data/shev model/shev/shev-wltp3.json";
  EXPECT_EQ(shev_data_json_text(builtin_shev_data()), committed);
}

TEST(ShevData, ScalarsAreThoseOfTheReadme) {
  const ShevData& d = shared_data();
  EXPECT_EQ(d.mass_kg, 1200.0);
  EXPECT_EQ(d.capacity_Ah, 21.6);
  EXPECT_EQ(d.capacity_small_battery_Ah, 10.8);
  EXPECT_EQ(d.cycle_time_s.size(), 1801u);
  EXPECT_EQ(d.eff_speed_rad_per_s.size(), 14u);
  EXPECT_EQ(d.eff_torque_Nm.size(), 21u);
  EXPECT_EQ(d.ocv_soc.size(), 17u);
}

TEST(ShevData, BadFolderNamesTheFileAndField) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("hevdp_shev_bad_{}", ::getpid());
  fs::create_directories(dir);
  for (const char* f : {"cycle_wltp3.csv", "mot_eff_map.csv", "batt_ocv.csv"}) fs::copy_file(kData / f, dir / f);
  std::string scalars = hevdp::testing::file_text(kData / "scalars.json");
  scalars.replace(scalars.find("\"mass_kg\": 1200.0"), 17, "\"mass_kg\": -5.0");
  std::ofstream(dir / "scalars.json") << scalars;
  try {
    load_shev_data_dir(dir.string());
    ADD_FAILURE() << "a negative mass was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("veh.mass_kg"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A second that no control drives from any state is bad input naming the
// cycle and the second, found before the backward pass (not a forward pass
// that finds no feasible control at its first step).
TEST(ShevData, ASecondNoControlCanDriveIsRefusedNamingTheCycle) {
  ShevData d = shared_data();
  d.cycle_file = "edited.csv";
  d.cycle_speed_mps[98] = 1e5;
  // Why no control can drive it, from the README's equations: the drag alone,
  // f2 v^3 (over 1e14 W, times an efficiency of at least 0.5), is beyond the
  // gen-set's maximum plus the most the battery delivers at any soc and
  // temperature, v_oc^2 / (4 R) with the highest open-circuit voltage and the
  // least resistance of R(T) over -10 .. 20 C (at 20 C).
  const double v_oc_max = *std::max_element(d.ocv_V.begin(), d.ocv_V.end());
  const double r_min = 0.07877443420743539 * (0.001 * 20 * 20 - 0.0903 * 20 + 2.452);
  EXPECT_GT(0.5 * 0.3664 * 1e15, d.gen_power_max_W + v_oc_max * v_oc_max / (4 * r_min));
  for (const Experiment e : {Experiment::base, Experiment::two_state}) {
    ShevOptions o;
    o.experiment = e;
    o.soc_grid = {0.4, 0.02, 0.8};
    o.temperature_grid = {-10, 5, 20};
    ShevSettings settings;
    settings.backend.kind = hevdp::dp::Backend::cpu;
    try {
      ShevSolver solver(d, o, settings);
      ADD_FAILURE() << "an impossible second was accepted";
    } catch (const InputError& error) {
      const std::string what = error.what();
      EXPECT_EQ(error.file(), "edited.csv");
      EXPECT_NE(what.find("1 step(s) ask the battery for more power"), std::string::npos) << what;
      EXPECT_NE(what.find("t = 98 s: 360000.0 km/h"), std::string::npos) << what;
    }
  }
}

// Data whose polynomials or scalars would solve to garbage are refused where
// the problem evaluates them. The values the messages name are worked by
// hand: -10 u^2 + 2 u + 0.1 at u = 0.25 is -0.025 g/s (the first grid node
// of 0:0.25:1 where it is negative); R(-9 C) with a0 = -1 is
// 0.0788 (0.081 + 0.8127 - 1) < 0, while R(-10 C) = 0.0788 x 0.003 > 0.
TEST(ShevData, NegativeFuelOrResistanceAndOverflowingPowerAreRefused) {
  auto refused = [](const ShevData& d, const ShevOptions& o, const std::string& expected) {
    try {
      build_shev_problem(d, o);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  ShevOptions o;
  o.soc_grid = {0.4, 0.02, 0.8};
  o.u_grid = {0, 0.25, 1};
  ShevData fuel = shared_data();
  fuel.fuel_coefs_g_per_s = {-10, 2, 0.1};
  refused(fuel, o, "the fuel rate at u = 0.25 of u_grid is -0.025 g/s");
  ShevOptions two = o;
  two.experiment = Experiment::two_state;
  two.temperature_grid = {-10, 1, 20};
  ShevData resistance = shared_data();
  resistance.resistance_poly[2] = -1;
  refused(resistance, two, "the resistance at -9 C is");
  // The data's window [0.6, 0.601] lies between the nodes 0.598 and 0.602 of 0.41:0.004:0.81.
  ShevOptions shifted = o;
  shifted.soc_grid = {0.41, 0.004, 0.81};
  refused(shared_data(), shifted, "the final soc window [0.6, 0.601] holds no node of soc_grid 0.41:0.004:0.81");
  ShevData heavy = shared_data();
  heavy.mass_kg = 1e308;
  refused(heavy, o, "the e-machine's electric power at t = ");
}

// Another cycle instead of the data's: its speeds, and the accelerations as
// the data's WLTP file has them (the README: numpy.gradient of the speed),
// so that the WLTP speeds given as a cycle reproduce the file's
// accelerations and the extractor's e-machine power.
TEST(ShevData, SetCycleDrivesTheCycleWithTheDatasAcceleration) {
  const auto wltp = hevdp::testing::read_trajectory(kData / "cycle_wltp3.csv");
  const auto profile = hevdp::testing::read_trajectory(kData / "motor_power_profile.csv");
  Cycle cycle;
  cycle.name = "wltp-as-a-cycle";
  cycle.speed_mps = wltp["speed_m_per_s"];
  ShevData d = shared_data();
  d.cycle_accel_mps2.assign(d.cycle_accel_mps2.size(), 0.0);  // so that set_cycle must make them
  set_cycle(d, cycle);
  EXPECT_EQ(d.cycle_name, "wltp-as-a-cycle");
  EXPECT_EQ(d.cycle_time_s, wltp["time_s"]);
  EXPECT_EQ(d.cycle_speed_mps, wltp["speed_m_per_s"]);
  double worst_accel = 0;
  for (std::size_t k = 0; k < wltp.rows; ++k)
    worst_accel = std::max(worst_accel, std::abs(d.cycle_accel_mps2[k] - wltp["accel_m_per_s2"][k]));
  EXPECT_LT(worst_accel, 1e-14);  // the README: 4e-15
  const std::vector<double> motor_W = motor_power_profile_W(d);
  for (std::size_t k = 0; k < wltp.rows; ++k)
    EXPECT_NEAR(motor_W[k], profile["motor_elec_power_W"][k], 1e-8 * std::max(1.0, std::abs(motor_W[k]))) << k;
  // A cycle at other steps is refused naming the field.
  cycle.dt_s = 2;
  try {
    set_cycle(d, cycle);
    ADD_FAILURE() << "a 2 s cycle was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.fields(), std::vector<std::string>{"cycle"});
  }
}

// The shared folder's tabulations of the function handles and of the
// driveline loop (computed in Python by the data's extractor) against ours.
TEST(ShevPhysics, ResistanceFuelAndMotorPowerMatchTheSharedTabulations) {
  const ShevData& d = shared_data();
  const std::vector<dp_real> p = pack_shev_params(d, ShevOptions{});
  for (const auto& row : read_numeric_csv((kData / "batt_eqres_vs_temp.csv").string(), {"temp_degC", "eqres_ohm"}))
    EXPECT_NEAR(shev_resistance_ohm(p.data(), row[0]), row[1], 1e-15) << row[0];
  for (const auto& row : read_numeric_csv((kData / "gen_fuel_vs_u.csv").string(),
                                          {"u_frac", "gen_elec_power_W", "fuel_rate_g_per_s"})) {
    EXPECT_NEAR(shev_fuel_rate_g_per_s(p.data(), row[0]), row[2], 1e-14) << row[0];
    EXPECT_NEAR(row[0] * p[SHEV_GEN_POWER_MAX_W], row[1], 1e-9) << row[0];
  }
  // The derived file's e-machine power column (the file has more columns than a table reader takes).
  const std::string profile_path = (kData / "motor_power_profile.csv").string();
  std::vector<double> profile;
  read_csv(read_csv_file(profile_path, "power profile CSV"), profile_path, {"time_s", "motor_elec_power_W"},
           CsvHeader::extra_ignored, [&](unsigned line, const std::vector<const char*>& f) {
             profile.push_back(parse_csv_number(f[1], "motor_elec_power_W", profile_path, line));
           });
  const std::vector<double> ours = motor_power_profile_W(d);
  ASSERT_EQ(ours.size(), profile.size());
  double sum_Wh = 0;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    EXPECT_NEAR(ours[k], profile[k], 1e-9 * (1 + std::fabs(profile[k]))) << "t = " << k;
    if (k + 1 < ours.size()) sum_Wh += ours[k] / 3600.0;
  }
  EXPECT_NEAR(sum_Wh / 1000, 1.925, 0.0005);  // the README's sum over stages 0..1799
}

// One transition against the README's equations, written out here.
TEST(ShevPhysics, TransitionFollowsTheReadmesEquations) {
  const ShevData& d = shared_data();
  ShevOptions o;
  o.experiment = Experiment::two_state;
  const std::vector<dp_real> p = pack_shev_params(d, o);
  const double soc = 0.55, T = 3.7, u = 0.3125, motor_W = 18000;
  // Linear interpolation of batt_ocv.csv on the segment that holds soc.
  double ocv = 0;
  for (std::size_t i = 0; i + 1 < d.ocv_soc.size(); ++i)
    if (soc >= d.ocv_soc[i] && soc <= d.ocv_soc[i + 1])
      ocv = d.ocv_V[i] + (soc - d.ocv_soc[i]) * (d.ocv_V[i + 1] - d.ocv_V[i]) / (d.ocv_soc[i + 1] - d.ocv_soc[i]);
  const double R = 0.07877443420743539 * (0.0010 * T * T - 0.0903 * T + 2.4520);
  const double P_b = motor_W - u * 54743.58974358974;
  const double i_b = (ocv - std::sqrt(ocv * ocv - 4 * R * P_b)) / (2 * R);
  const double soc_next = soc - i_b / (3600 * 21.6);
  const double T_next = T + (4.343 * (20 - T) + R * i_b * i_b) / 18483.7464;
  const double fuel = 3.174992087647047 * u * u + 1.6854909995193628 * u + 0.17999602284006988;

  const dp_real x[2] = {soc, T}, uu[1] = {u}, exo[1] = {motor_W};
  dp_real inter[SHEV_N_INTERMEDIATE], sinter[SHEV_N_STATE_INTERMEDIATE], x_next[2];
  shev_prepare_control(p.data(), exo, uu, inter);
  shev_prepare_state(p.data(), x, sinter);
  const dp_real cost = shev_transition(p.data(), exo, inter, sinter, x, uu, x_next);
  EXPECT_NEAR(cost, fuel, 1e-14);
  EXPECT_NEAR(x_next[0], soc_next, 1e-14);
  EXPECT_NEAR(x_next[1], T_next, 1e-12);
  // A battery power past the discriminant's limit is infeasible; with the current limits on, so is 109 A.
  const dp_real hot[1] = {1e6};
  shev_prepare_control(p.data(), hot, uu, inter);
  EXPECT_EQ(shev_transition(p.data(), hot, inter, sinter, x, uu, x_next), INFINITY);
  o.current_limits = true;
  const std::vector<dp_real> limited = pack_shev_params(d, o);
  const double P_109A = (ocv - R * 109) * 109;  // P = (v_oc - R i) i
  const dp_real at_109A[1] = {P_109A};
  const dp_real zero[1] = {0};
  shev_prepare_control(limited.data(), at_109A, zero, inter);
  shev_prepare_state(limited.data(), x, sinter);
  EXPECT_EQ(shev_transition(limited.data(), at_109A, inter, sinter, x, zero, x_next), INFINITY);
  const dp_real at_107A[1] = {(ocv - R * 107) * 107};
  shev_prepare_control(limited.data(), at_107A, zero, inter);
  EXPECT_LT(shev_transition(limited.data(), at_107A, inter, sinter, x, zero, x_next), INFINITY);
}

ShevOptions coarse(Experiment e) {
  ShevOptions o;
  o.experiment = e;
  o.soc_grid = {0.4, 0.01, 0.8};
  o.temperature_grid = {-10, 2.5, 20};
  o.u_grid = {0, 0.1, 1};
  return o;
}

dp::Solution solve_on(const dp::Problem& p, const ShevModel& model, dp::BellmanStage& stage) {
  return dp::solve_backward(p, model, stage, std::size_t(1) << 34);
}

// Reference, cpu and OpenCL (PoCL here) at a coarse grid: every stage's
// cost-to-go and violation and the policy, byte for byte.
void expect_every_backend_same_bits(const ShevOptions& o) {
  const dp::Problem problem = build_shev_problem(shared_data(), o);
  const ShevModel model;
  auto reference_stage = model.make_reference_stage(problem);
  const dp::Solution reference = solve_on(problem, model, *reference_stage);
  auto cpu_stage = model.make_structure_aware_stage(problem);
  EXPECT_TRUE(hevdp::testing::same_solution_bits(reference, solve_on(problem, model, *cpu_stage))) << "cpu";
  for (int lanes : {1, 8}) {
    dp::OpenClOptions options;
    options.lanes = lanes;
    dp::OpenClStage opencl(problem, model, dp::select_opencl_device(-1), options);
    EXPECT_TRUE(hevdp::testing::same_solution_bits(reference, solve_on(problem, model, opencl)))
        << "opencl, " << lanes << " lanes";
  }
}

TEST(ShevBits, BaseOnEveryBackend) { expect_every_backend_same_bits(coarse(Experiment::base)); }
TEST(ShevBits, SmallBatteryWithCurrentLimitsOnEveryBackend) {
  ShevOptions o = coarse(Experiment::small_battery);
  o.current_limits = true;
  expect_every_backend_same_bits(o);
}
TEST(ShevBits, PublishedQuirkOnEveryBackend) {
  ShevOptions o = coarse(Experiment::base);
  o.published_ocv_quirk = true;
  expect_every_backend_same_bits(o);
}
TEST(ShevBits, TwoStateOnEveryBackend) {
  ShevOptions o = coarse(Experiment::two_state);
  o.soc_grid = {0.4, 0.02, 0.8};
  expect_every_backend_same_bits(o);
}

ShevRun solve_cpu(const ShevOptions& o) {
  ShevSettings settings;
  settings.backend.kind = hevdp::dp::Backend::cpu;
  ShevSolver solver(shared_data(), o, settings);
  return solver.solve("test");
}

// The published grids (801 soc x 81 u): the thesis's DynaProg numbers
// (its README: 575.8 g and 580.3 g, final soc 0.6001 and 0.6002) from its own
// evaluation, within 0.1 %; the DP's own final soc in the window.
TEST(ShevPublished, BaseAndSmallBatteryWithinAPermilleOfTheThesis) {
  for (const auto& [experiment, fuel_g] : {std::pair{Experiment::base, 575.8}, std::pair{Experiment::small_battery, 580.3}}) {
    ShevOptions o;
    o.experiment = experiment;
    const ShevRun run = solve_cpu(o);
    const ShevSummary& s = run.summary;
    EXPECT_TRUE(s.feasible);
    EXPECT_NEAR(s.published_evaluation.fuel_g, fuel_g, 0.001 * fuel_g) << experiment_name(experiment);
    EXPECT_GE(s.soc_final, 0.6);
    EXPECT_LE(s.soc_final, 0.601);
    EXPECT_GE(s.published_evaluation.soc_final, 0.6 - 0.001);
    EXPECT_LE(s.published_evaluation.soc_final, 0.601 + 0.001);
    // Invariants of the description: fuel is the sum of the steps', and each
    // step's is the fuel rate at its u (the state does not enter).
    double sum = 0;
    for (const ShevStep& step : run.steps) {
      sum += step.fuel_g;
      EXPECT_EQ(step.fuel_g, (3.174992087647047 * (step.u * step.u) + 1.6854909995193628 * step.u) + 0.17999602284006988);
    }
    EXPECT_EQ(sum, s.fuel_g);
    // The trapezoidal evaluation differs from the sum by half the first and last nodes' rates.
    const double first = run.steps.front().fuel_g;
    EXPECT_NEAR(s.published_evaluation.fuel_g, s.fuel_g - first / 2 + 0.17999602284006988 / 2, 1e-9);
  }
}

// On a soc grid of 0.01 the window [0.6, 0.601] holds one node, and the
// terminal violation interpolated between it and the next node is positive
// anywhere above 0.6: whether the final soc lies in the window is read off
// the window itself (it once said "outside" for 0.600056).
TEST(ShevSummary, FinalSocInWindowIsTheWindowsTestNotTheInterpolatedViolation) {
  ShevOptions o = coarse(Experiment::base);
  o.u_grid = {0, 0.05, 1};
  const ShevSummary s = solve_cpu(o).summary;
  ASSERT_GT(s.soc_final, 0.6);
  ASSERT_LE(s.soc_final, 0.601);
  EXPECT_TRUE(s.soc_final_in_window);
}

// Bounded memory (host/dp_checkpoints.hpp) through the plane stage and the
// line stage: a limit below the full store's runs checkpointed, with the
// full store's trajectory, however the forward pass recomputes (cones of
// what it reaches, whole segments, or the clock's choice). The base
// experiment with the published quirk runs its forward pass on another
// problem than its backward pass (the true open-circuit voltage): the cones
// must hold what that one reads.
TEST(ShevCheckpoints, CheckpointedGivesTheFullStoresTrajectory) {
  ShevOptions two = coarse(Experiment::two_state);
  two.soc_grid = {0.4, 0.005, 0.8};
  ShevOptions quirk = coarse(Experiment::base);
  quirk.published_ocv_quirk = true;
  for (const ShevOptions& o : {two, quirk})
    for (const char* backend : {"cpu", "opencl"}) {
      ShevSettings full_settings;
      full_settings.backend.kind = hevdp::dp::parse_backend(backend);
      ShevSolver full_solver(shared_data(), o, full_settings);
      const dp::MemoryEstimate full_estimate = full_solver.memory_estimate();
      ASSERT_EQ(full_estimate.checkpoint_spacing, 0);
      const ShevRun a = full_solver.solve("full");
      for (auto how : {dp::CheckpointRecompute::automatic, dp::CheckpointRecompute::reachable,
                       dp::CheckpointRecompute::whole_segments}) {
        const std::string what = std::string(backend) + (o.published_ocv_quirk ? ", quirk" : ", two states") +
                                 ", recompute " + std::to_string(static_cast<int>(how));
        ShevSettings bounded = full_settings;
        bounded.memory_limit_bytes = full_estimate.total() - full_estimate.cost_to_go_bytes / 2;
        bounded.checkpoint_recompute = how;
        ShevSolver bounded_solver(shared_data(), o, bounded);
        ASSERT_GT(bounded_solver.memory_estimate().checkpoint_spacing, 0) << what;
        const ShevRun b = bounded_solver.solve("bounded");
        ASSERT_EQ(a.steps.size(), b.steps.size()) << what;
        EXPECT_EQ(std::memcmp(a.steps.data(), b.steps.data(), a.steps.size() * sizeof(ShevStep)), 0) << what;
        EXPECT_EQ(std::memcmp(&a.summary.fuel_g, &b.summary.fuel_g, sizeof(double)), 0) << what;
        EXPECT_EQ(b.summary.checkpoint_spacing, bounded_solver.memory_estimate().checkpoint_spacing) << what;
      }
    }
}

TEST(ShevCli, SolvesAndRefusesTheOtherModelsOptions) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("hevdp_shev_cli_{}", ::getpid());
  fs::create_directories(dir);
  const auto run = hevdp::testing::run_hevdp("", "solve --model shev --experiment base --soc-grid 0.4:0.002:0.8 "
                                                 "--backend cpu -q --out " + (dir / "o").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto summary = nlohmann::json::parse(hevdp::testing::file_text(dir / "o/summary.json"));
  EXPECT_EQ(summary["model"], "shev");
  EXPECT_GT(summary["fuel_g"].get<double>(), 500);
  EXPECT_LT(summary["fuel_g"].get<double>(), 650);
  const auto columns = hevdp::testing::read_trajectory(dir / "o/trajectory.csv");
  EXPECT_EQ(columns["soc"].size(), 1800u);
  EXPECT_EQ(columns["soc_next"].back(), summary["soc_final"].get<double>());
  for (const std::string& bad : {std::string("--alpha-grid 0:0.1:1"), std::string("--vehicle p2-table1-em4hev"),
                                 std::string("--gear-penalty 1")}) {
    const auto refused = hevdp::testing::run_hevdp("", "solve --model shev " + bad + " --out " + (dir / "x").string(), dir);
    EXPECT_EQ(refused.exit_code, 2) << bad << ": " << refused.stderr_text;
    EXPECT_FALSE(fs::exists(dir / "x"));
  }
  // A built-in cycle of the p2 model's instead of the data's: the shared UDDS file's speeds, at its 1369 steps.
  const auto udds = hevdp::testing::run_hevdp("", "solve --model shev --cycle udds --soc-grid 0.4:0.004:0.8 "
                                                  "--backend cpu -q --out " + (dir / "udds").string(), dir);
  ASSERT_EQ(udds.exit_code, 0) << udds.stderr_text;
  const auto udds_summary = nlohmann::json::parse(hevdp::testing::file_text(dir / "udds/summary.json"));
  EXPECT_EQ(udds_summary["cycle"], "udds");
  const auto udds_steps = hevdp::testing::read_trajectory(dir / "udds/trajectory.csv");
  const auto udds_file = hevdp::testing::read_trajectory(fs::path(HEVDP_SHARED_DATA) / "cycles/udds.csv");
  ASSERT_EQ(udds_steps.rows + 1, udds_file.rows);
  for (std::size_t k = 0; k < udds_steps.rows; ++k)
    EXPECT_EQ(udds_steps["speed_m_per_s"][k], udds_file["speed_kmh"][k] / 3.6) << k;
  const auto both = hevdp::testing::run_hevdp("", "solve --model shev --cycle udds --mission artemis --out " +
                                                      (dir / "x").string(), dir);
  EXPECT_EQ(both.exit_code, 2) << both.stderr_text;
  // A cycle the gen-set's shares cannot drive: at most 0.2 of its maximum
  // over Artemis Motorway 150 is less energy than the e-machine draws, even
  // with all of the battery's charge from soc 0.6 down to the grid's 0.4 at
  // its highest open-circuit voltage (an upper bound), so no strategy keeps
  // the soc on the grid: bad input, refused, no folder written. With every
  // share the same cycle solves (the window missed within a soc step, a notice).
  const auto motorway = hevdp::testing::run_hevdp("", "solve --model shev --cycle artemis_motorway_150 --soc-grid "
                                                      "0.4:0.004:0.8 --backend cpu -q --out " + (dir / "mw").string(), dir);
  ASSERT_EQ(motorway.exit_code, 0) << motorway.stderr_text;
  const auto motorway_steps = hevdp::testing::read_trajectory(dir / "mw/trajectory.csv");
  double motor_J = 0;
  for (const double w : motorway_steps["motor_power_W"]) motor_J += w * 1.0;
  const ShevData& d = shared_data();
  const double gen_J = 0.2 * d.gen_power_max_W * static_cast<double>(motorway_steps.rows);
  const double battery_J = (0.6 - 0.4) * d.capacity_Ah * 3600 * *std::max_element(d.ocv_V.begin(), d.ocv_V.end());
  ASSERT_GT(motor_J, gen_J + battery_J);
  const auto weak = hevdp::testing::run_hevdp("", "solve --model shev --cycle artemis_motorway_150 --u-grid 0:0.1:0.2 "
                                                  "--soc-grid 0.4:0.004:0.8 --backend cpu -q --out " +
                                                      (dir / "weak").string(), dir);
  EXPECT_EQ(weak.exit_code, 2) << weak.stderr_text;
  EXPECT_NE(weak.stderr_text.find("no strategy on cycle artemis_motorway_150 keeps the soc within --soc-grid"),
            std::string::npos)
      << weak.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "weak"));
  const auto no_temperature = hevdp::testing::run_hevdp(
      "", "solve --model shev --experiment base --temperature-grid -10:1:20 --out " + (dir / "x").string(), dir);
  EXPECT_EQ(no_temperature.exit_code, 2) << no_temperature.stderr_text;
  EXPECT_NE(no_temperature.stderr_text.find("--temperature-grid"), std::string::npos) << no_temperature.stderr_text;
  const auto p2_with_shev_option =
      hevdp::testing::run_hevdp("", "solve --experiment two-state --out " + (dir / "x").string(), dir);
  EXPECT_EQ(p2_with_shev_option.exit_code, 2) << p2_with_shev_option.stderr_text;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hevdp::shev
