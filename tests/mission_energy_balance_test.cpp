// The energy balance of a whole mission, from what a solve writes
// (trajectory.csv, vehicle.json, summary.json) and nothing of the model's
// code: the road load, the driveline and the battery circuit are written
// out again here from docs/model.md, and the maps are interpolated by this
// file's own lookups (x first, then y, in weight form; the model goes y
// first), so a wrong column, a wrong map lookup or a torque split that does
// not add up makes the balance miss.
//
//   fuel energy = wheel work + gearbox loss + friction braking + e-machine loss
//                 + battery ohmic loss + accessories + engine loss
//                 + battery energy change (-v_oc i dt, the energy the cells store)
//
// The engine loss is fuel energy from this file's interpolation of the fuel
// map minus shaft work, so the balance also checks the fuel rate column. Each
// term is the difference of quantities computed independently, so the
// residual is rounding only: about 1e-16 of the largest flow per step, far
// below the 1e-9 (relative) required per step and for the mission.
//
// The soc check: soc(k+1) - soc(k) = -i(k) dt / (3600 Q), per step to 1e-15
// (a few units in the last place of a soc near 0.6) and for the mission to
// 1e-12 (3143 steps of such rounding).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace hevdp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using testing::Columns;
using testing::read_trajectory;

std::vector<double> numbers(const json& j) { return j.get<std::vector<double>>(); }

// Linear interpolation, held at the ends, in weight form.
double interp1(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (q <= x.front()) return y.front();
  if (q >= x.back()) return y.back();
  size_t i = 0;
  while (q > x[i + 1]) ++i;
  const double h = x[i + 1] - x[i];
  return (y[i] * (x[i + 1] - q) + y[i + 1] * (q - x[i])) / h;
}

// A map z[ix][iy] on axes x, y: along x at both y neighbours, then along y.
double interp2(const std::vector<double>& x, const std::vector<double>& y, const json& z, double qx, double qy) {
  auto column = [&](size_t ix) {
    std::vector<double> along_y = numbers(z[ix]);
    return interp1(y, along_y, qy);
  };
  std::vector<double> at_qy(x.size());
  for (size_t ix = 0; ix < x.size(); ++ix) at_qy[ix] = column(ix);
  return interp1(x, at_qy, qx);
}

struct Budget {  // J over the mission
  double fuel = 0, wheel = 0, gearbox = 0, brakes = 0, e_machine = 0, battery_ohmic = 0, accessories = 0, engine = 0,
         battery_stored = 0;
  double rhs() const {
    return wheel + gearbox + brakes + e_machine + battery_ohmic + accessories + engine + battery_stored;
  }
};

class MissionEnergyBalance : public testing::ScratchDirTest {
 protected:
  MissionEnergyBalance() : ScratchDirTest("hevdp_energy") {}

  void check(const std::string& options) {
    const fs::path out = dir / "run";
    const testing::ProgramRun run = testing::run_hevdp("", "solve --backend cpu -q " + options + " --out " + out.string(), dir);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const Columns t = read_trajectory(out / "trajectory.csv");
    std::ifstream vin(out / "vehicle.json"), sin(out / "summary.json");
    const json v = json::parse(vin), summary = json::parse(sin);
    const double dt = summary["mission"]["dt_s"].get<double>();
    ASSERT_EQ(t.rows, static_cast<size_t>(summary["duration_s"].get<double>() / dt));

    const json& body = v["body"];
    const double m = body["mass_kg"], f0 = body["road_load_f0_N"], f1 = body["road_load_f1_N_per_mps"],
                 f2 = body["road_load_f2_N_per_mps2"], r = body["wheel_radius_m"];
    const double final_drive = v["transmission"]["final_drive_ratio"];
    const std::vector<double> gear_ratio = numbers(v["transmission"]["gear_ratios"]);
    const std::vector<double> gear_eta = numbers(v["transmission"]["gear_efficiencies"]);
    const json& fuel_map = v["engine"]["fuel_rate"];
    const std::vector<double> fuel_w = numbers(fuel_map["speed_rad_s"]), fuel_T = numbers(fuel_map["torque_Nm"]);
    const double lhv_J_per_g = v["engine"]["fuel_lower_heating_value_MJ_per_kg"].get<double>() * 1e3;
    const json& eta_map = v["e_machine"]["efficiency"];
    const std::vector<double> eta_w = numbers(eta_map["speed_rad_s"]), eta_T = numbers(eta_map["torque_Nm"]);
    const json& battery = v["battery"];
    const std::vector<double> ocv_soc = numbers(battery["open_circuit_voltage"]["soc"]),
                              ocv_V = numbers(battery["open_circuit_voltage"]["voltage_V"]),
                              r0_soc = numbers(battery["internal_resistance"]["soc"]),
                              r0_ohm = numbers(battery["internal_resistance"]["resistance_ohm"]);
    const double accessory_W = battery["accessory_power_W"], capacity_As = battery["capacity_Ah"].get<double>() * 3600;

    Budget b;
    double worst_step = 0, soc_worst_step = 0, charge_change = 0;
    int friction_steps = 0, engine_steps = 0, regen_steps = 0;
    for (size_t k = 0; k < t.rows; ++k) {
      const double speed = t["speed_kmh"][k] / 3.6, accel = t["accel_mps2"][k];
      const int gear = static_cast<int>(t["gear"][k]) - 1;
      const double force = (speed > 0 ? f0 + f1 * speed + f2 * speed * speed : 0.0) + m * accel;
      const double wheel_W = force * speed;
      const double eta = gear_eta.at(gear);
      const double gearbox_in_W = wheel_W > 0 ? wheel_W / eta : wheel_W * eta;
      const double gearbox_speed = speed / r * final_drive * gear_ratio.at(gear);

      const double engine_W = t["engine_torque_Nm"][k] * t["engine_speed_rad_s"][k];
      const double em_torque = t["em_torque_Nm"][k], em_W = em_torque * t["em_speed_rad_s"][k];
      const double friction_W = t["friction_brake_torque_Nm"][k] * gearbox_speed;  // <= 0
      double fuel_g_s = 0;
      if (t["engine_on"][k] != 0) {
        fuel_g_s = interp2(fuel_w, fuel_T, fuel_map["fuel_rate_g_s"], t["engine_speed_rad_s"][k], t["engine_torque_Nm"][k]);
        ++engine_steps;
      }
      double em_electric_W = 0;
      if (em_torque != 0) {
        const double e = interp2(eta_w, eta_T, eta_map["efficiency"], t["em_speed_rad_s"][k], em_torque);
        em_electric_W = em_torque > 0 ? em_W / e : em_W * e;
        if (em_torque < 0) ++regen_steps;
      }
      if (friction_W < 0) ++friction_steps;
      const double soc = t["soc"][k], current = t["battery_current_A"][k];
      const double v_oc = interp1(ocv_soc, ocv_V, soc), r0 = interp1(r0_soc, r0_ohm, soc);

      const double terms[] = {
          wheel_W,
          gearbox_in_W - wheel_W,                     // gearbox loss
          -friction_W,                                // friction brakes
          em_electric_W - em_W,                       // e-machine loss
          r0 * current * current,                     // battery ohmic loss
          accessory_W,                                // accessories
          fuel_g_s * lhv_J_per_g - engine_W,          // engine loss
          -v_oc * current,                            // change of the energy stored in the cells
      };
      double rhs = 0, scale = 0;
      for (double x : terms) rhs += x * dt, scale += std::abs(x) * dt;
      const double fuel_J = t["fuel_rate_g_s"][k] * lhv_J_per_g * dt;
      scale += fuel_J;
      if (scale > 0) worst_step = std::max(worst_step, std::abs(fuel_J - rhs) / scale);
      EXPECT_LE(std::abs(fuel_J - rhs), 1e-9 * scale) << "t = " << t["time_s"][k] << " s";

      b.fuel += fuel_J;
      b.wheel += terms[0] * dt, b.gearbox += terms[1] * dt, b.brakes += terms[2] * dt, b.e_machine += terms[3] * dt;
      b.battery_ohmic += terms[4] * dt, b.accessories += terms[5] * dt, b.engine += terms[6] * dt;
      b.battery_stored += terms[7] * dt;

      const double soc_next = k + 1 < t.rows ? t["soc"][k + 1] : summary["soc_final"].get<double>();
      const double expected_change = -current * dt / capacity_As;
      soc_worst_step = std::max(soc_worst_step, std::abs(soc_next - soc - expected_change));
      EXPECT_NEAR(soc_next - soc, expected_change, 1e-15) << "t = " << t["time_s"][k] << " s";
      charge_change += expected_change;
    }
    const double soc_change = summary["soc_final"].get<double>() - summary["soc_initial"].get<double>();
    EXPECT_NEAR(soc_change, charge_change, 1e-12);
    EXPECT_EQ(t["soc"][0], summary["soc_initial"].get<double>());

    EXPECT_NEAR(b.rhs(), b.fuel, 1e-9 * b.fuel);
    EXPECT_NEAR(b.fuel / lhv_J_per_g, summary["fuel_g"].get<double>(), 1e-12 * summary["fuel_g"].get<double>());
    // The balance covered every path: engine, regeneration and friction braking.
    EXPECT_GT(engine_steps, 0);
    EXPECT_GT(regen_steps, 0);
    EXPECT_GT(friction_steps, 0);
    std::cout << fmt::format(
        "{}: fuel {:.4f} MJ = wheel {:.4f} + gearbox {:.4f} + brakes {:.4f} + e-machine {:.4f} + battery ohmic {:.4f} "
        "+ accessories {:.4f} + engine {:.4f} + battery stored {:.6f} MJ; relative residual {:.2e} (mission), "
        "{:.2e} (worst step); worst soc step residual {:.2e}\n",
        options.empty() ? "default" : options, b.fuel / 1e6, b.wheel / 1e6, b.gearbox / 1e6, b.brakes / 1e6,
        b.e_machine / 1e6, b.battery_ohmic / 1e6, b.accessories / 1e6, b.engine / 1e6, b.battery_stored / 1e6,
        std::abs(b.rhs() - b.fuel) / b.fuel, worst_step, soc_worst_step);
  }
};

TEST_F(MissionEnergyBalance, DefaultMissionClosesFromTheTrajectory) { check(""); }

TEST_F(MissionEnergyBalance, ParametricVehicleWithPenaltiesCloses) {
  check("--vehicle p2-table1-parametric --gear-penalty 0.5 --start-penalty 3 --reserve-penalty 2");
}

}  // namespace
}  // namespace hevdp
