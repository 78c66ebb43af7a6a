#include "model/vehicles/vehicle_io.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

#include "host/atomic_write.hpp"
#include "host/input_error.hpp"
#include "model/files/input_file.hpp"
#include "model/p2/p2_gear_slots.hpp"  // kP2MaxGears: the parameter layout has that many gear slots

namespace hevdp {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Notes = std::vector<std::pair<std::string, std::string>>;

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& what) {
  if (path.empty()) throw InputError(fmt::format("{}: {}", source, what));
  throw InputError(fmt::format("{}: field '{}': {}", source, path, what));
}

std::string member_path(const std::string& object, const std::string& key) {
  return object.empty() ? key : object + "." + key;
}

std::string element_path(const std::string& array, Eigen::Index i) { return fmt::format("{}[{}]", array, i); }

std::string count_mismatch(Eigen::Index got, Eigen::Index expected, const char* what, const char* as_many_as) {
  return fmt::format("expected {} {} (as many as {}), got {}", expected, what, as_many_as, got);
}

std::string describe(const Vehicle& vehicle) { return fmt::format("vehicle '{}'", vehicle.name); }

// ---------------------------------------------------------------------------
// The schema

// What a value must satisfy besides being finite.
struct Requirement {
  const char* text;
  bool (*holds)(double);
};
constexpr Requirement kAny{"finite", [](double) { return true; }};
constexpr Requirement kPositive{"> 0", [](double v) { return v > 0; }};
constexpr Requirement kNegative{"< 0", [](double v) { return v < 0; }};
constexpr Requirement kNonNegative{">= 0", [](double v) { return v >= 0; }};
constexpr Requirement kNonPositive{"<= 0", [](double v) { return v <= 0; }};
constexpr Requirement kFraction{"in (0, 1]", [](double v) { return v > 0 && v <= 1; }};

enum class Presence { kRequired, kOptional };

// Key names inside a curve or map object; also the CSV column headers.
struct CurveKeys {
  const char* x;
  const char* y;
};
struct MapKeys {
  const char* x;
  const char* y;
  const char* z;
};
constexpr CurveKeys kTorqueCurve{"speed_rad_s", "torque_Nm"};
constexpr CurveKeys kOcvCurve{"soc", "voltage_V"};
constexpr CurveKeys kResistanceCurve{"soc", "resistance_ohm"};
constexpr MapKeys kFuelMap{"speed_rad_s", "torque_Nm", "fuel_rate_g_s"};
constexpr MapKeys kEfficiencyMap{"speed_rad_s", "torque_Nm", "efficiency"};

// The schema, written once and walked by the reader, the writer, the validator
// and the key collector, so that they cannot disagree on a key. V is Vehicle
// (reading) or const Vehicle. Checks that involve more than one field are in
// Validator::check_consistency.
template <class Io, class V>
void walk_schema(Io& io, V& v) {
  io.text("name", v.name, Presence::kRequired);
  io.text("description", v.description, Presence::kOptional);
  io.notes("assumptions", v.assumptions);
  io.object("body", [&] {
    auto& b = v.body;
    io.number("mass_kg", b.mass_kg, kPositive);
    // The road load resists motion: f0 and f2 >= 0; f1 may be negative (a
    // coast-down fit's often is) as long as f0 + f1 v + f2 v^2 stays >= 0
    // (Validator::check_consistency).
    io.number("road_load_f0_N", b.road_load_f0_N, kNonNegative);
    io.number("road_load_f1_N_per_mps", b.road_load_f1_N_per_mps, kAny);
    io.number("road_load_f2_N_per_mps2", b.road_load_f2_N_per_mps2, kNonNegative);
    io.number("wheel_radius_m", b.wheel_radius_m, kPositive);
  });
  io.object("transmission", [&] {
    auto& t = v.transmission;
    io.number("final_drive_ratio", t.final_drive_ratio, kPositive);
    io.numbers("gear_ratios", t.gear_ratios, kPositive);
    io.numbers("gear_efficiencies", t.gear_efficiencies, kFraction);
  });
  io.object("engine", [&] {
    auto& e = v.engine;
    io.number("displacement_l", e.displacement_l, kPositive);  // informative only, yet no engine has none
    io.number("speed_min_rad_s", e.speed_min_rad_s, kPositive);
    io.number("speed_max_rad_s", e.speed_max_rad_s, kPositive);
    io.number("fuel_density_kg_per_l", e.fuel_density_kg_per_l, kPositive);  // divides grams into litres
    io.number("fuel_lower_heating_value_MJ_per_kg", e.fuel_lower_heating_value_MJ_per_kg, kPositive);  // informative only
    io.curve("torque_max", kTorqueCurve, e.torque_max_Nm, kNonNegative);
    io.map("fuel_rate", kFuelMap, e.fuel_rate_g_s, kNonNegative);
  });
  io.object("e_machine", [&] {
    auto& m = v.e_machine;
    io.number("coupler_ratio", m.coupler_ratio, kPositive);
    io.number("speed_max_rad_s", m.speed_max_rad_s, kPositive);
    io.curve("torque_max", kTorqueCurve, m.torque_max_Nm, kNonNegative);
    io.curve("torque_min", kTorqueCurve, m.torque_min_Nm, kNonPositive);
    io.map("efficiency", kEfficiencyMap, m.efficiency, kFraction);
  });
  io.object("battery", [&] {
    auto& b = v.battery;
    io.number("capacity_Ah", b.capacity_Ah, kPositive);
    io.number("nominal_voltage_V", b.nominal_voltage_V, kPositive);  // the ECMS's soc-to-energy factor
    io.number("current_max_A", b.current_max_A, kPositive);
    io.number("current_min_A", b.current_min_A, kNegative);
    // A load: a negative one would be free charge.
    io.number("accessory_power_W", b.accessory_power_W, kNonNegative, Presence::kOptional);
    io.curve("open_circuit_voltage", kOcvCurve, b.open_circuit_voltage_V, kPositive);
    io.curve("internal_resistance", kResistanceCurve, b.internal_resistance_ohm, kPositive);
  });
}

// The JSON path of the object being walked.
class PathWalker {
 protected:
  std::string at(const std::string& key) const { return member_path(path_, key); }

  template <class F>
  void nested(const char* key, F&& body) {
    std::string outer = std::exchange(path_, at(key));
    body();
    path_ = std::move(outer);
  }

  std::string path_;
};

// The keys each object may hold, by object path.
class KeyCollector : PathWalker {
 public:
  std::map<std::string, std::vector<std::string>> keys;

  void text(const char* key, const std::string&, Presence) { add(key); }
  void notes(const char* key, const Notes&) { add(key); }
  void number(const char* key, double, Requirement, Presence = Presence::kRequired) { add(key); }
  void numbers(const char* key, const std::vector<double>&, Requirement) { add(key); }
  void curve(const char* key, CurveKeys k, const Curve&, Requirement) {
    object(key, [&] {
      add(k.x);
      add(k.y);
    });
  }
  void map(const char* key, MapKeys k, const Map&, Requirement) {
    object(key, [&] {
      add(k.x);
      add(k.y);
      add(k.z);
    });
  }
  template <class F>
  void object(const char* key, F&& body) {
    add(key);
    nested(key, body);
  }

 private:
  void add(const char* key) { keys[path_].push_back(key); }
};

const std::map<std::string, std::vector<std::string>>& schema_keys() {
  static const auto keys = [] {
    KeyCollector collector;
    const Vehicle dummy;
    walk_schema(collector, dummy);
    return collector.keys;
  }();
  return keys;
}

// ---------------------------------------------------------------------------
// Reading: presence and types. The values themselves are the Validator's, so
// that a hand-built Vehicle is held to the same rules.

class VehicleReader : PathWalker {
 public:
  VehicleReader(const Json& root, std::string source) : source_(std::move(source)), node_(&root) {
    if (!root.is_object()) fail(source_, "", fmt::format("expected a JSON object at the top level, got {}", root.type_name()));
    reject_unknown_keys();
  }

  void text(const char* key, std::string& out, Presence presence) {
    if (const Json* j = member(key, presence)) out = expect(*j, at(key), Json::value_t::string, "a string").get<std::string>();
  }

  void notes(const char* key, Notes& out) {
    const Json* j = member(key, Presence::kOptional);
    if (!j) return;
    const std::string path = at(key);
    out.clear();
    for (const auto& item : expect(*j, path, Json::value_t::object, "an object").items()) {
      const Json& value = expect(item.value(), member_path(path, item.key()), Json::value_t::string, "a string");
      out.emplace_back(item.key(), value.get<std::string>());
    }
  }

  void number(const char* key, double& out, Requirement, Presence presence = Presence::kRequired) {
    if (const Json* j = member(key, presence)) out = as_number(*j, at(key));
  }

  void numbers(const char* key, std::vector<double>& out, Requirement) { out = required_numbers(key); }

  void curve(const char* key, CurveKeys keys, Curve& out, Requirement) {
    object(key, [&] {
      out.x = to_eigen(required_numbers(keys.x));
      out.y = to_eigen(required_numbers(keys.y));
    });
  }

  void map(const char* key, MapKeys keys, Map& out, Requirement) {
    object(key, [&] {
      out.x = to_eigen(required_numbers(keys.x));
      out.y = to_eigen(required_numbers(keys.y));
      const std::string path = at(keys.z);
      const Json& rows = expect(*member(keys.z, Presence::kRequired), path, Json::value_t::array, "an array");
      out.z.resize(static_cast<Eigen::Index>(rows.size()), out.y.size());
      for (Eigen::Index i = 0; i < out.z.rows(); ++i) {
        const std::string row_path = element_path(path, i);
        const std::vector<double> row = as_numbers(rows[static_cast<std::size_t>(i)], row_path);
        // A matrix cannot hold ragged rows, so their length is checked here;
        // the row count is left to the Validator.
        const auto n = static_cast<Eigen::Index>(row.size());
        if (n != out.y.size()) fail(source_, row_path, count_mismatch(n, out.y.size(), "values", keys.y));
        out.z.row(i) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), n);
      }
    });
  }

  template <class F>
  void object(const char* key, F&& body) {
    const Json& node = expect(*member(key, Presence::kRequired), at(key), Json::value_t::object, "an object");
    const Json* outer = std::exchange(node_, &node);
    nested(key, [&] {
      // Before reading, so that a misspelt key is reported as such rather
      // than as the required key it was meant to be.
      reject_unknown_keys();
      body();
    });
    node_ = outer;
  }

 private:
  void reject_unknown_keys() const {
    const std::vector<std::string>& allowed = schema_keys().at(path_);
    for (const auto& item : node_->items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
        fail(source_, at(item.key()), fmt::format("unknown key (expected one of: {})", fmt::join(allowed, ", ")));
    }
  }

  // Null when an optional key is absent.
  const Json* member(const char* key, Presence presence) const {
    const auto it = node_->find(key);
    if (it != node_->end()) return &*it;
    if (presence == Presence::kRequired) fail(source_, at(key), "missing");
    return nullptr;
  }

  const Json& expect(const Json& j, const std::string& path, Json::value_t type, const char* expected) const {
    if (j.type() != type) fail(source_, path, fmt::format("expected {}, got {}", expected, j.type_name()));
    return j;
  }

  // is_number() is false for booleans, which is the point.
  double as_number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(source_, path, fmt::format("expected a number, got {}", j.type_name()));
    return j.get<double>();
  }

  std::vector<double> as_numbers(const Json& j, const std::string& path) const {
    const Json& array = expect(j, path, Json::value_t::array, "an array");
    std::vector<double> values;
    values.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i)
      values.push_back(as_number(array[i], element_path(path, static_cast<Eigen::Index>(i))));
    return values;
  }

  std::vector<double> required_numbers(const char* key) const {
    return as_numbers(*member(key, Presence::kRequired), at(key));
  }

  static Eigen::VectorXd to_eigen(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }

  std::string source_;
  const Json* node_;
};

// ---------------------------------------------------------------------------
// Writing

class Writer {
 public:
  explicit Writer(Json& root) : node_(&root) {}

  void text(const char* key, const std::string& value, Presence) { (*node_)[key] = value; }

  void notes(const char* key, const Notes& notes) {
    Json& out = (*node_)[key] = Json::object();
    for (const auto& [name, value] : notes) out[name] = value;
  }

  void number(const char* key, double value, Requirement, Presence = Presence::kRequired) { (*node_)[key] = value; }

  void numbers(const char* key, const std::vector<double>& values, Requirement) { (*node_)[key] = values; }

  void curve(const char* key, CurveKeys keys, const Curve& c, Requirement) {
    object(key, [&] {
      put(keys.x, c.x);
      put(keys.y, c.y);
    });
  }

  void map(const char* key, MapKeys keys, const Map& m, Requirement) {
    object(key, [&] {
      put(keys.x, m.x);
      put(keys.y, m.y);
      Json& rows = (*node_)[keys.z] = Json::array();
      for (Eigen::Index i = 0; i < m.z.rows(); ++i) {
        Json& row = rows.emplace_back(Json::array());
        for (Eigen::Index j = 0; j < m.z.cols(); ++j) row.push_back(m.z(i, j));
      }
    });
  }

  template <class F>
  void object(const char* key, F&& body) {
    Json* outer = std::exchange(node_, &((*node_)[key] = Json::object()));
    body();
    node_ = outer;
  }

 private:
  void put(const char* key, const Eigen::VectorXd& v) { (*node_)[key] = std::vector<double>(v.data(), v.data() + v.size()); }

  Json* node_;
};

// ---------------------------------------------------------------------------
// Validating

struct Range {
  double lo;
  double hi;
  std::string meaning;
};

class Validator : PathWalker {
 public:
  explicit Validator(std::string source) : source_(std::move(source)) {}

  void text(const char*, const std::string&, Presence) {}

  void notes(const char* key, const Notes& notes) const {
    // A JSON object holds each name once: a repeated one would be lost on saving.
    for (auto it = notes.begin(); it != notes.end(); ++it) {
      if (std::any_of(notes.begin(), it, [&](const auto& earlier) { return earlier.first == it->first; }))
        fail(source_, member_path(at(key), it->first), "assumption named twice");
    }
  }

  void number(const char* key, double value, Requirement r, Presence = Presence::kRequired) const {
    check_value(at(key), value, r);
  }

  void numbers(const char* key, const std::vector<double>& values, Requirement r) const {
    check_values(at(key), Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())), r);
  }

  void curve(const char* key, CurveKeys keys, const Curve& c, Requirement r) {
    object(key, [&] {
      check_grid(at(keys.x), c.x);
      check_count(at(keys.y), c.y.size(), c.x.size(), "values", keys.x);
      check_values(at(keys.y), c.y, r);
    });
  }

  void map(const char* key, MapKeys keys, const Map& m, Requirement r) {
    object(key, [&] {
      check_grid(at(keys.x), m.x);
      check_grid(at(keys.y), m.y);
      const std::string z = at(keys.z);
      check_count(z, m.z.rows(), m.x.size(), "rows", keys.x);
      check_count(z, m.z.cols(), m.y.size(), "values per row", keys.y);
      for (Eigen::Index i = 0; i < m.z.rows(); ++i) check_values(element_path(z, i), m.z.row(i).transpose(), r);
    });
  }

  template <class F>
  void object(const char* key, F&& body) {
    nested(key, body);
  }

  // Runs after the walk, which has checked that every curve has as many
  // values as its grid has points (at least 2), so min and max are defined.
  void check_consistency(const Vehicle& v) const {
    check_road_load(v.body);
    const Transmission& t = v.transmission;
    const auto n_gears = static_cast<Eigen::Index>(t.gear_ratios.size());
    if (n_gears < 1 || n_gears > kP2MaxGears)
      fail(source_, "transmission.gear_ratios", fmt::format("expected 1 to {} gears, got {}", kP2MaxGears, n_gears));
    check_count("transmission.gear_efficiencies", static_cast<Eigen::Index>(t.gear_efficiencies.size()), n_gears,
                "values", "gear_ratios");

    const Engine& e = v.engine;
    if (!(e.speed_min_rad_s < e.speed_max_rad_s))
      fail(source_, "engine.speed_min_rad_s",
           fmt::format("must be below engine.speed_max_rad_s = {}, got {}", e.speed_max_rad_s, e.speed_min_rad_s));
    const Range engine_speeds{e.speed_min_rad_s, e.speed_max_rad_s, "engine.speed_min_rad_s to engine.speed_max_rad_s"};
    check_covers("engine.torque_max.speed_rad_s", e.torque_max_Nm.x, engine_speeds);
    check_covers("engine.fuel_rate.speed_rad_s", e.fuel_rate_g_s.x, engine_speeds);
    check_covers("engine.fuel_rate.torque_Nm", e.fuel_rate_g_s.y,
                 {0, e.torque_max_Nm.y.maxCoeff(), "0 to the largest engine.torque_max.torque_Nm"});

    const EMachine& m = v.e_machine;
    const Range em_speeds{0, m.speed_max_rad_s, "0 to e_machine.speed_max_rad_s"};
    check_covers("e_machine.torque_max.speed_rad_s", m.torque_max_Nm.x, em_speeds);
    check_covers("e_machine.torque_min.speed_rad_s", m.torque_min_Nm.x, em_speeds);
    check_covers("e_machine.efficiency.speed_rad_s", m.efficiency.x, em_speeds);
    check_covers("e_machine.efficiency.torque_Nm", m.efficiency.y,
                 {m.torque_min_Nm.y.minCoeff(), m.torque_max_Nm.y.maxCoeff(),
                  "the smallest e_machine.torque_min.torque_Nm to the largest e_machine.torque_max.torque_Nm"});

    const Range all_soc{0, 1, "soc 0 to 1"};
    check_covers("battery.open_circuit_voltage.soc", v.battery.open_circuit_voltage_V.x, all_soc);
    check_covers("battery.internal_resistance.soc", v.battery.internal_resistance_ohm.x, all_soc);
  }

 private:
  // f0 + f1 v + f2 v^2 >= 0 at every v >= 0 (f0, f2 >= 0 are checked): with
  // f1 < 0 its minimum, f0 - f1^2 / (4 f2) at v = -f1 / (2 f2), must not be
  // negative, i.e. f1^2 <= 4 f0 f2.
  void check_road_load(const Body& b) const {
    const double f0 = b.road_load_f0_N, f1 = b.road_load_f1_N_per_mps, f2 = b.road_load_f2_N_per_mps2;
    if (f1 >= 0 || f1 * f1 <= 4 * f0 * f2) return;
    const std::string where =
        f2 > 0 ? fmt::format("{} N at {:.4g} m/s", f0 - f1 * f1 / (4 * f2), -f1 / (2 * f2)) : "without bound";
    fail(source_, "body.road_load_f1_N_per_mps",
         fmt::format("{} makes the road load f0 + f1 v + f2 v^2 negative (down to {}): it would push the car; "
                     "a negative f1 needs f1^2 <= 4 f0 f2 (here f0 = {}, f2 = {})",
                     f1, where, f0, f2));
  }

  void check_value(const std::string& path, double value, Requirement r) const {
    if (!std::isfinite(value)) fail(source_, path, fmt::format("expected a finite number, got {}", value));
    if (!r.holds(value)) fail(source_, path, fmt::format("must be {}, got {}", r.text, value));
  }

  void check_values(const std::string& path, const Eigen::Ref<const Eigen::VectorXd>& values, Requirement r) const {
    for (Eigen::Index i = 0; i < values.size(); ++i) check_value(element_path(path, i), values[i], r);
  }

  void check_grid(const std::string& path, const Eigen::VectorXd& grid) const {
    if (grid.size() < 2) fail(source_, path, fmt::format("a grid needs at least 2 points, got {}", grid.size()));
    check_values(path, grid, kAny);
    for (Eigen::Index k = 1; k < grid.size(); ++k) {
      if (!(grid[k] > grid[k - 1]))
        fail(source_, path,
             fmt::format("not a strictly increasing grid at index {} ({} after {})", k, grid[k], grid[k - 1]));
    }
  }

  void check_count(const std::string& path, Eigen::Index got, Eigen::Index expected, const char* what,
                   const char* as_many_as) const {
    if (got != expected) fail(source_, path, count_mismatch(got, expected, what, as_many_as));
  }

  void check_covers(const std::string& path, const Eigen::VectorXd& grid, const Range& range) const {
    const double first = grid[0];
    const double last = grid[grid.size() - 1];
    std::vector<std::string> shortfalls;
    if (first > range.lo) shortfalls.push_back(fmt::format("starts {} too high", first - range.lo));
    if (last < range.hi) shortfalls.push_back(fmt::format("ends {} too low", range.hi - last));
    if (!shortfalls.empty())
      fail(source_, path,
           fmt::format("grid [{}, {}] does not cover [{}, {}] ({}): {}", first, last, range.lo, range.hi,
                       range.meaning, fmt::join(shortfalls, " and ")));
  }

  std::string source_;
};

// ---------------------------------------------------------------------------
// Files

// The built-in vehicle's JSON is 60 kB; maps a hundred times finer still fit.
constexpr std::size_t kMaxVehicleFileBytes = 16u << 20;

struct TextPosition {
  std::size_t line;
  std::size_t column;
};

// nlohmann's byte is the 1-based index of the last byte read (one past the end
// at end of input); line and column are those of that byte, both 1-based.
TextPosition position_of_byte(const std::string& text, std::size_t byte) {
  const std::size_t index = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const auto before = text.begin() + static_cast<std::ptrdiff_t>(index);
  const std::size_t line_start = index == 0 ? std::string::npos : text.rfind('\n', index - 1);
  return {1 + static_cast<std::size_t>(std::count(text.begin(), before, '\n')),
          line_start == std::string::npos ? index + 1 : index - line_start};
}

// nlohmann's message without its "[json.exception.…] parse error at …: " prefix,
// which would repeat (in its own terms) the position we report.
std::string nlohmann_detail(const std::string& what) {
  if (const auto syntax = what.find("syntax error"); syntax != std::string::npos) return what.substr(syntax);
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// fmt's "{}" prints the shortest text that reads back as the same double.
std::string curve_csv(CurveKeys keys, const Curve& c) {
  std::string out = fmt::format("{},{}\n", keys.x, keys.y);
  for (Eigen::Index i = 0; i < c.x.size(); ++i) fmt::format_to(std::back_inserter(out), "{},{}\n", c.x[i], c.y[i]);
  return out;
}

std::string map_csv(MapKeys keys, const Map& m) {
  std::string out = fmt::format("{},{},{}\n", keys.x, keys.y, keys.z);
  for (Eigen::Index i = 0; i < m.x.size(); ++i) {
    for (Eigen::Index j = 0; j < m.y.size(); ++j)
      fmt::format_to(std::back_inserter(out), "{},{},{}\n", m.x[i], m.y[j], m.z(i, j));
  }
  return out;
}

std::string gears_csv(const Transmission& t) {
  std::string out = "gear,ratio,efficiency\n";
  for (std::size_t g = 0; g < t.gear_ratios.size(); ++g)
    fmt::format_to(std::back_inserter(out), "{},{},{}\n", g + 1, t.gear_ratios[g], t.gear_efficiencies[g]);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------

Json vehicle_to_json(const Vehicle& vehicle) {
  Json json = Json::object();
  Writer writer(json);
  walk_schema(writer, vehicle);
  return json;
}

Vehicle vehicle_from_json(const Json& json, const std::string& source_name) {
  Vehicle vehicle;
  VehicleReader reader(json, source_name);
  walk_schema(reader, vehicle);
  validate_vehicle(vehicle, source_name);
  return vehicle;
}

void validate_vehicle(const Vehicle& vehicle, const std::string& source_name) {
  Validator validator(source_name);
  walk_schema(validator, vehicle);
  validator.check_consistency(vehicle);
}

Vehicle load_vehicle_json(const std::string& path) {
  return parse_vehicle_json(read_input_file(path, kMaxVehicleFileBytes, "vehicle JSON"), path);
}

Vehicle parse_vehicle_json(const std::string& text, const std::string& path) {
  Json json;
  try {
    json = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const TextPosition at = position_of_byte(text, e.byte);
    fail(path, "", fmt::format("line {}, column {} (byte {}): {}", at.line, at.column, e.byte, nlohmann_detail(e.what())));
  } catch (const Json::exception& e) {  // e.g. a number too large for a double
    fail(path, "", fmt::format("invalid JSON: {}", nlohmann_detail(e.what())));
  }
  return vehicle_from_json(json, path);
}

std::string vehicle_json_text(const Vehicle& vehicle) { return vehicle_to_json(vehicle).dump(2) + "\n"; }

void save_vehicle_json(const Vehicle& vehicle, const std::string& path) {
  // A file that would not load again is not worth writing.
  validate_vehicle(vehicle, describe(vehicle));
  try {
    write_file_atomically(path, vehicle_json_text(vehicle));
  } catch (const std::runtime_error& e) {
    fail(path, "", e.what());
  }
}

std::vector<std::pair<std::string, std::string>> vehicle_maps_csv_files(const Vehicle& vehicle) {
  // Also guarantees that every map matches its grids before we index into it.
  validate_vehicle(vehicle, describe(vehicle));
  const Engine& e = vehicle.engine;
  const EMachine& m = vehicle.e_machine;
  const Battery& b = vehicle.battery;
  return {
      {"engine_torque_max.csv", curve_csv(kTorqueCurve, e.torque_max_Nm)},
      {"engine_fuel_rate.csv", map_csv(kFuelMap, e.fuel_rate_g_s)},
      {"em_torque_max.csv", curve_csv(kTorqueCurve, m.torque_max_Nm)},
      {"em_torque_min.csv", curve_csv(kTorqueCurve, m.torque_min_Nm)},
      {"em_efficiency.csv", map_csv(kEfficiencyMap, m.efficiency)},
      {"battery_ocv.csv", curve_csv(kOcvCurve, b.open_circuit_voltage_V)},
      {"battery_resistance.csv", curve_csv(kResistanceCurve, b.internal_resistance_ohm)},
      {"gears.csv", gears_csv(vehicle.transmission)},
  };
}

void export_vehicle_maps_csv(const Vehicle& vehicle, const std::string& dir) {
  const std::vector<std::pair<std::string, std::string>> files = vehicle_maps_csv_files(vehicle);
  try {
    write_folder_atomically(dir, files);
  } catch (const std::runtime_error& e) {
    fail(dir, "", e.what());
  }
}

}  // namespace hevdp
