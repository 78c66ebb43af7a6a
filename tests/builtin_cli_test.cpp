// What the program offers out of the box: `hevdp --version` with the source
// revision (recorded in every result folder), `hevdp cycle list`, cycles and
// missions by name, and the paper's mission as the default.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

struct Output {
  int exit_code;
  std::string text;  // stdout and stderr
};

Output run(const std::string& args) {
  const std::string cmd = std::string(HEVDP_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string text;
  std::array<char, 4096> buf;
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) text.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

std::string first_line(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 256> buf{};
  const bool got = fgets(buf.data(), buf.size(), pipe) != nullptr;
  pclose(pipe);
  std::string s = got ? buf.data() : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string without_dirty(std::string s) {
  const std::string suffix = "-dirty";
  if (s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0)
    s.resize(s.size() - suffix.size());
  return s;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

using BuiltinCli = hevdp::testing::ScratchDirTest;

constexpr const char* kFast = " --backend cpu --soc-grid 0.4:0.00125:0.8 --alpha-grid 0:0.1:2 -q ";

}  // namespace

// The version from CMakeLists.txt's project(); the revision from git itself
// (its -dirty suffix aside, which follows edits made since configuring).
TEST_F(BuiltinCli, VersionNamesTheVersionAndTheSourceRevision) {
  std::smatch m;
  const std::string cmake_text = hevdp::testing::file_text(fs::path(HEVDP_SOURCE_DIR) / "CMakeLists.txt");
  ASSERT_TRUE(std::regex_search(cmake_text, m, std::regex(R"(project\(hevdp VERSION ([0-9.]+))")));
  const std::string version = m[1];

  const Output out = run("--version");
  EXPECT_EQ(out.exit_code, 0);
  ASSERT_TRUE(std::regex_search(out.text, m, std::regex(R"(^hevdp ([0-9.]+) \(revision (.+)\)\n$)"))) << out.text;
  EXPECT_EQ(m[1], version);
  const std::string revision = m[2];
  const std::string git = first_line("git -C " + std::string(HEVDP_SOURCE_DIR) +
                                     " describe --always --dirty --tags 2>/dev/null");
  if (git.empty())
    EXPECT_EQ(revision.rfind("unknown", 0), 0u) << revision;
  else
    EXPECT_EQ(without_dirty(revision), without_dirty(git)) << "reconfigure if HEAD moved without CMake noticing";

  // Recorded where results are written.
  ASSERT_EQ(run("solve --cycle artemis_urban" + std::string(kFast) + "--out " + (dir / "solve").string()).exit_code, 0);
  const nlohmann::json s = read_json(dir / "solve" / "summary.json");
  EXPECT_EQ(s["hevdp"]["version"], version);
  EXPECT_EQ(s["hevdp"]["revision"], revision);
}

// Durations and distances from ../shared/data/README.md and the NEDC's regulation.
TEST_F(BuiltinCli, CycleListShowsEveryCycleWithDurationAndDistance) {
  const Output out = run("cycle list");
  EXPECT_EQ(out.exit_code, 0) << out.text;
  for (const char* row : {"| artemis_urban | Artemis Urban (CADC) | 993 | 16.6 | 4.91 |",
                          "| artemis_rural_road | Artemis Rural Road (CADC) | 1082 | 18.0 | 17.27 |",
                          "| artemis_motorway_130 | Artemis Motorway, 130 km/h variant (CADC) | 1068 | 17.8 | 28.86 |",
                          "| artemis_motorway_150 | Artemis Motorway, 150 km/h variant (CADC) | 1068 | 17.8 | 29.55 |",
                          "| udds | EPA Urban Dynamometer Driving Schedule | 1369 | 22.8 | 11.99 |", "| 1180 | 19.7 | 11.03 |",
                          "| artemis | the paper's mission: Artemis Urban + Rural Road + Motorway 130 | 3143 | 52.4 | 51.03 |"})
    EXPECT_NE(out.text.find(row), std::string::npos) << row << "\n" << out.text;
}

TEST_F(BuiltinCli, CyclesAndMissionsByName) {
  const Output two = run("cycle --cycle artemis_urban --cycle udds");
  EXPECT_EQ(two.exit_code, 0) << two.text;
  EXPECT_NE(two.text.find("artemis_urban+udds: 2362 intervals"), std::string::npos) << two.text;  // 993 + 1369

  const Output fallback = run("cycle");  // no --cycle, no --mission: the paper's
  EXPECT_NE(fallback.text.find("artemis: 3143 intervals"), std::string::npos) << fallback.text;
  EXPECT_NE(fallback.text.find("(the paper's mission)"), std::string::npos) << fallback.text;
  EXPECT_NE(run("cycle --mission nedc").text.find("NEDC: 1180 intervals"), std::string::npos);
  // A file still works, and the three shared files are the paper's mission whatever their name.
  const std::string d = std::string(HEVDP_SHARED_DATA) + "/cycles/";
  const Output files = run("cycle --cycle " + d + "artemis_urban.csv --cycle " + d + "artemis_rural_road.csv --cycle " +
                           d + "artemis_motorway_130.csv");
  EXPECT_NE(files.text.find("(the paper's mission)"), std::string::npos) << files.text;

  const Output both = run("cycle --mission artemis --cycle udds");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.text.find("--mission"), std::string::npos) << both.text;
  const Output unknown_cycle = run("solve --cycle artemis_urbn -q --out " + (dir / "x").string());
  EXPECT_EQ(unknown_cycle.exit_code, 2);
  EXPECT_NE(unknown_cycle.text.find("--cycle artemis_urbn"), std::string::npos) << unknown_cycle.text;
  const Output unknown_mission = run("solve --mission paper -q --out " + (dir / "x").string());
  EXPECT_EQ(unknown_mission.exit_code, 2);
  EXPECT_NE(unknown_mission.text.find("--mission paper"), std::string::npos) << unknown_mission.text;
  EXPECT_NE(unknown_mission.text.find("artemis"), std::string::npos) << unknown_mission.text;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST_F(BuiltinCli, ResultsSayWhetherTheyAreForThePapersMission) {
  ASSERT_EQ(run("solve --cycle artemis_urban" + std::string(kFast) + "--out " + (dir / "urban").string()).exit_code, 0);
  const nlohmann::json urban = read_json(dir / "urban" / "summary.json");
  EXPECT_EQ(urban["mission"]["name"], "artemis_urban");
  EXPECT_EQ(urban["mission"]["paper_mission"], false);
  EXPECT_EQ(urban["mission"]["duration_s"], 993);
}
