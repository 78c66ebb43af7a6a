// The hevdp program as a user runs it: outputs on success, exit code 2 with
// a message naming the file, line or field on bad input, and no partial
// output folder on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

class Cli : public hevdp::testing::ScratchDirTest {
 protected:
  Cli() : ScratchDirTest("hevdp_cli") {}

  hevdp::testing::ProgramRun hevdp(const std::string& args) { return hevdp::testing::run_hevdp("", args, dir); }
  std::string write(const std::string& name, const std::string& content) {
    const fs::path p = dir / name;
    std::ofstream(p) << content;
    return p.string();
  }
  // A short cycle: accelerate, cruise, brake.
  std::string good_cycle() {
    std::string csv = "time_s,speed_kmh\n";
    const double v[] = {0, 5, 12, 20, 28, 35, 40, 40, 40, 38, 30, 20, 10, 3, 0, 0};
    for (int t = 0; t < 16; ++t) csv += std::to_string(t) + "," + std::to_string(v[t]) + "\n";
    return write("good.csv", csv);
  }
  // The same three times over: enough starts and shifts that every penalty
  // has a target the fuel-optimal run misses.
  std::string repeated_cycle() {
    std::string csv = "time_s,speed_kmh\n";
    const double v[] = {0, 5, 12, 20, 28, 35, 40, 40, 40, 38, 30, 20, 10, 3, 0};
    for (int t = 0; t < 46; ++t) csv += std::to_string(t) + "," + std::to_string(t < 45 ? v[t % 15] : 0.0) + "\n";
    return write("repeated.csv", csv);
  }
  static nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }
  static constexpr const char* kFast = " --soc-grid 0.5:0.002:0.7 --alpha-grid 0:0.25:2 -q ";
  // On good_cycle() with kFast, this vehicle's mean torque reserve can rise
  // 0.01 above the fuel-optimal run's (the EM4HEV one's does not rise at all
  // there); the tuning tests tune on it, on repeated_cycle(), as they did when
  // it was the default vehicle.
  static constexpr const char* kReserveCanRise = " --vehicle p2-table1-parametric ";
  nlohmann::json default_vehicle_json() {
    const hevdp::testing::ProgramRun r = hevdp("vehicle export --out " + (dir / "veh").string());
    EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
    return read_json(dir / "veh" / "vehicle.json");
  }
  void expect_bad(const std::string& args, const std::string& must_mention) {
    const fs::path out = dir / "out_bad";
    const hevdp::testing::ProgramRun r = hevdp(args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(must_mention), std::string::npos) << "stderr: " << r.stderr_text;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << "a failed run left output behind";
  }
};

TEST_F(Cli, SolveWritesSummaryAndTrajectory) {
  const fs::path out = dir / "out";
  const hevdp::testing::ProgramRun r = hevdp("solve --cycle " + good_cycle() + kFast + "--gear-penalty 1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json s = read_json(out / "summary.json");
  for (const char* key : {"name", "penalties", "fuel_g", "fuel_l_per_100km", "distance_km", "duration_s", "soc_initial",
                          "soc_final", "gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean",
                          "mode_shares", "grid", "solve_seconds", "backend", "device", "precision"})
    EXPECT_TRUE(s.contains(key)) << key;
  for (const char* key : {"pure_electric", "pure_thermal", "power_split", "battery_charging"})
    EXPECT_TRUE(s["mode_shares"].contains(key)) << key;
  for (const char* key : {"gear", "start", "reserve"}) EXPECT_TRUE(s["penalties"].contains(key)) << key;
  EXPECT_EQ(s["penalties"]["gear"], 1.0);
  EXPECT_EQ(s["duration_s"], 15.0);
  EXPECT_GE(s["soc_final"].get<double>(), 0.6);
  std::ifstream traj(out / "trajectory.csv");
  std::string line;
  int rows = 0;
  while (std::getline(traj, line)) ++rows;
  EXPECT_EQ(rows, 16);  // header + 15 steps
}

// Before the level-set method, infeasible grid edges crept inward through
// the interpolation (docs/dp_engine.md): Artemis Urban had no feasible
// strategy at soc steps of 0.002 or coarser. Now coarse grids solve and end
// in the final window.
TEST_F(Cli, CoarseGridsSolveArtemisUrbanInsideTheFinalWindow) {
  const std::string cycle = std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv";
  for (const char* grid : {"0.4:0.01:0.8", "0.5:0.002:0.7"}) {
    const fs::path out = dir / "out";
    const hevdp::testing::ProgramRun r =
        hevdp("solve --cycle " + cycle + " --soc-grid " + grid + " --alpha-grid 0:0.1:2 -q --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << grid << "\n" << r.stderr_text;
    const nlohmann::json s = read_json(out / "summary.json");
    EXPECT_TRUE(s["soc_final_in_window"].get<bool>()) << grid;
    EXPECT_GE(s["soc_final"].get<double>(), 0.6 - 1e-9) << grid;
    fs::remove_all(out);
  }
}

// A window no strategy can reach (from 0.41 to at least 0.79 in 15 s) is bad
// input, and the message says which constraint and what came closest.
TEST_F(Cli, AnUnreachableFinalWindowIsBadInputThatSaysWhy) {
  const fs::path out = dir / "out";
  const hevdp::testing::ProgramRun r =
      hevdp("solve --cycle " + good_cycle() +
            " --soc-grid 0.4:0.01:0.8 --alpha-grid 0:0.25:2 -q --soc-init 0.41 --soc-final-min 0.79 --out " +
            out.string());
  EXPECT_EQ(r.exit_code, 2) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("final soc window [0.79, 0.8]"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("comes closest ends at soc"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("finer"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, StudyWritesFourStrategiesAndTables) {
  const fs::path out = dir / "study";
  const hevdp::testing::ProgramRun r = hevdp("study --cycle " + good_cycle() + kFast + "--out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json s = read_json(out / "study.json");
  ASSERT_EQ(s["strategies"].size(), 4u);
  const char* names[] = {"fuel_optimal", "gear_shift_penalty", "engine_start_penalty", "torque_reserve_penalty"};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s["strategies"][i]["name"], names[i]);
  EXPECT_EQ(s["vehicle"], "p2-table1-em4hev");
  EXPECT_NE(s["factors_from"].get<std::string>().find("stored for p2-table1-em4hev"), std::string::npos);
  const nlohmann::json stored =
      read_json(fs::path(HEVDP_SOURCE_DIR) / "model" / "vehicles" / "study_factors.json")["vehicles"]["p2-table1-em4hev"];
  EXPECT_EQ(s["strategies"][1]["penalties"]["gear"], stored["gear"]);
  EXPECT_EQ(s["strategies"][2]["penalties"]["start"], stored["start"]);
  EXPECT_EQ(s["strategies"][3]["penalties"]["reserve"], stored["reserve"]);
  EXPECT_TRUE(fs::exists(out / "table_performance.md"));
  EXPECT_TRUE(fs::exists(out / "table_mode_shares.csv"));
}

TEST_F(Cli, SweepAndTuneWriteTheirFiles) {
  const fs::path sweep = dir / "sweep";
  ASSERT_EQ(hevdp("sweep --cycle " + good_cycle() + kFast + "--gear-penalty 0,1 --start-penalty 0,2 --out " +
                  sweep.string())
                .exit_code,
            0);
  const nlohmann::json s = read_json(sweep / "sweep.json");
  EXPECT_EQ(s["points"].size(), 4u);
  EXPECT_TRUE(s["pareto"].contains("engine_starts_per_min"));
  const fs::path tune = dir / "tune";
  const auto r = hevdp("tune --cycle " + good_cycle() + kFast + "--target 'engine_starts_per_min<5' --out " +
                       tune.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json t = read_json(tune / "tune.json");
  for (const char* key : {"penalties", "summary", "fuel_increase", "solves"}) EXPECT_TRUE(t.contains(key)) << key;
  EXPECT_LT(t["summary"]["engine_starts_per_min"].get<double>(), 5.0);
  expect_bad("tune --cycle " + good_cycle() + kFast + "--target 'fuel_g<1'", "--target");
}

// The file's text without its timing lines: everything else must match to the byte.
std::string without_timings(const fs::path& path) {
  std::ifstream in(path);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("solve_seconds") == std::string::npos) out += line + "\n";
  return out;
}

using hevdp::testing::file_text;

TEST_F(Cli, StudyTunesStrategiesBToDToTheirTargets) {
  const fs::path out = dir / "study";
  const auto r = hevdp("study --tune-penalties --cycle " + repeated_cycle() + kFast + kReserveCanRise +
                       "--target-b 'gear_shifts_per_min<5' --target-c 'engine_starts_per_min<3' "
                       "--target-d 'torque_reserve_mean>=fuel_optimal+0.01' --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json s = read_json(out / "study.json");
  ASSERT_EQ(s["strategies"].size(), 4u);
  const char* metric[] = {"gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean"};
  const char* factor[] = {"gear", "start", "reserve"};
  const double reserve_a = s["strategies"][0]["torque_reserve_mean"].get<double>();
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& strategy = s["strategies"][i + 1];
    const nlohmann::json& tuning = s["tuning"][strategy["name"].get<std::string>()];
    // The strategy runs at the factor its tuning found, and meets the target there.
    EXPECT_EQ(strategy["penalties"], tuning["penalties"]);
    EXPECT_EQ(strategy[metric[i]], tuning["summary"][metric[i]]);
    EXPECT_GT(strategy["penalties"][factor[i]].get<double>(), 0.0) << "the fuel-optimal run met " << metric[i];
  }
  EXPECT_LT(s["strategies"][1]["gear_shifts_per_min"].get<double>(), 5);
  EXPECT_GE(s["strategies"][3]["torque_reserve_mean"].get<double>(), reserve_a + 0.01);
  EXPECT_EQ(s["tuning"]["torque_reserve_penalty"]["resolved_targets"][0]["value"].get<double>(), reserve_a + 0.01);
  expect_bad("study --tune-penalties --cycle " + good_cycle() + kFast + "--target-b 'fuel_g<1'", "--target");
}

// The paper's Tables 2 and 3 as published (tests/data/paper_tables.csv,
// transcribed from the paper): study.json carries them, and the report,
// on a mission that is not the paper's, shows Table 2 apart, in its own
// section, cell for cell as the paper prints it.
void expect_paper_tables_as_published(const nlohmann::json& paper, const std::string& report_md) {
  std::ifstream in(std::string(HEVDP_SOURCE_DIR) + "/tests/data/paper_tables.csv");
  std::string line;
  std::getline(in, line);  // header
  const std::string heading = "## The paper's results, on another mission";
  const size_t apart = report_md.find(heading);
  ASSERT_NE(apart, std::string::npos) << "no section for the paper's results";
  const std::string section = report_md.substr(apart);
  size_t i = 0;
  for (; std::getline(in, line); ++i) {
    std::vector<std::string> cell;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 9u) << line;
    ASSERT_LT(i, paper.size());
    const nlohmann::json& p = paper[i];
    EXPECT_EQ(p["name"], cell[0]);
    auto number = [](const std::string& text) { return std::stod(text); };
    if (cell[1].find("l/100km") != std::string::npos)
      EXPECT_NEAR(p["fuel_l_per_100km"].get<double>(), number(cell[1]), 1e-12) << cell[0];
    else
      EXPECT_NEAR(p["fuel_increase"].get<double>(), number(cell[1]) / 100, 1e-12) << cell[0];
    EXPECT_NEAR(p["gear_shifts_per_min"].get<double>(), number(cell[2]), 1e-12) << cell[0];
    EXPECT_NEAR(p["engine_starts_per_min"].get<double>(), number(cell[3]), 1e-12) << cell[0];
    EXPECT_NEAR(p["torque_reserve_mean"].get<double>(), number(cell[4]) / 100, 1e-12) << cell[0];
    const char* shares[] = {"pure_electric", "pure_thermal", "power_split", "battery_charging"};
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(p["mode_shares"][shares[k]].get<double>(), number(cell[5 + k]) / 100, 1e-12) << cell[0];
    const std::string table2_row = fmt::format("| {} | {} | {} | {} | {} |", p["label"].get<std::string>(), cell[1],
                                               cell[2], cell[3], cell[4]);
    EXPECT_NE(section.find(table2_row), std::string::npos) << table2_row << " not in\n" << section;
  }
  EXPECT_EQ(i, 4u);
  EXPECT_EQ(paper.size(), 4u);
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == "\x89PNG\r\n\x1a\n";
}

TEST_F(Cli, PlotAndReportFromRealResults) {
  const std::string mission = "--cycle " + good_cycle() + kFast;
  ASSERT_EQ(hevdp("study " + mission + "--out " + (dir / "study").string()).exit_code, 0);
  ASSERT_EQ(hevdp("sweep " + mission + "--gear-penalty 0,0.5,2 --out " + (dir / "sweep").string()).exit_code, 0);
  const auto r = hevdp("plot --from " + (dir / "study").string() + " --from " + (dir / "sweep").string() + " --out " +
                       (dir / "figs").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  for (const char* f : {"fig_cycle", "fig_engine_map", "fig_soc", "fig_gears", "fig_tradeoff"}) {
    EXPECT_TRUE(is_png(dir / "figs" / (std::string(f) + ".png"))) << f;
    EXPECT_NE(file_text(dir / "figs" / (std::string(f) + ".svg")).find("<svg"), std::string::npos) << f;
  }
  // The report puts our fuel-optimal consumption beside the paper's.
  const auto rep = hevdp("study " + mission + "--out " + (dir / "study2").string() + " --report " +
                         (dir / "report").string() + " --report-sweep " + (dir / "sweep").string());
  ASSERT_EQ(rep.exit_code, 0) << rep.stderr_text;
  const nlohmann::json study = read_json(dir / "study2" / "study.json");
  const std::string md = file_text(dir / "report" / "report.md");
  EXPECT_NE(md.find(fmt::format("{:.2f} l/100km", study["strategies"][0]["fuel_l_per_100km"].get<double>())),
            std::string::npos);
  expect_paper_tables_as_published(study["paper"], md);
  EXPECT_NE(file_text(dir / "report" / "report.html").find("<table"), std::string::npos);
  EXPECT_TRUE(is_png(dir / "report" / "fig_tradeoff.png"));
  // Bad input: a folder without results.
  fs::create_directories(dir / "empty");
  const auto bad = hevdp("plot --from " + (dir / "empty").string() + " --out " + (dir / "figs_bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.stderr_text.find("empty"), std::string::npos) << bad.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "figs_bad" / "fig_cycle.png"));
}

TEST_F(Cli, PlotsTheSeriesHybridsProfiles) {
  // Two two-state solves, one on a temperature grid that ends above the
  // temperatures reached: one figure of both runs' soc and temperature.
  const std::string coarse = " --model shev --experiment two-state --soc-grid 0.4:0.01:0.8 --u-grid 0:0.1:1 "
                             "--backend cpu -q ";
  ASSERT_EQ(hevdp("solve" + coarse + "--temperature-grid -10:2:20 --out " + (dir / "a").string()).exit_code, 0);
  ASSERT_EQ(hevdp("solve" + coarse + "--temperature-grid -20:2:45 --temperature-init -20 --ambient-temperature -20 "
                  "--out " + (dir / "b").string())
                .exit_code,
            0);
  const auto r =
      hevdp("plot --from " + (dir / "a").string() + " --from " + (dir / "b").string() + " --out " + (dir / "f").string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_TRUE(is_png(dir / "f" / "fig_shev.png"));
  EXPECT_NE(file_text(dir / "f" / "fig_shev.svg").find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "f" / "fig_soc.png"));  // the p2 figures need p2 folders
}

#ifdef HEVDP_WITH_MPI
TEST_F(Cli, MpiRanksGiveTheSingleProcessResults) {
  const std::string mpirun = "OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --allow-run-as-root -n 2";
  const std::string mission = "--cycle " + good_cycle() + kFast;
  const std::string sweep = "sweep " + mission + "--gear-penalty 0,0.5,1,2,4 --start-penalty 0,3 --out ";
  ASSERT_EQ(hevdp(sweep + (dir / "one").string()).exit_code, 0);
  const auto r = hevdp::testing::run_hevdp(mpirun, sweep + (dir / "two").string(), dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(file_text(dir / "two" / "sweep.csv"), file_text(dir / "one" / "sweep.csv"));
  EXPECT_EQ(without_timings(dir / "two" / "sweep.json"), without_timings(dir / "one" / "sweep.json"));
  EXPECT_EQ(read_json(dir / "two" / "sweep.json")["points"].size(), 10u);

  const std::string tuned_mission = "--cycle " + repeated_cycle() + kFast + kReserveCanRise;
  const std::string study = "study --tune-penalties " + tuned_mission +
                            "--target-b 'gear_shifts_per_min<5' --target-c 'engine_starts_per_min<3' "
                            "--target-d 'torque_reserve_mean>=fuel_optimal+0.01' --out ";
  ASSERT_EQ(hevdp(study + (dir / "study_one").string()).exit_code, 0);
  const auto s = hevdp::testing::run_hevdp(mpirun, study + (dir / "study_two").string(), dir);
  ASSERT_EQ(s.exit_code, 0) << s.stderr_text;
  for (const char* f : {"table_performance.csv", "table_mode_shares.csv", "trajectory_gear_shift_penalty.csv"})
    EXPECT_EQ(file_text(dir / "study_two" / f), file_text(dir / "study_one" / f)) << f;
  EXPECT_EQ(without_timings(dir / "study_two" / "study.json"), without_timings(dir / "study_one" / "study.json"));

  const std::string tune =
      "tune " + tuned_mission + "--target 'gear_shifts_per_min<5' --target 'engine_starts_per_min<3' --out ";
  ASSERT_EQ(hevdp(tune + (dir / "tune_one").string()).exit_code, 0);
  const auto t = hevdp::testing::run_hevdp(mpirun, tune + (dir / "tune_two").string(), dir);
  ASSERT_EQ(t.exit_code, 0) << t.stderr_text;
  EXPECT_EQ(without_timings(dir / "tune_two" / "tune.json"), without_timings(dir / "tune_one" / "tune.json"));

  // A failure on the ranks ends the run with the error, not a hang: no point
  // of this sweep reaches its final window (AnUnreachableFinalWindowIsBadInputThatSaysWhy).
  const auto bad = hevdp::testing::run_hevdp(
      mpirun, "sweep -q --cycle " + good_cycle() + " --soc-grid 0.4:0.01:0.8 --alpha-grid 0:0.25:2 --soc-init 0.41 "
              "--soc-final-min 0.79 --gear-penalty 0,1 --out " + (dir / "bad").string(), dir);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.stderr_text.find("no strategy on this mission"), std::string::npos) << bad.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "bad" / "sweep.json"));
}
#endif

// A shared cycle with one speed step raised by 40 km/h: a second no
// powertrain can drive. It is bad input named by its second, before any
// backward pass; --clip-infeasible drives it at the powertrain's limit and
// says how much was clipped.
TEST_F(Cli, AnImpossibleSecondIsNamedAndCanBeClipped) {
  std::ifstream in(std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv");
  std::string header, row;
  std::getline(in, header);
  std::vector<std::pair<double, double>> samples;
  while (std::getline(in, row)) {
    const auto comma = row.find(',');
    samples.emplace_back(std::stod(row.substr(0, comma)), std::stod(row.substr(comma + 1)));
  }
  std::size_t fastest = 0;
  for (std::size_t i = 0; i + 1 < samples.size(); ++i)
    if (samples[i].second > samples[fastest].second) fastest = i;
  samples[fastest + 1].second = samples[fastest].second + 40;
  std::string csv = header + "\n";
  for (const auto& [t, v] : samples) csv += fmt::format("{},{}\n", t, v);
  const std::string cycle = write("raised.csv", csv);
  // The vehicle it was written for, the default before the EM4HEV one
  // (impossible_stages_test.cpp clips and solves with that one).
  const std::string grid = " --vehicle p2-table1-parametric --soc-grid 0.4:0.01:0.8 --alpha-grid 0:0.1:2 -q ";

  const fs::path out = dir / "out";
  const auto refused = hevdp("solve --cycle " + cycle + grid + "--out " + out.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.stderr_text;
  EXPECT_NE(refused.stderr_text.find(fmt::format("step {} (t = {} s)", fastest, fastest)), std::string::npos)
      << refused.stderr_text;
  EXPECT_NE(refused.stderr_text.find("kW at the wheels"), std::string::npos) << refused.stderr_text;
  EXPECT_FALSE(fs::exists(out));

  const auto clipped = hevdp("solve --clip-infeasible --cycle " + cycle + grid + "--out " + out.string());
  ASSERT_EQ(clipped.exit_code, 0) << clipped.stderr_text;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["clipped_steps"].get<int>(), 1);
  // At most what the raised step asked for: mass x 40 km/h per second x speed x 1 s.
  const double mass_kg = default_vehicle_json()["body"]["mass_kg"].get<double>();
  const double asked_kJ = mass_kg * (40 / 3.6) * ((2 * samples[fastest].second + 40) / 2 / 3.6) / 1000;
  EXPECT_GT(s["wheel_energy_missed_kJ"].get<double>(), 0.0);
  EXPECT_LT(s["wheel_energy_missed_kJ"].get<double>(), asked_kJ);
  // The unclipped cycle clips nothing.
  fs::remove_all(out);
  ASSERT_EQ(hevdp("solve --clip-infeasible --cycle " + std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_urban.csv" +
                  grid + "--out " + out.string()).exit_code, 0);
  EXPECT_EQ(read_json(out / "summary.json")["clipped_steps"].get<int>(), 0);
}

// A cycle file whose time starts at 1 s is driven from 0 and says so.
TEST_F(Cli, ACycleStartingAtOneSecondIsShifted) {
  const fs::path out = dir / "out";
  std::string csv = "time_s,speed_kmh\n";
  const double v[] = {0, 5, 12, 20, 28, 35, 40, 40, 40, 38, 30, 20, 10, 3, 0, 0};
  for (int t = 0; t < 16; ++t) csv += std::to_string(t + 1) + "," + std::to_string(v[t]) + "\n";
  const auto r = hevdp("solve --cycle " + write("from_one.csv", csv) +
                       " --soc-grid 0.5:0.002:0.7 --alpha-grid 0:0.25:2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("time starts at 1 s"), std::string::npos) << r.stderr_text;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_EQ(s["mission"]["phases"][0]["file_time_offset_s"].get<double>(), 1.0);
  EXPECT_EQ(s["duration_s"].get<double>(), 15.0);
}

TEST_F(Cli, BadCyclesAreRefusedWithFileAndLine) {
  expect_bad("solve --cycle " + write("m.csv", "time_s,speed_kmh\n0,0\n1,abc\n") + kFast, "line 3");
  expect_bad("solve --cycle " + write("t.csv", "time_s,speed_kmh\n0,0\n1\n") + kFast, "t.csv");
  expect_bad("solve --cycle " + write("n.csv", "time_s,speed_kmh\n0,0\n2,3\n1,4\n") + kFast, "line 4");
  expect_bad("solve --cycle " + write("neg.csv", "time_s,speed_kmh\n0,0\n1,-3\n2,0\n") + kFast, "line 3");
  expect_bad("solve --cycle " + (dir / "missing.csv").string() + kFast, "missing.csv");
}

TEST_F(Cli, BadVehiclesAreRefusedWithTheField) {
  nlohmann::json v = default_vehicle_json();
  nlohmann::json missing = v;
  missing["body"].erase("mass_kg");
  expect_bad("solve --vehicle " + write("v1.json", missing.dump()) + kFast, "body.mass_kg");
  nlohmann::json mistyped = v;
  mistyped["transmission"]["final_drive_ratio"] = "3.9";
  expect_bad("solve --vehicle " + write("v2.json", mistyped.dump()) + kFast, "transmission.final_drive_ratio");
  nlohmann::json unsorted = v;
  std::swap(unsorted["engine"]["fuel_rate"]["torque_Nm"][2], unsorted["engine"]["fuel_rate"]["torque_Nm"][3]);
  expect_bad("solve --vehicle " + write("v3.json", unsorted.dump()) + kFast, "engine.fuel_rate.torque_Nm");
  expect_bad("solve --vehicle " + write("v4.json", "{ \"name\": ") + kFast, "v4.json");
}

TEST_F(Cli, BadOptionsAndGridsAreRefused) {
  expect_bad("solve --soc-grid 0.5:0.01:0.5 -q", "--soc-grid");
  expect_bad("solve --alpha-grid 0:0:2 -q", "--alpha-grid");
  expect_bad("solve --alpha-grid 0.1:0.1:2 -q", "--alpha-grid");
  expect_bad("solve --soc-grid 0.4:abc -q", "--soc-grid");
  expect_bad("solve --no-such-option 1 -q", "no-such-option");
  expect_bad("solve --soc-init 0.95 -q", "--soc-init");
  expect_bad("solve --cycle " + good_cycle() + " --soc-grid 0.4:0.0001:0.8 --memory-limit-mib 2 -q",
             "grid too large");
}

TEST_F(Cli, VehicleExportRoundTrips) {
  const nlohmann::json v = default_vehicle_json();
  EXPECT_EQ(v["name"], "p2-table1-em4hev");
  EXPECT_TRUE(fs::exists(dir / "veh" / "maps" / "engine_fuel_rate.csv"));
  const std::string path = write("v.json", v.dump());
  const fs::path out = dir / "again";
  ASSERT_EQ(hevdp("vehicle export --vehicle " + path + " --out " + out.string()).exit_code, 0);
  EXPECT_EQ(read_json(out / "vehicle.json"), v);
}

// load -> export -> load -> export: the same file, byte for byte, and the
// built-in's committed file.
TEST_F(Cli, BuiltinVehiclesExportByNameAndRoundTrip) {
  for (const std::string name : {"p2-table1-em4hev", "p2-table1-parametric"}) {
    const fs::path first = dir / (name + "_1"), second = dir / (name + "_2");
    ASSERT_EQ(hevdp("vehicle export --vehicle " + name + " --out " + first.string()).exit_code, 0) << name;
    ASSERT_EQ(hevdp("vehicle export --vehicle " + (first / "vehicle.json").string() + " --out " + second.string())
                  .exit_code,
              0)
        << name;
    const std::string a = file_text(first / "vehicle.json"), b = file_text(second / "vehicle.json");
    EXPECT_TRUE(a == b) << name;
    EXPECT_TRUE(a == file_text(fs::path(HEVDP_SOURCE_DIR) / "model" / "vehicles" / (name + ".json"))) << name;
    EXPECT_EQ(read_json(first / "vehicle.json")["name"], name);
  }
  expect_bad("vehicle export --vehicle p2-table1-nothing", "p2-table1-nothing");
  expect_bad("solve --vehicle p2-table1-nothing -q", "neither a built-in vehicle");
}

TEST_F(Cli, VehicleListShowsEachBuiltinOnOneLine) {
  const std::string listing = (dir / "list.txt").string();
  ASSERT_EQ(std::system((std::string(HEVDP_BINARY) + " vehicle list > " + listing).c_str()), 0);
  const std::string text = file_text(listing);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(text.rfind("p2-table1-em4hev (default): ", 0), 0u) << text;
  EXPECT_NE(text.find("\np2-table1-parametric: "), std::string::npos) << text;
}

}  // namespace
