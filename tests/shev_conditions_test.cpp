// The series hybrid's initial state, final soc window and ambient
// temperature as request fields (app::ShevSolveRequest) in place of the
// data's: the same values written into a copy of the data folder's
// scalars.json give the same trajectory to the bit, unset window edges
// follow the given ones, and bad values are refused naming their fields.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/run_requests.hpp"
#include "app/table.hpp"
#include "host/input_error.hpp"
#include "test_support.hpp"

namespace hevdp::app {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(HEVDP_SHARED_DATA) / "shev";

ShevSolveRequest coarse(const std::string& experiment) {
  ShevSolveRequest r;
  r.experiment = experiment;
  r.shev_data = kData.string();
  r.backend.kind = dp::Backend::cpu;
  if (experiment == "two-state") {
    r.soc_grid = dp::UniformRange{0.4, 0.004, 0.8};
    r.temperature_grid = dp::UniformRange{-10, 1, 20};
    r.u_grid = dp::UniformRange{0, 0.1, 1};
  } else {
    r.soc_grid = dp::UniformRange{0.4, 0.002, 0.8};
    r.u_grid = dp::UniformRange{0, 0.05, 1};
  }
  return r;
}

nlohmann::ordered_json shared_scalars() {
  return nlohmann::ordered_json::parse(hevdp::testing::file_text(kData / "scalars.json"));
}

// A copy of the shared folder's files that the loader reads, scalars.json as given.
fs::path data_folder_with(const nlohmann::ordered_json& scalars, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("hevdp_shev_conditions_{}_{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* file : {"cycle_wltp3.csv", "mot_eff_map.csv", "batt_ocv.csv"})
    fs::copy_file(kData / file, dir / file);
  std::ofstream(dir / "scalars.json") << scalars.dump(2);
  return dir;
}

TEST(ShevConditions, GivenValuesSolveAsTheSameValuesInTheDataFolder) {
  for (const std::string experiment : {"base", "two-state"}) {
    const bool two_state = experiment == "two-state";
    ShevSolveRequest given = coarse(experiment);
    given.soc_init = 0.55;
    given.soc_final_min = 0.552;
    given.soc_final_max = 0.556;
    given.ambient_temperature = two_state ? -5.0 : 0.0;
    if (two_state) given.temperature_init = 0.0;
    nlohmann::ordered_json scalars = shared_scalars();
    scalars["problem"]["SOC_init"] = 0.55;
    scalars["problem"]["SOC_final_window"] = {0.552, 0.556};
    if (two_state) {
      scalars["batt"]["envTemp_degC_twoState"] = -5.0;
      scalars["problem"]["Tinit_twoState_degC"] = 0.0;
    } else {
      scalars["problem"]["Tenv_base_degC"] = 0.0;
    }
    ShevSolveRequest in_file = coarse(experiment);
    const fs::path dir = data_folder_with(scalars, experiment);
    in_file.shev_data = dir.string();
    const ShevSolveResult a = solve_shev(given);
    const ShevSolveResult b = solve_shev(in_file);
    fs::remove_all(dir);
    EXPECT_EQ(table_csv(a.trajectory), table_csv(b.trajectory)) << experiment;  // shortest round-trip: the bits
    EXPECT_EQ(a.summary.fuel_g, b.summary.fuel_g) << experiment;
    EXPECT_EQ(a.summary.soc_initial, 0.55) << experiment;
    EXPECT_EQ(a.summary.soc_final_window, (std::array<double, 2>{0.552, 0.556})) << experiment;
    EXPECT_EQ(a.summary.ambient_temperature_C, two_state ? -5.0 : 0.0) << experiment;
    if (two_state) {
      EXPECT_EQ(a.summary.temperature_initial_C, 0.0);
    }
    // Not the data's conditions: a charge-sustaining run at 20 C from 0.6 ends elsewhere.
    const ShevSolveResult plain = solve_shev(coarse(experiment));
    EXPECT_NE(table_csv(plain.trajectory), table_csv(a.trajectory)) << experiment;
    // The conditions solved with are the data the run reports (shev_data.json).
    const auto solved = nlohmann::json::parse(a.data_json);
    EXPECT_EQ(solved["problem"]["SOC_init"], 0.55) << experiment;
  }
}

TEST(ShevConditions, UnsetWindowEdgesFollowTheGivenOnes) {
  const nlohmann::ordered_json scalars = shared_scalars();
  const double data_lo = scalars["problem"]["SOC_final_window"][0].get<double>();
  const double data_hi = scalars["problem"]["SOC_final_window"][1].get<double>();
  const double width = data_hi - data_lo;
  struct Case {
    std::optional<double> soc_init, soc_final_min, soc_final_max;
    std::array<double, 2> window;
  };
  const Case cases[] = {
      {0.5, {}, {}, {0.5, 0.5 + width}},            // charge-sustaining at the given soc
      {{}, 0.62, {}, {0.62, 0.62 + width}},          // the data's width above a given low edge
      {{}, {}, 0.65, {data_lo, 0.65}},               // the data's low edge
      {0.5, 0.55, {}, {0.55, 0.55 + width}},         // a given low edge wins over soc_init
      {0.5, {}, 0.7, {0.5, 0.7}},
  };
  for (const Case& c : cases) {
    ShevSolveRequest r = coarse("base");
    r.soc_init = c.soc_init;
    r.soc_final_min = c.soc_final_min;
    r.soc_final_max = c.soc_final_max;
    const ShevSolveResult result = solve_shev(r);
    const std::string what = fmt::format("window [{}, {}]", c.window[0], c.window[1]);
    EXPECT_EQ(result.summary.soc_final_window, c.window) << what;
    EXPECT_EQ(result.summary.soc_initial, c.soc_init.value_or(scalars["problem"]["SOC_init"].get<double>())) << what;
    // The level-set method meets the window at its nodes; the forward pass
    // lands within a soc step of them (docs/shev.md).
    EXPECT_GE(result.summary.soc_final, c.window[0] - r.soc_grid->step) << what;
    EXPECT_LE(result.summary.soc_final, c.window[1] + r.soc_grid->step) << what;
  }
}

// With the ambient at the initial temperature, the heat exchange h (T_amb -
// T) only pulls the battery back towards it and the Joule loss R i^2 >= 0
// only heats it, so (dt h / C_th < 1) no step takes it below the ambient;
// below the ambient no step cools it.
TEST(ShevConditions, AnAmbientAtTheInitialTemperatureOnlyWarmsTheBattery) {
  ShevSolveRequest r = coarse("two-state");
  r.temperature_init = -10.0;
  r.ambient_temperature = -10.0;
  const ShevSolveResult cold = solve_shev(r);
  const std::vector<double>& t = cold.trajectory.at("temperature_C").reals;
  ASSERT_EQ(t.front(), -10.0);
  EXPECT_GE(*std::min_element(t.begin(), t.end()), -10.0);
  // Below the data's 20 C ambient both terms warm the battery: no step cools it.
  const ShevSolveResult warm = solve_shev(coarse("two-state"));
  const std::vector<double>& w = warm.trajectory.at("temperature_C").reals;
  const std::vector<double>& w_next = warm.trajectory.at("temperature_next_C").reals;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w[k] <= 20) ASSERT_GE(w_next[k], w[k]) << k;
}

TEST(ShevConditions, BadValuesNameTheirFields) {
  struct Case {
    std::string experiment;
    std::function<void(ShevSolveRequest&)> set;
    std::vector<std::string> fields;
  };
  const std::vector<Case> cases = {
      {"base", [](ShevSolveRequest& r) { r.soc_init = 0.3; }, {"soc_init", "soc_grid"}},
      {"base", [](ShevSolveRequest& r) { r.soc_init = NAN; }, {"soc_init"}},
      {"base", [](ShevSolveRequest& r) { r.soc_final_max = 0.55; }, {"soc_final_max", "soc_final_min"}},
      {"base", [](ShevSolveRequest& r) { r.soc_init = 0.65, r.soc_final_max = 0.62; }, {"soc_final_max", "soc_init"}},
      // No node of the 0.002 grid lies in [0.6003, 0.6007].
      {"base", [](ShevSolveRequest& r) { r.soc_final_min = 0.6003, r.soc_final_max = 0.6007; },
       {"soc_final_min", "soc_final_max", "soc_grid"}},
      {"base", [](ShevSolveRequest& r) { r.temperature_init = 0; }, {"temperature_init", "ambient_temperature"}},
      {"two-state", [](ShevSolveRequest& r) { r.temperature_init = 25; }, {"temperature_init", "temperature_grid"}},
      {"two-state", [](ShevSolveRequest& r) { r.ambient_temperature = INFINITY; }, {"ambient_temperature"}},
  };
  for (const Case& c : cases) {
    ShevSolveRequest r = coarse(c.experiment);
    c.set(r);
    try {
      solve_shev(r);
      ADD_FAILURE() << "no refusal for " << c.fields.front();
    } catch (const InputError& e) {
      EXPECT_EQ(e.fields(), c.fields) << e.what();
    }
  }
}

}  // namespace
}  // namespace hevdp::app
