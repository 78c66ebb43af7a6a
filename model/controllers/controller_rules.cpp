#include "model/controllers/controller_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include "host/input_error.hpp"
#include "host/fnv1a.hpp"
#include "model/files/input_file.hpp"
#include "model/vehicles/vehicle_io.hpp"

namespace hevdp {

using Json = nlohmann::ordered_json;

int BinAxis::bin(double x) const {
  // upper_bound: a value on an inner edge belongs to the bin above it.
  const auto it = std::upper_bound(edges.begin(), edges.end(), x);
  const int i = static_cast<int>(it - edges.begin()) - 1;
  return std::clamp(i, 0, n_bins() - 1);
}

BinAxis BinAxis::uniform(double lo, double step, double hi) {
  BinAxis a;
  // Edges as lo + i step (not accumulated), so that they print as typed.
  const int n = static_cast<int>(std::lround((hi - lo) / step));
  for (int i = 0; i <= n; ++i) a.edges.push_back(lo + i * step);
  return a;
}

const StrategyRules& RuleSet::strategy(const std::string& name) const {
  std::string names;
  for (const StrategyRules& s : strategies) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(fmt::format("no strategy '{}' in the rules (they have: {})", name, names));
}

namespace {

// Bins with fewer than `min_samples` take the value of the nearest bin that
// has enough (squared distance in bins; ties to the lowest flat index), or
// `fallback` when none has.
void fill_from_nearest(BinTable& t, int min_samples, double fallback) {
  const int nx = t.x.n_bins(), ny = t.y.n_bins();
  const std::vector<double> fitted = t.value;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      if (t.samples[i * ny + j] >= min_samples) continue;
      long best = std::numeric_limits<long>::max();
      double value = fallback;
      for (int a = 0; a < nx; ++a)
        for (int b = 0; b < ny; ++b) {
          if (t.samples[a * ny + b] < min_samples) continue;
          const long d = static_cast<long>(a - i) * (a - i) + static_cast<long>(b - j) * (b - j);
          if (d < best) {
            best = d;
            value = fitted[a * ny + b];
          }
        }
      t.value[i * ny + j] = value;
    }
}

// The threshold T (wheel power kW, engine on iff P > T) with the fewest
// misclassified steps; candidates are 0 and every P seen; ties to the lowest.
double best_threshold(std::vector<std::pair<double, int>> points) {
  std::sort(points.begin(), points.end());
  int errors = 0;  // at T below every point: the off steps are all wrong
  for (const auto& pt : points) errors += pt.second == 0;
  double best_T = 0;
  int best_errors = errors;
  for (size_t i = 0; i < points.size(); ++i) {
    // T = points[i].first: this point (and equal ones before) now count as off.
    errors += points[i].second ? 1 : -1;
    if (i + 1 < points.size() && points[i + 1].first == points[i].first) continue;
    if (errors < best_errors) {
      best_errors = errors;
      best_T = points[i].first;
    }
  }
  return best_T;
}

}  // namespace

double median_of_finite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

StrategyRules fit_strategy_rules(const std::vector<RuleSample>& samples, const std::vector<CostateSample>& costate,
                                 int n_gears, const FitSettings& fs) {
  StrategyRules r;
  r.steps = static_cast<int>(samples.size());
  r.gear_hysteresis_kmh = fs.gear_hysteresis_kmh;
  r.engine_hysteresis_kW = fs.engine_hysteresis_kW;

  // Gear: the most frequent DP gear per bin, the lowest on a tie.
  r.gear.x = fs.gear_speed_kmh;
  r.gear.y = fs.gear_power_kW;
  r.gear.resize();
  const int ny = r.gear.y.n_bins();
  std::vector<int> counts(r.gear.value.size() * n_gears, 0);
  for (const RuleSample& s : samples) {
    const int b = r.gear.x.bin(s.speed_kmh) * ny + r.gear.y.bin(s.power_kW);
    ++counts[b * n_gears + (s.gear - 1)];
    ++r.gear.samples[b];
  }
  for (size_t b = 0; b < r.gear.value.size(); ++b) {
    int best = 0;
    for (int g = 1; g < n_gears; ++g)
      if (counts[b * n_gears + g] > counts[b * n_gears + best]) best = g;
    r.gear.value[b] = best + 1;
  }
  fill_from_nearest(r.gear, 1, 1);

  // Engine on/off: per speed x soc bin, over traction steps.
  BinTable& e = r.engine_threshold;
  e.x = fs.engine_speed_kmh;
  e.y = fs.engine_soc;
  e.resize();
  std::vector<std::vector<std::pair<double, int>>> points(e.value.size());
  for (const RuleSample& s : samples) {
    if (!(s.power_kW > 0 && s.speed_kmh > 0)) continue;
    const int b = e.x.bin(s.speed_kmh) * e.y.n_bins() + e.y.bin(s.soc);
    points[b].emplace_back(s.power_kW, s.engine_on);
    ++e.samples[b];
  }
  for (size_t b = 0; b < e.value.size(); ++b) e.value[b] = best_threshold(points[b]);
  fill_from_nearest(e, fs.min_engine_samples, 0);

  // Split: the median alpha of the engine-on steps per power x soc bin (the
  // lower middle value: a value of the alpha grid).
  BinTable& a = r.split;
  a.x = fs.split_power_kW;
  a.y = fs.split_soc;
  a.resize();
  std::vector<std::vector<double>> alphas(a.value.size());
  for (const RuleSample& s : samples) {
    if (!(s.engine_on && s.power_kW > 0)) continue;
    const int b = a.x.bin(s.power_kW) * a.y.n_bins() + a.y.bin(s.soc);
    alphas[b].push_back(s.alpha);
    ++a.samples[b];
  }
  for (size_t b = 0; b < a.value.size(); ++b) {
    std::sort(alphas[b].begin(), alphas[b].end());
    a.value[b] = alphas[b].empty() ? 1.0 : alphas[b][(alphas[b].size() - 1) / 2];
  }
  fill_from_nearest(a, 1, 1.0);

  // ECMS: the median along the trajectory, not the mean: the costate jumps
  // where the soc constraint or the final window binds (the last minutes),
  // and a handful of those samples would move a mean far from the factor
  // that prices soc over most of the mission.
  std::vector<double> lambda, curvature, engine_value[2];
  const bool aligned = costate.size() == samples.size();  // one costate sample per step, pooled alike
  for (size_t i = 0; i < costate.size(); ++i) {
    const CostateSample& c = costate[i];
    lambda.push_back(-c.costate_g);
    curvature.push_back(c.curvature_g);
    // By the engine state the step reached (the DP's memory value there).
    if (aligned) engine_value[samples[i].engine_on ? 1 : 0].push_back(c.engine_on_value_g);
    if (std::isfinite(c.costate_g)) ++r.costate_samples;
  }
  const double s0 = median_of_finite(lambda);
  const double kp = median_of_finite(curvature);
  r.ecms.s0_g_per_soc = std::isfinite(s0) && s0 > 0 ? s0 : 0.0;
  // Informative: the DP's own soc feedback at a stage, far weaker than what a
  // controller that cannot see the mission needs (docs/controllers.md).
  r.dp_curvature_g = std::isfinite(kp) ? kp : 0.0;
  r.ecms.kp_g_per_soc2 = 0;  // calibrate_a_ecms
  // Its median, as for s0; never positive (a running engine is never worth
  // less than a stopped one that must start again).
  for (int on = 0; on < 2; ++on) {
    const double mu = median_of_finite(engine_value[on]);
    r.ecms.engine_on_value_g[on] = std::isfinite(mu) && mu < 0 ? mu : 0.0;
  }
  // The DP's engine-on runs (the trajectories start at standstill, engine
  // off, so a run never spans two of the pooled ones).
  std::vector<double> runs;
  int run = 0;
  for (size_t i = 0; i <= samples.size(); ++i) {
    if (i < samples.size() && samples[i].engine_on) {
      ++run;
    } else if (run > 0) {
      runs.push_back(run);
      run = 0;
    }
  }
  const double on_run = median_of_finite(runs);
  r.dp_engine_on_run_median_s = std::isfinite(on_run) ? on_run : 0.0;
  r.ecms.soc_target = fs.soc_target;
  r.ecms.guard_soc = fs.guard_soc;
  return r;
}

std::string vehicle_fingerprint(const Vehicle& vehicle) {
  const std::string text = vehicle_to_json(vehicle).dump();
  return fmt::format("fnv1a64:{:016x}", dp::fnv1a(text.data(), text.size()));
}

namespace {

Json axis_json(const std::string& name, const BinAxis& a) { return {{"name", name}, {"edges", a.edges}}; }

Json table_json(const std::string& x, const std::string& y, const std::string& value, const BinTable& t) {
  Json j;
  j["x"] = axis_json(x, t.x);
  j["y"] = axis_json(y, t.y);
  j["value_is"] = value;
  Json values = Json::array(), samples = Json::array();
  const int ny = t.y.n_bins();
  for (int i = 0; i < t.x.n_bins(); ++i) {
    values.push_back(std::vector<double>(t.value.begin() + i * ny, t.value.begin() + (i + 1) * ny));
    samples.push_back(std::vector<int>(t.samples.begin() + i * ny, t.samples.begin() + (i + 1) * ny));
  }
  j["value"] = values;
  j["samples"] = samples;
  return j;
}

}  // namespace

Json rules_to_json(const RuleSet& rules) {
  Json j;
  j["format"] = "hevdp-controller-rules";
  j["format_version"] = 1;
  j["vehicle"] = {{"name", rules.vehicle_name}, {"hash", rules.vehicle_hash}};
  j["fitted_on"] = rules.fitted_on;
  j["strategies"] = Json::array();
  for (const StrategyRules& s : rules.strategies) {
    Json o;
    o["name"] = s.name;
    o["penalties"] = {{"gear", s.penalties.gear_g}, {"start", s.penalties.start_g}, {"reserve", s.penalties.reserve_g}};
    o["sources"] = s.sources;
    o["steps"] = s.steps;
    o["gear_schedule"] = table_json("speed_kmh", "wheel_power_kW", "gear (1-based), most frequent DP gear", s.gear);
    o["gear_schedule"]["hysteresis_kmh"] = s.gear_hysteresis_kmh;
    o["engine_on"] = table_json("speed_kmh", "soc", "wheel power threshold kW: engine on above it",
                                s.engine_threshold);
    o["engine_on"]["hysteresis_kW"] = s.engine_hysteresis_kW;
    o["split"] = table_json("wheel_power_kW", "soc", "alpha = T_eng / T_d when the engine is on, median DP alpha",
                            s.split);
    o["ecms"] = {{"s0_g_per_soc", s.ecms.s0_g_per_soc},
                 {"s0_statistic", "median of -dJ/dsoc along the DP trajectory (costate.csv)"},
                 {"s0_dimensionless", s.ecms_s0_dimensionless},
                 {"costate_samples", s.costate_samples},
                 {"kp_g_per_soc2", s.ecms.kp_g_per_soc2},
                 {"kinetic_soc_per_mps2", s.ecms.kinetic_soc_per_mps2},
                 {"engine_on_value_g", {{"engine_off", s.ecms.engine_on_value_g[0]}, {"engine_on", s.ecms.engine_on_value_g[1]}}},
                 {"engine_on_value_statistic", "median of J(engine on) - J(engine off) along the DP trajectory, "
                                               "over the steps that reach the engine state named"},
                 {"soc_target", s.ecms.soc_target},
                 {"guard_soc", s.ecms.guard_soc},
                 {"dp_curvature_median_g_per_soc2", s.dp_curvature_g},
                 {"start_amortization_s", s.ecms.start_amortization_s},
                 {"dp_engine_on_run_median_s", s.dp_engine_on_run_median_s},
                 {"calibration", s.calibration}};
    j["strategies"].push_back(o);
  }
  return j;
}

namespace {

// Reads a rules file's fields, naming the file and the field's path in
// every complaint.
struct RulesReader {
  std::string source;
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(fmt::format("{}: field '{}': {}", source, path, what));
  }
  const Json& member(const Json& j, const std::string& path, const std::string& key) const {
    const std::string p = path.empty() ? key : path + "." + key;
    if (!j.is_object()) fail(path, "expected an object");
    if (!j.contains(key)) fail(p, "missing");
    return j.at(key);
  }
  static std::string at(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
  double number(const Json& j, const std::string& path, const std::string& key) const {
    const Json& v = member(j, path, key);
    if (!v.is_number()) fail(at(path, key), fmt::format("expected a number, got {}", v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(at(path, key), "not finite");
    return x;
  }
  std::string text(const Json& j, const std::string& path, const std::string& key) const {
    const Json& v = member(j, path, key);
    if (!v.is_string()) fail(at(path, key), fmt::format("expected a string, got {}", v.type_name()));
    return v.get<std::string>();
  }
  std::vector<double> numbers(const Json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, fmt::format("expected an array, got {}", v.type_name()));
    std::vector<double> out;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
        fail(fmt::format("{}[{}]", path, i), "expected a finite number");
      out.push_back(v[i].get<double>());
    }
    return out;
  }
  BinAxis axis(const Json& j, const std::string& path, const std::string& key) const {
    const std::string p = at(path, key);
    BinAxis a;
    a.edges = numbers(member(member(j, path, key), p, "edges"), p + ".edges");
    if (a.edges.size() < 2) fail(p + ".edges", "needs at least two edges");
    for (size_t i = 1; i < a.edges.size(); ++i)
      if (!(a.edges[i] > a.edges[i - 1])) fail(fmt::format("{}.edges[{}]", p, i), "edges must increase");
    return a;
  }
  // A table whose values lie in [lo, hi] (and are whole numbers when `whole`).
  BinTable table(const Json& j, const std::string& path, double lo, double hi, bool whole) const {
    BinTable t;
    t.x = axis(j, path, "x");
    t.y = axis(j, path, "y");
    t.resize();
    for (const char* key : {"value", "samples"}) {
      const std::string p = at(path, key);
      const Json& rows = member(j, path, key);
      if (!rows.is_array() || static_cast<int>(rows.size()) != t.x.n_bins())
        fail(p, fmt::format("expected {} rows (one per x bin)", t.x.n_bins()));
      for (int i = 0; i < t.x.n_bins(); ++i) {
        const std::vector<double> row = numbers(rows[i], fmt::format("{}[{}]", p, i));
        if (static_cast<int>(row.size()) != t.y.n_bins())
          fail(fmt::format("{}[{}]", p, i), fmt::format("expected {} values (one per y bin)", t.y.n_bins()));
        for (int b = 0; b < t.y.n_bins(); ++b) {
          const double v = row[b];
          const std::string where = fmt::format("{}[{}][{}]", p, i, b);
          if (std::string(key) == "value") {
            if (v < lo || v > hi) fail(where, fmt::format("{} is outside [{}, {}]", v, lo, hi));
            if (whole && v != std::floor(v)) fail(where, fmt::format("{} is not a whole number", v));
            t.value[i * t.y.n_bins() + b] = v;
          } else {
            if (v < 0 || v != std::floor(v)) fail(where, "expected a count");
            t.samples[i * t.y.n_bins() + b] = static_cast<int>(v);
          }
        }
      }
    }
    return t;
  }
};

}  // namespace

RuleSet rules_from_json(const Json& j, const std::string& source, const Vehicle& vehicle) {
  const RulesReader r{source};
  if (!j.is_object()) r.fail("", "expected a JSON object");
  if (r.text(j, "", "format") != "hevdp-controller-rules") r.fail("format", "expected \"hevdp-controller-rules\"");
  if (r.number(j, "", "format_version") != 1) r.fail("format_version", "this hevdp reads version 1");
  RuleSet rules;
  rules.vehicle_name = r.text(r.member(j, "", "vehicle"), "vehicle", "name");
  rules.vehicle_hash = r.text(r.member(j, "", "vehicle"), "vehicle", "hash");
  const std::string hash = vehicle_fingerprint(vehicle);
  if (rules.vehicle_hash != hash)
    r.fail("vehicle.hash", fmt::format("the rules were fitted for vehicle {} ({}), not for the vehicle given, {} ({}); "
                                       "fit them again from DP solutions of this vehicle",
                                       rules.vehicle_name, rules.vehicle_hash, vehicle.name, hash));
  rules.fitted_on = j.contains("fitted_on") ? j.at("fitted_on") : Json();
  const Json& list = r.member(j, "", "strategies");
  if (!list.is_array() || list.empty()) r.fail("strategies", "expected a non-empty array");
  const double n_gears = vehicle.n_gears();
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("strategies[{}]", i);
    const Json& o = list[i];
    StrategyRules s;
    s.name = r.text(o, p, "name");
    const Json& pen = r.member(o, p, "penalties");
    s.penalties = {r.number(pen, p + ".penalties", "gear"), r.number(pen, p + ".penalties", "start"),
                   r.number(pen, p + ".penalties", "reserve")};
    for (const auto& [key, value] : {std::pair{"gear", s.penalties.gear_g}, {"start", s.penalties.start_g},
                                     {"reserve", s.penalties.reserve_g}})
      if (value < 0) r.fail(fmt::format("{}.penalties.{}", p, key), "a penalty is >= 0 g");
    s.steps = static_cast<int>(r.number(o, p, "steps"));
    s.gear = r.table(r.member(o, p, "gear_schedule"), p + ".gear_schedule", 1, n_gears, true);
    s.gear_hysteresis_kmh = r.number(r.member(o, p, "gear_schedule"), p + ".gear_schedule", "hysteresis_kmh");
    s.engine_threshold = r.table(r.member(o, p, "engine_on"), p + ".engine_on", -1e6, 1e6, false);
    s.engine_hysteresis_kW = r.number(r.member(o, p, "engine_on"), p + ".engine_on", "hysteresis_kW");
    s.split = r.table(r.member(o, p, "split"), p + ".split", 0, 1e3, false);
    if (s.gear_hysteresis_kmh < 0) r.fail(p + ".gear_schedule.hysteresis_kmh", "must be >= 0");
    if (s.engine_hysteresis_kW < 0) r.fail(p + ".engine_on.hysteresis_kW", "must be >= 0");
    const Json& e = r.member(o, p, "ecms");
    s.ecms.s0_g_per_soc = r.number(e, p + ".ecms", "s0_g_per_soc");
    s.ecms.kp_g_per_soc2 = r.number(e, p + ".ecms", "kp_g_per_soc2");
    s.ecms.soc_target = r.number(e, p + ".ecms", "soc_target");
    if (s.ecms.s0_g_per_soc < 0) r.fail(p + ".ecms.s0_g_per_soc", "must be >= 0");
    if (s.ecms.kp_g_per_soc2 < 0) r.fail(p + ".ecms.kp_g_per_soc2", "must be >= 0");
    if (s.ecms.soc_target < 0 || s.ecms.soc_target > 1) r.fail(p + ".ecms.soc_target", "must lie in [0, 1]");
    s.ecms.kinetic_soc_per_mps2 = r.number(e, p + ".ecms", "kinetic_soc_per_mps2");
    s.ecms.guard_soc = r.number(e, p + ".ecms", "guard_soc");
    const Json& ev = r.member(e, p + ".ecms", "engine_on_value_g");
    for (const auto& [key, on] : {std::pair{"engine_off", 0}, {"engine_on", 1}}) {
      s.ecms.engine_on_value_g[on] = r.number(ev, p + ".ecms.engine_on_value_g", key);
      if (s.ecms.engine_on_value_g[on] > 0) r.fail(p + ".ecms.engine_on_value_g." + key, "must be <= 0");
    }
    if (s.ecms.kinetic_soc_per_mps2 < 0) r.fail(p + ".ecms.kinetic_soc_per_mps2", "must be >= 0");
    if (s.ecms.guard_soc < 0 || s.ecms.guard_soc > 0.5) r.fail(p + ".ecms.guard_soc", "must lie in [0, 0.5]");
    s.dp_curvature_g = r.number(e, p + ".ecms", "dp_curvature_median_g_per_soc2");
    s.ecms.start_penalty_g = s.penalties.start_g;
    // Fields a rules file fitted before the start amortization lacks: refused
    // as missing, like any other (fit the rules again).
    s.ecms.start_amortization_s = r.number(e, p + ".ecms", "start_amortization_s");
    if (s.ecms.start_amortization_s < 1) r.fail(p + ".ecms.start_amortization_s", "must be >= 1 (s)");
    s.dp_engine_on_run_median_s = r.number(e, p + ".ecms", "dp_engine_on_run_median_s");
    if (s.dp_engine_on_run_median_s < 0) r.fail(p + ".ecms.dp_engine_on_run_median_s", "must be >= 0");
    s.calibration = e.contains("calibration") ? e.at("calibration") : Json();
    s.costate_samples = static_cast<int>(r.number(e, p + ".ecms", "costate_samples"));
    s.ecms_s0_dimensionless = r.number(e, p + ".ecms", "s0_dimensionless");
    rules.strategies.push_back(s);
  }
  return rules;
}

RuleSet load_rules_json(const std::string& path, const Vehicle& vehicle) {
  return rules_from_json(read_json_file<Json>(path, 64 << 20, "rules JSON"), path, vehicle);
}

// In the low-soc guard the rules charge: half the demand again on the engine
// (less where its torque limit leaves less; the nearest feasible alpha).
constexpr double kGuardAlpha = 1.5;
// ... and keep charging, once the engine runs, up to this fraction of the
// guard's width above it: a guard without hysteresis toggles the engine
// every second or two at steady speed (one start each time it charges the
// soc back over the edge).
constexpr double kGuardHysteresis = 0.5;

P2Controller rule_controller(const StrategyRules& r, double soc_lo) {
  return [&r, soc_lo](const P2ControllerInput& in, const P2StageChoices& c) {
    const double v = in.speed_mps * 3.6;
    const double P = in.wheel_power_W / 1000.0;
    const int prev = in.previous_gear + 1;
    const double h = r.gear_hysteresis_kmh;
    int target = static_cast<int>(r.gear.at(v, P));
    if (target > prev && static_cast<int>(r.gear.at(v - h, P)) <= prev) target = prev;
    if (target < prev && static_cast<int>(r.gear.at(v + h, P)) >= prev) target = prev;
    int want_on = 0;
    double alpha = 0;  // braking and standstill: regenerate (alpha 0) where the soc window allows
    if (P > 0 && in.speed_mps > 0) {
      const double threshold = r.engine_threshold.at(v, in.soc);
      const double half = r.engine_hysteresis_kW / 2;
      want_on = in.previous_engine_on ? P > threshold - half : P > threshold + half;
      if (want_on) alpha = r.split.at(P, in.soc);
      const double guard_top = soc_lo + r.ecms.guard_soc * (in.previous_engine_on ? 1 + kGuardHysteresis : 1.0);
      if (in.soc < guard_top) {
        want_on = 1;
        alpha = std::max(alpha, kGuardAlpha);
      }
    }
    // Lexicographic by weights: engine state, then gear distance (< 1e3 per
    // gear for at most 8 gears), then alpha distance (< 1e3 on any grid).
    return p2_best_control(c, [&](int u) {
      return 1e6 * (c.engine_on[u] != want_on) + 1e3 * std::abs(c.gear[u] + 1 - target) + std::abs(c.alpha[u] - alpha);
    });
  };
}

}  // namespace hevdp
