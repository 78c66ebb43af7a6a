// The causal controllers (hevdp controller fit | run): the ECMS argmin
// against a brute force written from the model's equations, the rule fit on
// synthetic steps whose schedule is known, the charge-sustaining and
// battery-window check on every mission of docs/controllers.md, and bad
// rules files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "hand_vehicle.hpp"
#include "model/vehicles/builtin_vehicles.hpp"
#include "model/controllers/controller_rules.hpp"
#include "model/controllers/ecms_calibration.hpp"
#include "model/controllers/ecms_controller.hpp"
#include "model/vehicles/vehicle_io.hpp"
#include "test_support.hpp"

namespace hevdp {
namespace {

using testing::hand_vehicle;

// ---- ECMS: the instantaneous minimum, enumerated by brute force.

// The Hamiltonian of one control written out from docs/model.md and the
// penalties of the paper, independently of p2_stage_choices and
// p2_best_control: the battery current from the quadratic
// R0 i^2 - v_oc i + P = 0 (smaller root), the soc update, the penalties.
struct Oracle {
  double H = INFINITY;
  bool admissible = false;
  double outside = INFINITY;
};

Oracle oracle_hamiltonian(const Vehicle& v, const Penalties& pen, double speed, double accel, double alpha, int gear,
                          double soc, int prev_gear, int prev_on, double s, double engine_value, double amortization_s,
                          const std::vector<dp_real>& params, double lo, double hi) {
  p2_operating_point op;
  p2_operating_point_at(params.data(), speed, accel, alpha, gear, &op);
  Oracle o;
  if (op.infeasible) return o;
  const double voc = 300.0, r0 = 0.1;  // the hand vehicle's constant circuit
  const double P = op.battery_power_W;
  const double disc = voc * voc - 4 * r0 * P;
  if (disc < 0) return o;
  const double i = (voc - std::sqrt(disc)) / (2 * r0);
  if (i > v.battery.current_max_A || i < v.battery.current_min_A) return o;
  const double soc_next = soc - i * 1.0 / (3600.0 * v.battery.capacity_Ah);
  double H = op.fuel_rate_g_s * 1.0 + pen.reserve_g * op.reserve_ratio;
  if (gear != prev_gear) H += pen.gear_g;
  if (op.engine_on && !prev_on) H += pen.start_g / amortization_s;  // the start spread over its on-period
  H += s * (soc - soc_next);
  if (op.engine_on) H += engine_value;
  o.H = H;
  o.outside = std::max(lo - soc_next, soc_next - hi);
  o.admissible = o.outside <= 0;
  return o;
}

TEST(EcmsController, ChoosesTheBruteForceMinimumOfTheHamiltonian) {
  const Vehicle v = hand_vehicle();
  // Pulling away, cruising, braking, standing: every branch of the operating point.
  const Cycle cycle = cycle_from_samples("tiny", {0, 1, 2, 3, 4, 5, 6}, {0, 10, 25, 30, 30, 12, 0});
  P2Options options;
  options.alpha_grid = {0.0, 0.25, 2.0};
  options.soc_grid = {0.4, 0.01, 0.8};
  const dp::Problem problem = build_p2_problem(v, cycle, options);
  int checked = 0;
  for (const Penalties pen : {Penalties{0, 0, 0}, Penalties{0.3, 2.0, 1.5}})
    for (double amortization : {1.0, 4.0})
    for (double mu : {0.0, -1.5})
    for (double s : {0.0, 150.0, 600.0, 5000.0})
      for (double soc : {0.45, 0.6, 0.79995})
        for (int prev_gear = 0; prev_gear < 2; ++prev_gear)
          for (int prev_on = 0; prev_on < 2; ++prev_on)
            for (int k = 0; k < problem.n_stages; ++k) {
              dp::Problem pk = problem;
              set_p2_penalties(pk.params, pen);
              const dp_real x[3] = {soc, (dp_real)prev_gear, (dp_real)prev_on};
              P2StageChoices choices;
              p2_stage_choices(pk, pk.controls.flat_values(), k, x, 0.4, 0.8, choices);
              P2ControllerInput in;
              in.speed_mps = pk.exo_at(k)[P2_EXO_SPEED_MPS];
              in.soc = soc;
              in.previous_gear = prev_gear;
              in.previous_engine_on = prev_on;
              const EcmsSettings e{s, 0, 0.6, 0, 0, 0.4, 0.8, {mu, 2 * mu}, pen.start_g, amortization};
              const int chosen = ecms_choose(e, in, choices);
              // Brute force over alpha x gear, admissible first, lowest index on ties.
              int best = -1;
              Oracle best_o;
              int u = 0;
              for (double alpha : options.alpha_grid.values())
                for (int gear = 0; gear < 2; ++gear, ++u) {
                  const Oracle o = oracle_hamiltonian(v, pen, in.speed_mps, pk.exo_at(k)[P2_EXO_ACCEL_MPS2], alpha,
                                                      gear, soc, prev_gear, prev_on, s, prev_on ? 2 * mu : mu,
                                                      amortization, pk.params, 0.4, 0.8);
                  if (!std::isfinite(o.H)) continue;
                  const bool better = best < 0 || (o.admissible != best_o.admissible ? o.admissible
                                                   : !o.admissible && o.outside != best_o.outside
                                                       ? o.outside < best_o.outside
                                                       : o.H < best_o.H - 1e-12);
                  if (better) {
                    best = u;
                    best_o = o;
                  }
                }
              ASSERT_EQ(chosen, best) << "stage " << k << " s " << s << " soc " << soc << " prev gear " << prev_gear
                                      << " prev on " << prev_on << " penalties " << pen.gear_g << " amortized over "
                                      << amortization;
              ++checked;
            }
  EXPECT_EQ(checked, 2 * 2 * 2 * 4 * 3 * 2 * 2 * 6);
}

TEST(EcmsController, FactorFeedbackAndGuard) {
  EcmsSettings e{300, 1000, 0.6, 0, 0.05, 0.4, 0.8};
  EXPECT_DOUBLE_EQ(ecms_factor(e, 0.6, 0), 300);
  EXPECT_DOUBLE_EQ(ecms_factor(e, 0.55, 0), 350);
  // 0.02 into the low guard: +4 s0 x 0.02/0.05 on top of the feedback.
  EXPECT_NEAR(ecms_factor(e, 0.43, 0), 300 + 170 + 4 * 300 * 0.4, 1e-9);
  e.kinetic_soc_per_mps2 = 1e-4;  // the target drops by 0.04 at 20 m/s
  EXPECT_NEAR(ecms_factor(e, 0.6, 20), 300 - 40, 1e-9);
}

// The start amortization's candidates are 1 s and eighths of the DP's median
// engine-on run; the one chosen is the candidate whose constant-factor ECMS
// costs least (fuel + penalties, the soc left priced at s0) over the missions,
// each cost what a run of that ECMS on its own gives.
TEST(EcmsCalibration, StartAmortizationIsTheCheapestCandidate) {
  const Vehicle v = hand_vehicle();
  const Cycle a = cycle_from_samples("a", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, {0, 8, 16, 20, 20, 10, 0, 10, 20, 12, 0});
  const Cycle b = cycle_from_samples("b", {0, 1, 2, 3, 4, 5, 6}, {0, 15, 30, 30, 30, 12, 0});
  P2Options options;
  options.alpha_grid = {0.0, 0.5, 2.0};
  options.soc_grid = {0.4, 0.01, 0.8};
  StrategyRules r;
  r.ecms = EcmsSettings{300, 0, 0.6, 0, 0, 0.4, 0.8, {0, -1}};
  r.dp_engine_on_run_median_s = 8;
  // Without a start penalty nothing is tried: the full price in one second.
  StartAmortizationResult none = calibrate_start_amortization(r, v, {a, b}, options);
  EXPECT_EQ(none.start_amortization_s, 1);
  EXPECT_TRUE(none.candidates_s.empty());
  r.penalties = Penalties{0, 2.0, 0};
  const StartAmortizationResult res = calibrate_start_amortization(r, v, {a, b}, options);
  ASSERT_EQ(res.candidates_s, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));
  ASSERT_EQ(res.costs_g.size(), 8u);
  options.penalties = r.penalties;
  double least = INFINITY, chosen = 0;
  for (size_t i = 0; i < res.candidates_s.size(); ++i) {
    EcmsSettings e = r.ecms;
    e.start_penalty_g = 2.0;
    e.start_amortization_s = res.candidates_s[i];
    double cost = 0;
    for (const Cycle& m : {a, b}) {
      const P2Summary s = simulate_p2_controller(v, m, options, ecms_controller(e), {"t", "", ""}).summary;
      cost += s.total_cost_g - 300 * (s.soc_final - s.soc_initial);
    }
    EXPECT_NEAR(res.costs_g[i], cost, 1e-9) << res.candidates_s[i];
    if (cost < least) {
      least = cost;
      chosen = res.candidates_s[i];
    }
  }
  EXPECT_EQ(res.start_amortization_s, chosen);
  EXPECT_EQ(r.ecms.start_amortization_s, chosen);
  EXPECT_EQ(r.ecms.start_penalty_g, 2.0);
}

// ---- The rule fit on steps whose schedule is known.

TEST(RuleFit, RecoversAKnownScheduleThresholdAndSplit) {
  std::vector<RuleSample> samples;
  for (double v = 2.5; v < 90; v += 5)  // bin centres of the 5 km/h gear bins
    for (double P = 0.5; P < 20; P += 1.0)
      for (double soc : {0.52, 0.68}) {
        RuleSample s;
        s.speed_kmh = v;
        s.power_kW = P;
        s.soc = soc;
        s.gear = v < 30 ? 1 : v < 60 ? 2 : 3;
        s.engine_on = P > 10;
        s.alpha = s.engine_on ? (soc < 0.6 ? 1.2 : 0.8) : 0;
        samples.push_back(s);
      }
  FitSettings fs;
  const StrategyRules r = fit_strategy_rules(samples, {{-300, 50}, {-310, 60}, {-320, 70}}, 3, fs);
  for (double v = 2.5; v < 90; v += 5)
    for (double P = 0.5; P < 20; P += 1.0) EXPECT_EQ(r.gear.at(v, P), v < 30 ? 1 : v < 60 ? 2 : 3) << v << " " << P;
  // Bins never seen take their nearest neighbour's gear: 150 km/h the top one, braking the one above it.
  EXPECT_EQ(r.gear.at(150, 5), 3);
  EXPECT_EQ(r.gear.at(10, -20), 1);
  // On iff P > 10: the best threshold is the highest off point, 9.5 kW, in every populated cell.
  for (double v = 5; v < 90; v += 10)
    for (double soc : {0.52, 0.68}) EXPECT_EQ(r.engine_threshold.at(v, soc), 9.5) << v << " " << soc;
  EXPECT_EQ(r.split.at(15, 0.52), 1.2);
  EXPECT_EQ(r.split.at(15, 0.68), 0.8);
  // s0: the median of minus the costate; dp curvature: the median curvature.
  EXPECT_EQ(r.ecms.s0_g_per_soc, 310);
  EXPECT_EQ(r.dp_curvature_g, 60);
  // Per speed, the ten powers above 10 kW at both socs follow one another: engine-on runs of 20 steps.
  EXPECT_EQ(r.dp_engine_on_run_median_s, 20);
}

TEST(RuleFit, MedianEngineOnRun) {
  // Runs of 3, 1, 9 and 5 steps (and a trailing one of 5): the median of 1, 3, 5, 5, 9 is 5.
  std::vector<RuleSample> samples;
  for (int run : {3, 1, 9, 5, 5}) {
    for (int k = 0; k < run; ++k) samples.push_back(RuleSample{10, 0, 5, 0.6, 1, 1, 1});
    samples.push_back(RuleSample{10, 0, 5, 0.6, 0, 1, 0});
    samples.push_back(RuleSample{10, 0, 5, 0.6, 0, 1, 0});
  }
  samples.pop_back();
  samples.pop_back();  // ends on a run
  EXPECT_EQ(fit_strategy_rules(samples, {}, 3, FitSettings{}).dp_engine_on_run_median_s, 5);
  // Never on: 0.
  EXPECT_EQ(fit_strategy_rules({RuleSample{}}, {}, 3, FitSettings{}).dp_engine_on_run_median_s, 0);
}

// The rules' low-soc guard: below soc_lo + guard the engine runs whenever the
// car pulls; once it runs it keeps running up to half the guard's width above
// that, where the fitted threshold (here: never on) takes over again.
TEST(RuleController, LowSocGuardHasHysteresis) {
  StrategyRules r;
  for (BinTable* t : {&r.gear, &r.engine_threshold, &r.split}) {
    t->x.edges = {0, 200};
    t->y.edges = {-100, 100};
    t->resize();
  }
  r.gear.value = {1};
  r.engine_threshold.value = {1e3};  // kW: the rule alone never starts the engine
  r.split.value = {1};
  r.ecms.guard_soc = 0.05;
  const P2Controller rule = rule_controller(r, 0.4);
  P2StageChoices c;
  c.n_controls = 2;
  c.n_gears = 1;
  c.alpha = {0, 1.5};
  c.gear = {0, 0};
  c.line_cost = {1, 2};
  c.soc_next = {0.5, 0.5};
  c.memory_g = {0, 0};
  c.engine_on = {0, 1};
  c.outside = {-0.1, -0.1};
  const auto engine = [&](double soc, int previous_on) {
    P2ControllerInput in;
    in.speed_mps = 10;
    in.wheel_power_W = 5000;
    in.soc = soc;
    in.previous_engine_on = previous_on;
    return c.engine_on[rule(in, c)];
  };
  EXPECT_EQ(engine(0.44, 0), 1);   // in the guard
  EXPECT_EQ(engine(0.44, 1), 1);
  EXPECT_EQ(engine(0.46, 0), 0);   // above it, stopped: the rule
  EXPECT_EQ(engine(0.46, 1), 1);   // above it, running: kept on up to 0.475
  EXPECT_EQ(engine(0.474, 1), 1);
  EXPECT_EQ(engine(0.476, 1), 0);  // beyond the hysteresis: the rule
}

TEST(RuleFit, MedianIgnoresUndefinedSamples) {
  const double nan = std::nan("");
  EXPECT_EQ(median_of_finite({3, nan, 1, 2}), 2);
  EXPECT_EQ(median_of_finite({4, 1, nan, 2, 3}), 2.5);
  EXPECT_TRUE(std::isnan(median_of_finite({nan})));
}

// ---- The whole chain through the program: DP study on Artemis, fit, runs.

class ControllerProgram : public ::testing::Test {
 protected:
  // fixture: the Artemis study (dp/) and the rules fitted on it (rules/),
  // read only; ctest makes them once for every test of this program
  // (tests/CMakeLists.txt, controller_fixture), a run by hand here. dir: this
  // process's own scratch.
  static std::filesystem::path fixture;
  static std::filesystem::path dir;
  static void SetUpTestSuite() {
    dir = std::filesystem::temp_directory_path() / ("hevdp_controller_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    if (const char* made = std::getenv("HEVDP_CONTROLLER_FIXTURE")) {
      fixture = made;
      ASSERT_TRUE(std::filesystem::exists(fixture / "rules" / "rules.json"))
          << fixture << ": no rules.json (the ctest fixture controller_fixture failed?)";
      return;
    }
    fixture = dir / "fixture";
    ASSERT_EQ(run("study --backend cpu -q --mission artemis --out " + (fixture / "dp").string()), 0);
    ASSERT_EQ(run("controller fit -q --from " + (fixture / "dp").string() + " --out " + (fixture / "rules").string()),
              0);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }
  static int run(const std::string& args) {
    return testing::run_hevdp("", args, dir).exit_code;
  }
  static std::string rules() { return (fixture / "rules" / "rules.json").string(); }
};
std::filesystem::path ControllerProgram::fixture;
std::filesystem::path ControllerProgram::dir;

TEST_F(ControllerProgram, EveryStrategyStaysInTheBatteryWindowAndEndsInItsBandOnEveryMission) {
  const Vehicle v = builtin_vehicle("p2-table1-em4hev");
  // The bands (docs/controllers.md). A-ECMS: the calibration demands 0.01 on
  // the training mission (and on each of its phases), so 0.01 there; on the
  // unseen missions 0.02 (measured: 14 of 16 runs within 0.01, the worst
  // 0.017 on NEDC under the gear penalty, whose final stop from 120 km/h
  // returns less than the target's kinetic allowance expects, and 0.012 on
  // UDDS under the start penalty). Constant-factor ECMS and the rules have no
  // soc feedback, so only the battery window binds them (their fuel is
  // corrected for the soc difference): 0.15 and 0.18, over the worst
  // measured, 0.144 (ECMS, UDDS, start penalty) and 0.175 (rules, UDDS,
  // fuel-optimal).
  const auto band_of = [](const std::string& kind, const std::string& mission) {
    if (kind == "a-ecms") return mission == "artemis" ? 0.01 : 0.02;
    return kind == "ecms" ? 0.15 : 0.18;
  };
  const std::vector<std::string> kinds = {"rules", "ecms", "a-ecms"};
  std::map<std::string, double> starts_per_min;  // by mission, kind and strategy
  int runs = 0;
  for (const std::string mission : {"artemis", "udds", "nedc", "artemis_motorway_150"})
    for (const std::string strategy :
         {"fuel_optimal", "gear_shift_penalty", "engine_start_penalty", "torque_reserve_penalty"})
      for (const std::string& kind : kinds) {
        const double tolerance = band_of(kind, mission);
        const std::filesystem::path out = dir / mission / kind / strategy;
        ASSERT_EQ(run("controller run -q --rules " + rules() + " --kind " + kind + " --strategy " + strategy +
                      " --mission " + mission + " --out " + out.string()),
                  0)
            << mission << " " << kind << " " << strategy;
        const nlohmann::json s = nlohmann::json::parse(testing::file_text(out / "summary.json"));
        const std::string what = mission + " " + kind + " " + strategy;
        EXPECT_TRUE(s.at("feasible").get<bool>()) << what;
        EXPECT_LE(std::abs(s.at("soc_final").get<double>() - 0.6), tolerance) << what;
        EXPECT_EQ(s.at("soc_outside_grid").get<double>(), 0) << what;
        starts_per_min[mission + " " + kind + " " + strategy] = s.at("engine_starts_per_min").get<double>();
        const testing::Columns trajectory = testing::read_trajectory(out / "trajectory.csv");
        const std::vector<double>& soc = trajectory["soc"];
        const std::vector<double>& current = trajectory["battery_current_A"];
        ASSERT_EQ(soc.size(), static_cast<size_t>(s.at("duration_s").get<double>()));
        for (size_t k = 0; k < soc.size(); ++k) {
          ASSERT_GE(soc[k], 0.4) << what << " step " << k;
          ASSERT_LE(soc[k], 0.8) << what << " step " << k;
          ASSERT_LE(current[k], v.battery.current_max_A) << what << " step " << k;
          ASSERT_GE(current[k], v.battery.current_min_A) << what << " step " << k;
        }
        ++runs;
      }
  EXPECT_EQ(runs, 48);
  // The start penalty carries over, as in the DP (0.67 against 4.5 starts a
  // minute on Artemis): every kind starts less often under it than
  // fuel-optimal on every mission.
  for (const std::string mission : {"artemis", "udds", "nedc", "artemis_motorway_150"})
    for (const std::string& kind : kinds)
      EXPECT_LT(starts_per_min.at(mission + " " + kind + " engine_start_penalty"),
                starts_per_min.at(mission + " " + kind + " fuel_optimal"))
          << mission << " " << kind;
}

TEST_F(ControllerProgram, StudyWritesTheCostateOfEveryStrategy) {
  for (const std::string strategy :
       {"fuel_optimal", "gear_shift_penalty", "engine_start_penalty", "torque_reserve_penalty"}) {
    const std::string text = testing::file_text(fixture / "dp" / ("costate_" + strategy + ".csv"));
    EXPECT_EQ(text.substr(0, text.find('\n')), "time_s,soc,costate_g_per_soc,curvature_g_per_soc2,engine_on_value_g");
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3143 + 1) << strategy;
  }
  const nlohmann::json r = nlohmann::json::parse(testing::file_text(rules()));
  // The fuel-optimal costate of the default vehicle lies where the study's
  // fuel and battery say: 2 to 3.5 g of fuel per g-equivalent of battery energy.
  const double s0 = r.at("strategies").at(0).at("ecms").at("s0_dimensionless").get<double>();
  EXPECT_GT(s0, 2.0);
  EXPECT_LT(s0, 3.5);
}

// A rules file with `edit` applied must be refused (exit 2) naming `field`.
class BadRules : public ControllerProgram {
 protected:
  void refused(const std::function<void(nlohmann::ordered_json&)>& edit, const std::string& expected,
               const std::string& extra = "") {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(testing::file_text(rules()));
    edit(j);
    const std::filesystem::path bad = dir / "bad_rules.json";
    std::ofstream(bad) << j.dump(1);
    const std::filesystem::path out = dir / "bad_out";
    const testing::ProgramRun r = testing::run_hevdp(
        "", "controller run -q --rules " + bad.string() + " --mission udds " + extra + " --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(expected), std::string::npos) << r.stderr_text;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
};

TEST_F(BadRules, MalformedFieldsAreNamed) {
  refused([](auto& j) { j["strategies"][0]["gear_schedule"].erase("hysteresis_kmh"); },
          "field 'strategies[0].gear_schedule.hysteresis_kmh': missing");
  refused([](auto& j) { j["strategies"][0]["gear_schedule"]["value"][3][4] = 6; },
          "field 'strategies[0].gear_schedule.value[3][4]': 6 is outside [1, 5]");
  refused([](auto& j) { j["strategies"][1]["split"]["value"][0] = {1, 2}; },
          "field 'strategies[1].split.value[0]': expected");
  refused([](auto& j) { j["strategies"][0]["ecms"]["s0_g_per_soc"] = "330"; },
          "field 'strategies[0].ecms.s0_g_per_soc': expected a number, got string");
  refused([](auto& j) { j["strategies"][0]["engine_on"]["x"]["edges"][2] = 0; },
          "field 'strategies[0].engine_on.x.edges[2]': edges must increase");
  refused([](auto& j) { j["format"] = "something else"; }, "field 'format'");
  refused([](auto& j) { j["format_version"] = 2; }, "field 'format_version': this hevdp reads version 1");
  refused([](auto& j) { j["strategies"][2]["ecms"].erase("start_amortization_s"); },
          "field 'strategies[2].ecms.start_amortization_s': missing");
  refused([](auto& j) { j["strategies"][2]["ecms"]["start_amortization_s"] = 0.5; },
          "field 'strategies[2].ecms.start_amortization_s': must be >= 1");
  refused([](auto& j) { j["strategies"][1]["ecms"]["dp_engine_on_run_median_s"] = -3; },
          "field 'strategies[1].ecms.dp_engine_on_run_median_s': must be >= 0");
  refused([](auto&) {}, "no strategy 'nonesuch'", "--strategy nonesuch");
}

TEST_F(BadRules, NotJsonIsRefused) {
  const std::filesystem::path bad = dir / "not_json.json";
  std::ofstream(bad) << "{\"format\": ";
  const testing::ProgramRun r =
      testing::run_hevdp("", "controller run -q --rules " + bad.string() + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("not_json.json: not valid JSON"), std::string::npos) << r.stderr_text;
}

TEST_F(BadRules, AnotherVehicleIsRefused) {
  refused([](auto&) {}, "field 'vehicle.hash': the rules were fitted for vehicle p2-table1-em4hev",
          "--vehicle p2-table1-parametric");
}

TEST_F(BadRules, FitFromAStudyWithMalformedPhasesIsRefused) {
  // The calibration runs each phase of the training mission: a study.json
  // whose phases are not phases of its trajectories is refused, naming them.
  const std::filesystem::path bad = dir / "dp_bad_phases";
  std::filesystem::remove_all(bad);
  std::filesystem::copy(fixture / "dp", bad, std::filesystem::copy_options::recursive);
  nlohmann::ordered_json study = nlohmann::ordered_json::parse(testing::file_text(bad / "study.json"));
  study["mission"]["phases"][1]["end_s"] = 99999;
  std::ofstream(bad / "study.json") << study.dump(1);
  testing::ProgramRun r = testing::run_hevdp(
      "", "controller fit -q --from " + bad.string() + " --out " + (dir / "o3").string(), dir);
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("field 'mission.phases[1]'"), std::string::npos) << r.stderr_text;
  study["mission"]["phases"][0]["start_s"] = "0";
  std::ofstream(bad / "study.json") << study.dump(1);
  r = testing::run_hevdp("", "controller fit -q --from " + bad.string() + " --out " + (dir / "o3").string(), dir);
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("field 'mission.phases[0].start_s': expected a number"), std::string::npos)
      << r.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(dir / "o3"));
}

TEST_F(ControllerProgram, FitCalibratesOnTheTrainingMissionAndItsPhases) {
  const nlohmann::json r = nlohmann::json::parse(testing::file_text(rules()));
  for (const nlohmann::json& s : r.at("strategies")) {
    const nlohmann::json& e = s.at("ecms");
    const std::string name = s.at("name").get<std::string>();
    // Artemis: urban, rural road and motorway 130, each calibrated on besides the whole.
    EXPECT_EQ(e.at("calibration").at("missions").get<int>(), 1) << name;
    EXPECT_EQ(e.at("calibration").at("phases").get<int>(), 3) << name;
    EXPECT_TRUE(e.at("calibration").at("within_band").get<bool>()) << name;
    EXPECT_LE(e.at("calibration").at("worst_soc_error").get<double>(), 0.01) << name;
    // Only the start penalty has a start to amortize; its candidates are 1 s
    // and eighths of the DP's median engine-on run.
    const nlohmann::json& a = e.at("calibration").at("start_amortization");
    if (s.at("penalties").at("start").get<double>() > 0) {
      const double run = e.at("dp_engine_on_run_median_s").get<double>();
      ASSERT_EQ(a.at("candidates_s").size(), 9u) << name;
      EXPECT_EQ(a.at("candidates_s")[0].get<double>(), 1);
      EXPECT_EQ(a.at("candidates_s")[8].get<double>(), run);
      EXPECT_GE(e.at("start_amortization_s").get<double>(), 1);
      EXPECT_LE(e.at("start_amortization_s").get<double>(), run);
    } else {
      EXPECT_EQ(e.at("start_amortization_s").get<double>(), 1) << name;
      EXPECT_TRUE(a.at("candidates_s").empty()) << name;
    }
  }
}

TEST_F(BadRules, FitFromAFolderWithoutResultsIsRefused) {
  std::filesystem::create_directories(dir / "empty");
  const testing::ProgramRun r = testing::run_hevdp(
      "", "controller fit -q --from " + (dir / "empty").string() + " --out " + (dir / "o2").string(), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.stderr_text.find("vehicle.json"), std::string::npos) << r.stderr_text;
}

}  // namespace
}  // namespace hevdp
