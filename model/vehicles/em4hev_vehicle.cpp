// Scaling rules (the data set's README, from its scaleVehData.m):
//   engine to power P: k = P / 56 kW; full-load torque x k; fuel map torque
//     axis x k and fuel rates x k (so BSFC at the scaled points is unchanged);
//   e-machine: torque limits x k; efficiency map torque axis x k;
//   battery: cells in parallel x p (capacity x p, resistance / p, currents x p),
//     cells in series x s (OCV and resistance x s).
// Everything else is a choice, recorded in the vehicle's assumptions.
#include "model/vehicles/em4hev_vehicle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "host/input_error.hpp"
#include "model/files/numeric_csv.hpp"
#include "model/vehicles/table1_chassis.hpp"

namespace hevdp {
namespace {

// Table 1's ratings.
constexpr double kEngineRatedPower_W = 52e3;
constexpr double kEngineDisplacement_l = 0.9;
constexpr double kBatteryCapacity_Ah = 5.3;
constexpr double kBatteryNominalVoltage_V = 295.0;
constexpr double kEmPowerCapStep_rad_s = 10.0;

class DataSet {
 public:
  explicit DataSet(std::string dir) : dir_(std::move(dir)) {
    const std::string path = dir_ + "/scalars.json";
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open file");
    try {
      scalars_ = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(path + ": " + e.what());
    }
  }

  double scalar(const std::string& key) const {
    const auto it = scalars_.find(key);
    if (it == scalars_.end() || !it->is_number())
      throw InputError(dir_ + "/scalars.json: scalar '" + key + "' missing or not a number");
    return it->get<double>();
  }

  // file: x_column,y_column.
  Curve curve(const std::string& file, const std::string& x_column, const std::string& y_column) const {
    const auto rows = read_numeric_csv(dir_ + "/" + file, {x_column, y_column});
    Curve c;
    c.x.resize(static_cast<Eigen::Index>(rows.size()));
    c.y.resize(c.x.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      c.x[static_cast<Eigen::Index>(i)] = rows[i][0];
      c.y[static_cast<Eigen::Index>(i)] = rows[i][1];
    }
    return c;
  }

  // file: speed_rad_s,torque_Nm,value_column in long form, speed-major, a full rectangle.
  Map map(const std::string& file, const std::string& value_column) const {
    const std::string path = dir_ + "/" + file;
    const auto rows = read_numeric_csv(path, {"speed_rad_s", "torque_Nm", value_column});
    size_t n_torques = 1;
    while (n_torques < rows.size() && rows[n_torques][0] == rows[0][0]) ++n_torques;
    if (rows.size() % n_torques != 0)
      throw InputError(fmt::format("{}: {} rows are not whole speeds of {} torques", path, rows.size(), n_torques));
    Map m;
    m.x.resize(static_cast<Eigen::Index>(rows.size() / n_torques));
    m.y.resize(static_cast<Eigen::Index>(n_torques));
    m.z.resize(m.x.size(), m.y.size());
    for (size_t r = 0; r < rows.size(); ++r) {
      const auto i = static_cast<Eigen::Index>(r / n_torques), j = static_cast<Eigen::Index>(r % n_torques);
      if (j == 0) m.x[i] = rows[r][0];
      if (i == 0) m.y[j] = rows[r][1];
      if (rows[r][0] != m.x[i] || rows[r][1] != m.y[j])
        throw csv_error_at(path, static_cast<unsigned>(r + 2), "not on the speed x torque rectangle of the first rows");
      m.z(i, j) = rows[r][2];
    }
    return m;
  }

 private:
  std::string dir_;
  nlohmann::json scalars_;
};

// Linear extrapolation through (x0, y0), (x1, y1) to x, as the data set's own
// interpolants do beyond their grids.
double extrapolate(double x0, double y0, double x1, double y1, double x) { return y0 + (x - x0) / (x1 - x0) * (y1 - y0); }

// The fuel map from 0 Nm: the data starts at 3.5 Nm (3.3 Nm scaled); the
// column at 0 Nm extrapolates the first two linearly, floored at 0 g/s.
Map with_zero_torque_column(const Map& m) {
  Map out;
  out.x = m.x;
  out.y.resize(m.y.size() + 1);
  out.y << 0.0, m.y;
  out.z.resize(m.z.rows(), m.z.cols() + 1);
  for (Eigen::Index i = 0; i < m.z.rows(); ++i) {
    out.z(i, 0) = std::max(0.0, extrapolate(m.y[0], m.z(i, 0), m.y[1], m.z(i, 1), 0.0));
    out.z.row(i).tail(m.z.cols()) = m.z.row(i);
  }
  return out;
}

// A soc curve extended to soc 0 and 1 (the data covers 0.1-0.9) by linear
// extrapolation of its end segments.
Curve over_whole_soc_range(const Curve& c) {
  const Eigen::Index n = c.x.size();
  Curve out;
  out.x.resize(n + 2);
  out.y.resize(n + 2);
  out.x << 0.0, c.x, 1.0;
  out.y << extrapolate(c.x[0], c.y[0], c.x[1], c.y[1], 0.0), c.y,
      extrapolate(c.x[n - 2], c.y[n - 2], c.x[n - 1], c.y[n - 1], 1.0);
  return out;
}

// min(k T(w), P / w) for a motoring limit (sign 1) or max(k T(w), -P / w) for a
// generating one (sign -1). The data's speeds, plus the corner speed P / T_max
// and every 10 rad/s above it, so that the solver's linear interpolation
// follows the hyperbola to 0.1 % (its chord overshoots P by (dw)^2 / (4 w1 w2)).
Curve capped_torque_limit(const Curve& data, double k, double power_W, double sign) {
  const double corner = power_W / kTable1EmMaxTorque_Nm;
  std::vector<double> speeds(data.x.data(), data.x.data() + data.x.size());
  for (double w = corner; w < data.x[data.x.size() - 1]; w += kEmPowerCapStep_rad_s) speeds.push_back(w);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
  Curve c;
  c.x = Eigen::Map<Eigen::VectorXd>(speeds.data(), static_cast<Eigen::Index>(speeds.size()));
  c.y.resize(c.x.size());
  for (Eigen::Index i = 0; i < c.x.size(); ++i) {
    const double w = c.x[i];
    Eigen::Index s = 0;
    while (s + 2 < data.x.size() && data.x[s + 1] <= w) ++s;
    const double scaled = k * sign * extrapolate(data.x[s], data.y[s], data.x[s + 1], data.y[s + 1], w);
    c.y[i] = sign * (w > 0 ? std::min(scaled, power_W / w) : scaled);
  }
  return c;
}

Engine make_engine(const DataSet& d, double k) {
  Engine e;
  e.displacement_l = kEngineDisplacement_l;
  e.speed_min_rad_s = d.scalar("eng.idleSpd");
  e.speed_max_rad_s = d.scalar("eng.maxSpd");
  e.torque_max_Nm = d.curve("eng_maxTrq.csv", "speed_rad_s", "torque_max_Nm");
  e.torque_max_Nm.y *= k;
  Map fuel = d.map("eng_fuelMap.csv", "fuel_rate_g_s");
  fuel.y *= k;
  fuel.z *= k;
  e.fuel_rate_g_s = with_zero_torque_column(fuel);
  e.fuel_density_kg_per_l = d.scalar("eng.fuelDensity");
  e.fuel_lower_heating_value_MJ_per_kg = d.scalar("eng.fuelLHV") / 1e6;
  return e;
}

EMachine make_e_machine(const DataSet& d, double k) {
  EMachine m;
  m.coupler_ratio = 1.0;
  m.speed_max_rad_s = d.scalar("mot.maxSpd");
  m.torque_max_Nm = capped_torque_limit(d.curve("mot_maxTrq.csv", "speed_rad_s", "torque_max_Nm"), k, kTable1EmRatedPower_W, 1);
  m.torque_min_Nm = capped_torque_limit(d.curve("mot_minTrq.csv", "speed_rad_s", "torque_min_Nm"), k, kTable1EmRatedPower_W, -1);
  m.efficiency = d.map("mot_effMap.csv", "efficiency");
  m.efficiency.y *= k;
  return m;
}

Battery make_battery(const DataSet& d, double parallel, double series) {
  Battery b;
  b.capacity_Ah = kBatteryCapacity_Ah;
  b.nominal_voltage_V = kBatteryNominalVoltage_V;
  b.open_circuit_voltage_V = over_whole_soc_range(d.curve("batt_ocv.csv", "soc", "voltage_V"));
  b.open_circuit_voltage_V.y *= series;
  b.internal_resistance_ohm = over_whole_soc_range(d.curve("batt_eqRes.csv", "soc", "resistance_ohm"));
  b.internal_resistance_ohm.y *= series / parallel;
  b.current_max_A = d.scalar("batt.maxCurr") * parallel;
  b.current_min_A = d.scalar("batt.minCurr") * parallel;
  b.accessory_power_W = kTable1AccessoryPower_W;
  return b;
}

}  // namespace

Vehicle em4hev_table1_vehicle(const std::string& data_dir) {
  const DataSet d(data_dir);
  const double engine_k = kEngineRatedPower_W / d.scalar("eng.maxPwr");
  const Curve em_data_max = d.curve("mot_maxTrq.csv", "speed_rad_s", "torque_max_Nm");
  const double em_k = kTable1EmMaxTorque_Nm / em_data_max.y.maxCoeff();
  const double data_voltage_V = d.scalar("batt.nomEnergy") / d.scalar("batt.nomCap");
  const double parallel = kBatteryCapacity_Ah / d.scalar("batt.nomCap");
  const double series = kBatteryNominalVoltage_V / data_voltage_V;

  Vehicle v = table1_chassis();
  v.name = "p2-table1-em4hev";
  v.description =
      "p2 parallel hybrid of Miretti & Misul (Table 1) with the EM4HEV lab vehicle's component maps scaled to "
      "Table 1's ratings";
  v.engine = make_engine(d, engine_k);
  v.e_machine = make_e_machine(d, em_k);
  v.battery = make_battery(d, parallel, series);
  const Battery& b = v.battery;
  v.assumptions.insert(
      v.assumptions.end(),
      {
          {"engine_maps",
           fmt::format("EM4HEV engine ({:.0f} kW, {:.2f} l) scaled by the data set's rule to 52 kW: k = {:.4f} on "
                       "full-load torque, the fuel map's torque axis and its fuel rates; speed axis unchanged; "
                       "peak torque {:.1f} Nm (Table 1: 85 Nm)",
                       d.scalar("eng.maxPwr") / 1e3, d.scalar("eng.displacement") * 1e3, engine_k,
                       v.engine.torque_max_Nm.y.maxCoeff())},
          {"engine_displacement",
           fmt::format("0.9 l (Table 1; informative only: the maps, scaled by k, are those of a {:.2f} l engine)",
                       d.scalar("eng.displacement") * 1e3 * engine_k)},
          {"engine_speed_range",
           fmt::format("{:.0f}-{:.0f} rpm, the data set's idle and top speed; the engine is on only when the gearbox "
                       "input turns in this range (no clutch slip)",
                       v.engine.speed_min_rad_s * 30 / 3.14159265358979323846,
                       v.engine.speed_max_rad_s * 30 / 3.14159265358979323846)},
          {"engine_fuel_map_at_zero_torque",
           "the data starts at 3.5 Nm; a 0 Nm column extrapolates the first two linearly (as the data set's "
           "interpolants do), floored at 0 g/s"},
          {"fuel", fmt::format("the data set's: LHV {} MJ/kg, {} kg/l", v.engine.fuel_lower_heating_value_MJ_per_kg,
                               v.engine.fuel_density_kg_per_l)},
          {"coupler_ratio", "1 (e-machine on the gearbox input shaft)"},
          {"e_machine_scaling",
           fmt::format("the data set's rule with k = 200 Nm / {:.0f} Nm = {:.4f} (torque limits and the efficiency "
                       "map's torque axis; speed axis and efficiencies unchanged), which alone would give {:.1f} kW; "
                       "Table 1's 30 kW is met by capping the limits at 30 kW / w (200 Nm up to 150 rad/s; tabulated every 10 rad/s above)",
                       em_data_max.y.maxCoeff(), em_k, em_k * d.scalar("mot.maxPwr") / 1e3)},
          {"e_machine_speed_max", fmt::format("{:.0f} rad/s, the data set's", v.e_machine.speed_max_rad_s)},
          {"battery_cells",
           fmt::format("the data set's pack ({:.2f} Ah, {:.1f} V = {:.0f} Wh / capacity) with {:.4f} x the cells in "
                       "parallel (5.3 Ah) and {:.4f} x in series (295 V): OCV x series, resistance x series / "
                       "parallel",
                       d.scalar("batt.nomCap"), data_voltage_V, d.scalar("batt.nomEnergy"), parallel, series)},
          {"battery_soc_range",
           "the data covers soc 0.1-0.9; the OCV and resistance at soc 0 and 1 extrapolate the end segments linearly"},
          {"battery_current_limits",
           fmt::format("the data set's +/-{:.2f} A x parallel = {:+.1f} / {:+.1f} A", d.scalar("batt.maxCurr"),
                       b.current_max_A, b.current_min_A)},
          {"battery_power_limits",
           "not a separate limit: the data set's power tables are its current limits at the terminal voltage "
           "((v_oc - R i) i at i = +/-101.25 A), which the current limits already impose"},
      });
  return v;
}

}  // namespace hevdp
