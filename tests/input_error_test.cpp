// What an InputError is about travels with it, and each front end words it:
// the library's text names fields by id, the CLI by its flags.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "app/run_requests.hpp"
#include "cli/error_words.hpp"
#include "host/dp_memory_estimate.hpp"
#include "model/cycles/cycle.hpp"
#include "host/input_error.hpp"

namespace hevdp {
namespace {

TEST(InputError, NamesFieldsByIdAndEachFrontEndInItsWords) {
  const InputError e({{"soc_init", "soc_grid"}, {}, 0}, "{soc_init} 0.3 lies outside {soc_grid} 0.5:0.002:0.7");
  EXPECT_STREQ(e.what(), "soc_init 0.3 lies outside soc_grid 0.5:0.002:0.7");
  EXPECT_EQ(cli::cli_message(e), "--soc-init 0.3 lies outside --soc-grid 0.5:0.002:0.7");
  EXPECT_EQ(e.fields(), (std::vector<std::string>{"soc_init", "soc_grid"}));
  // A text without fields is left as it is, braces included.
  EXPECT_STREQ(InputError("cycle \"{x}\": no samples").what(), "cycle \"{x}\": no samples");
  // A caller's context keeps the fields.
  const InputError p = InputError(about_field("target"), "{target} 'x': bad").prefixed("{target_b}: ", {"target_b"});
  EXPECT_EQ(cli::cli_message(p), "--target-b: --target 'x': bad");
  EXPECT_STREQ(p.what(), "target_b: target 'x': bad");
}

TEST(InputError, TheEnginesGenericGridsAreTheCliSocAndAlphaGrids) {
  try {
    dp::MemoryEstimate e;
    e.cost_to_go_bytes = std::size_t(1) << 30;
    dp::check_memory(e, 1 << 20);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    const std::string library = e.what();
    EXPECT_NE(library.find("coarsen state_grid or control_grid"), std::string::npos) << library;
    EXPECT_EQ(library.find("--"), std::string::npos) << library;  // the engine names no flag
    EXPECT_NE(cli::cli_message(e).find("coarsen --soc-grid or --alpha-grid"), std::string::npos);
  }
}

TEST(InputError, AFieldCanBeNamedAsOthers) {
  const InputError e({{"state_grid", "backend"}, {}, 0}, "coarsen {state_grid} on {backend}");
  const InputError m = e.with_field_as("state_grid", "{soc_grid}, {temperature_grid}", {"soc_grid", "temperature_grid"});
  EXPECT_STREQ(m.what(), "coarsen soc_grid, temperature_grid on backend");
  EXPECT_EQ(cli::cli_message(m), "coarsen --soc-grid, --temperature-grid on --backend");
  EXPECT_EQ(m.fields(), (std::vector<std::string>{"soc_grid", "temperature_grid", "backend"}));
  // A field the error does not name leaves it as it is.
  EXPECT_EQ(cli::cli_message(e.with_field_as("control_grid", "{u_grid}", {"u_grid"})), "coarsen --soc-grid on --backend");
}

// The engine's refusal of a grid names the series hybrid's own grids, not
// p2's soc and alpha grids.
TEST(InputError, AShevSolveNamesItsOwnGrids) {
  for (const bool two_state : {false, true}) {
    app::ShevSolveRequest r;
    r.experiment = two_state ? "two-state" : "base";
    r.soc_grid = dp::UniformRange{0.4, 0.01, 0.8};
    if (two_state) r.temperature_grid = dp::UniformRange{-10, 1, 20};
    r.memory_limit_mib = 1;
    r.backend.kind = dp::Backend::cpu;
    try {
      app::solve_shev(r);
      FAIL() << "no refusal";
    } catch (const InputError& e) {
      const std::string words = cli::cli_message(e);
      EXPECT_NE(words.find(two_state ? "coarsen --soc-grid, --temperature-grid or --u-grid"
                                     : "coarsen --soc-grid or --u-grid"),
                std::string::npos)
          << words;
      EXPECT_EQ(words.find("--alpha-grid"), std::string::npos) << words;
    }
  }
}

TEST(InputError, ACsvErrorCarriesItsFileAndLine) {
  const std::string path = ::testing::TempDir() + "input_error_test.csv";
  std::ofstream(path) << "time_s,speed_kmh\n0,0\n1,abc\n";
  try {
    load_cycle_csv(path);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("line 3: malformed number \"abc\" in column speed_kmh"), std::string::npos);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace hevdp
