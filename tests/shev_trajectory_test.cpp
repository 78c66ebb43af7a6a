// Every column of a series-hybrid solve's trajectory.csv, and its
// summary.json's totals, from the shared data folder's files and the data
// README's equations and nothing of the model's code: the folder's
// scalars.json, batt_ocv.csv (this file's own linear interpolation) and its
// Python-derived motor_power_profile.csv, the battery current from the
// textbook root (v - sqrt(v^2 - 4 R P)) / (2 R) where the model takes the
// cancellation-free 2 P / (v + sqrt(...)), Euler steps of the soc and the
// heat balance written out again. A wrong column, a wrong resistance or
// capacity for the experiment, or a step that does not follow from the one
// before makes it fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hevdp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Columns;
using testing::read_trajectory;

const fs::path kData = fs::path(HEVDP_SHARED_DATA) / "shev";

// Linear interpolation, extrapolated linearly past the ends
// (griddedInterpolant's 'linear', 'linear' of the README).
double interp1(const std::vector<double>& x, const std::vector<double>& y, double q) {
  std::size_t i = 0;
  while (i + 2 < x.size() && q > x[i + 1]) ++i;
  return y[i] + (q - x[i]) * (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
}

struct Case {
  std::string options;
  bool two_state;
  bool small_battery;
  bool current_limits;
};

class ShevTrajectory : public testing::ScratchDirTest {
 protected:
  ShevTrajectory() : ScratchDirTest("hevdp_shev_trajectory") {}

  void check(const Case& c) {
    SCOPED_TRACE(c.options);
    const fs::path out = dir / "run";
    fs::remove_all(out);
    const testing::ProgramRun run =
        testing::run_hevdp("", "solve --model shev --backend cpu -q " + c.options + " --out " + out.string(), dir);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const Columns t = read_trajectory(out / "trajectory.csv");
    std::ifstream summary_in(out / "summary.json"), scalars_in(kData / "scalars.json");
    const json summary = json::parse(summary_in), scalars = json::parse(scalars_in);
    const Columns ocv = read_trajectory(kData / "batt_ocv.csv");
    const Columns profile = read_trajectory(kData / "motor_power_profile.csv");

    const json& batt = scalars["batt"];
    const double capacity_Ah = c.small_battery ? batt["nomCap_Ah_smallBatt"] : batt["nomCap_Ah"];
    const double r_ref = batt["eqRes_ref_ohm"];
    const std::vector<double> a = batt["eqRes_T_poly_coefs_T2_T1_T0"].get<std::vector<double>>();
    auto resistance = [&](double T) { return r_ref * (a[0] * T * T + a[1] * T + a[2]); };
    const double heat_capacity = batt["heatCap_J_per_K"], h = batt["heatTransCoef_W_per_K"];
    const double ambient = scalars["problem"]["envTemp_heat_twoState_degC"];
    const double gen_max_W = scalars["gen"]["maxPwr_W"];
    const std::vector<double> fuel = scalars["gen"]["fuelCoefs_u2_u1_u0_g_per_s"].get<std::vector<double>>();
    const double dt = scalars["problem"]["dt_s"];
    const double t0 = c.two_state ? scalars["problem"]["Tinit_twoState_degC"] : scalars["problem"]["Tenv_base_degC"];

    ASSERT_EQ(t.rows, 1800u);
    double fuel_sum = 0, worst_current = 0, worst_soc = 0, worst_temperature = 0, worst_power = 0;
    double max_current = -INFINITY, min_current = INFINITY;
    int above_limit = 0;
    for (std::size_t k = 0; k < t.rows; ++k) {
      EXPECT_EQ(t["time_s"][k], profile["time_s"][k]);
      EXPECT_EQ(t["speed_m_per_s"][k], profile["speed_m_per_s"][k]);
      // The e-machine's electric power against the data extractor's Python.
      EXPECT_NEAR(t["motor_power_W"][k], profile["motor_elec_power_W"][k],
                  1e-9 * std::max(1.0, std::abs(profile["motor_elec_power_W"][k])));
      const double u = t["u"][k];
      EXPECT_GE(u, 0.0);
      EXPECT_LE(u, 1.0);
      EXPECT_NEAR(t["gen_power_W"][k], u * gen_max_W, 1e-9 * gen_max_W);
      const double battery_W = t["motor_power_W"][k] - t["gen_power_W"][k];
      EXPECT_NEAR(t["battery_power_W"][k], battery_W, 1e-9 * std::max(1.0, std::abs(battery_W)));

      const double soc = t["soc"][k], T = t["temperature_C"][k];
      if (!c.two_state) {
        EXPECT_EQ(T, t0);
      }
      const double v = interp1(ocv["soc_frac"], ocv["ocv_V"], soc);
      const double r = resistance(c.two_state ? T : t0);
      const double current = (v - std::sqrt(v * v - 4 * r * battery_W)) / (2 * r);
      worst_current = std::max(worst_current, std::abs(t["battery_current_A"][k] - current));
      const double i = t["battery_current_A"][k];
      max_current = std::max(max_current, i);
      min_current = std::min(min_current, i);
      above_limit += std::abs(i) > 108.0;
      // The circuit: the power the cells give is the terminal power plus the ohmic loss.
      worst_power = std::max(worst_power, std::abs(v * i - r * i * i - battery_W) / std::max(1.0, std::abs(battery_W)));

      const double soc_next = soc - i * dt / (3600 * capacity_Ah);
      worst_soc = std::max(worst_soc, std::abs(t["soc_next"][k] - soc_next));
      const double T_next = c.two_state ? T + dt * (h * (ambient - T) + r * i * i) / heat_capacity : t0;
      worst_temperature = std::max(worst_temperature, std::abs(t["temperature_next_C"][k] - T_next));
      if (k + 1 < t.rows) {
        EXPECT_EQ(t["soc"][k + 1], t["soc_next"][k]);
        EXPECT_EQ(t["temperature_C"][k + 1], t["temperature_next_C"][k]);
      }
      const double fuel_g = (fuel[0] * u * u + fuel[1] * u + fuel[2]) * dt;
      EXPECT_NEAR(t["fuel_g"][k], fuel_g, 1e-14 * fuel_g);
      fuel_sum += t["fuel_g"][k];
    }
    // The textbook root loses digits to cancellation at small power: about
    // 1e-16 v / R, some 1e-13 A, far below 1e-9 A.
    EXPECT_LT(worst_current, 1e-9);
    EXPECT_LT(worst_power, 1e-9);
    EXPECT_LT(worst_soc, 1e-15);
    EXPECT_LT(worst_temperature, 1e-12);
    EXPECT_EQ(t["soc"][0], scalars["problem"]["SOC_init"].get<double>());
    EXPECT_EQ(t["temperature_C"][0], t0);

    EXPECT_NEAR(summary["fuel_g"].get<double>(), fuel_sum, 1e-12 * fuel_sum);
    EXPECT_EQ(summary["soc_final"].get<double>(), t["soc_next"][t.rows - 1]);
    const json& limits = summary["battery_current"];
    EXPECT_EQ(limits["max_A"].get<double>(), max_current);
    EXPECT_EQ(limits["min_A"].get<double>(), min_current);
    EXPECT_EQ(limits["steps_above_limit"].get<int>(), above_limit);
    if (c.current_limits) {
      EXPECT_EQ(above_limit, 0);
    }
  }
};

TEST_F(ShevTrajectory, BaseColumnsFollowTheReadmesEquations) {
  check({"--experiment base --soc-grid 0.4:0.002:0.8", false, false, false});
}

TEST_F(ShevTrajectory, SmallBatteryWithCurrentLimitsColumnsFollowTheReadmesEquations) {
  check({"--experiment small-battery --soc-grid 0.4:0.002:0.8 --battery-current-limits", false, true, true});
}

TEST_F(ShevTrajectory, TwoStateColumnsFollowTheReadmesEquations) {
  check({"--experiment two-state --soc-grid 0.4:0.004:0.8 --temperature-grid -10:2:20", true, false, false});
}

}  // namespace
}  // namespace hevdp
