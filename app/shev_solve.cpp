// hevdp solve --model shev: the series-hybrid benchmark (docs/shev.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "app/build_info.hpp"
#include "app/field_checks.hpp"
#include "app/report.hpp"
#include "app/run_requests.hpp"
#include "app/dp_export_files.hpp"
#include "app/mission_cycles.hpp"
#include "host/input_error.hpp"
#include "model/shev/shev_physics.h"
#include "model/shev/shev_solve.hpp"

namespace hevdp::app {
namespace {

shev::ShevOptions shev_options(const ShevSolveRequest& r) {
  shev::ShevOptions s;
  s.experiment = shev::parse_experiment(r.experiment, "experiment");
  if (r.soc_grid) {
    check_grid(*r.soc_grid, "soc_grid");
    s.soc_grid = *r.soc_grid;
  }
  if (r.temperature_grid) {
    if (!shev::has_temperature_state(s))
      throw InputError(about_field("temperature_grid"), "{temperature_grid}: only the two-state experiment has a temperature state");
    check_grid(*r.temperature_grid, "temperature_grid");
    s.temperature_grid = *r.temperature_grid;
  }
  if (r.u_grid) {
    check_grid(*r.u_grid, "u_grid");
    s.u_grid = *r.u_grid;
  }
  s.current_limits = r.battery_current_limits;
  if (r.published_ocv_quirk && shev::has_temperature_state(s))
    throw InputError(about_field("published_ocv_quirk"),
                     "{published_ocv_quirk}: the two-state experiment's published code has no such quirk");
  s.published_ocv_quirk = r.published_ocv_quirk;
  check_memory_limit(r.memory_limit_mib);
  check_backend_choice(r.backend);
  return s;
}

// The request's initial soc and final soc window in place of the data's
// (ShevSolveRequest says how unset edges follow). Each given value is checked
// here as a number; check_shev_options checks the result against the grid,
// whichever supplied it.
void set_soc_conditions(const ShevSolveRequest& r, shev::ShevData& d) {
  if (r.soc_init) {
    check_number(*r.soc_init, 0, 1, "soc_init", "within [0, 1]");
    d.soc_init = *r.soc_init;
  }
  if (r.soc_final_min) check_number(*r.soc_final_min, 0, 1, "soc_final_min", "within [0, 1]");
  if (r.soc_final_max) check_number(*r.soc_final_max, 0, 1, "soc_final_max", "within [0, 1]");
  if (!r.soc_init && !r.soc_final_min && !r.soc_final_max) return;
  const std::string low_field = r.soc_final_min ? "soc_final_min" : (r.soc_init ? "soc_init" : "");
  const double width = d.soc_final_window[1] - d.soc_final_window[0];
  const double lo = r.soc_final_min ? *r.soc_final_min : (r.soc_init ? *r.soc_init : d.soc_final_window[0]);
  const double hi = r.soc_final_max ? *r.soc_final_max : (low_field.empty() ? d.soc_final_window[1] : lo + width);
  if (!(lo <= hi))  // only a given high edge can lie below the low one
    throw InputError({{"soc_final_max", low_field.empty() ? "soc_final_min" : low_field}, {}, 0},
                     fmt::format("the final soc window [{}, {}] is empty: {{soc_final_max}} {} lies below its low "
                                 "edge {} ({})",
                                 lo, hi, hi, lo,
                                 low_field.empty() ? "the data's problem.SOC_final_window; set {soc_final_min}"
                                                   : "{" + low_field + "}"));
  d.soc_final_window = {lo, hi};
}

// The request's initial battery temperature and ambient temperature in place of the data's.
void set_temperature_conditions(const ShevSolveRequest& r, const shev::ShevOptions& o, shev::ShevData& d) {
  const bool two_state = shev::has_temperature_state(o);
  if (r.temperature_init) {
    if (!two_state)
      throw InputError({{"temperature_init", "ambient_temperature"}, {}, 0},
                       "{temperature_init}: only the two-state experiment has a temperature state (the one-state "
                       "battery's is {ambient_temperature})");
    check_number(*r.temperature_init, -273.15, 1000, "temperature_init", "within [-273.15, 1000] C");
    d.temperature_init_two_state_C = *r.temperature_init;
  }
  if (r.ambient_temperature) {
    check_number(*r.ambient_temperature, -273.15, 1000, "ambient_temperature", "within [-273.15, 1000] C");
    (two_state ? d.ambient_C : d.temperature_base_C) = *r.ambient_temperature;
  }
}

nlohmann::ordered_json grid_json(const dp::UniformRange& r) { return r.to_string(); }

nlohmann::ordered_json summary_json_of(const shev::ShevSummary& s, bool two_state) {
  nlohmann::ordered_json j{{"hevdp", build_info_json()}};
  j["model"] = "shev";
  j["name"] = s.name;
  j["experiment"] = shev::experiment_name(s.experiment);
  j["data"] = s.data_source;
  j["cycle"] = s.cycle_name;
  j["fuel_g"] = s.fuel_g;
  j["soc_initial"] = s.soc_initial;
  j["soc_final"] = s.soc_final;
  j["soc_final_in_window"] = s.soc_final_in_window;
  j["soc_final_window"] = s.soc_final_window;
  j["ambient_temperature_C"] = s.ambient_temperature_C;
  if (two_state) {
    j["temperature_initial_C"] = s.temperature_initial_C;
    j["temperature_final_C"] = s.temperature_final_C;
    j["temperature_max_C"] = s.temperature_max_C;
  }
  j["published_evaluation"] = {{"method", "control sequence re-simulated with Kutta's 3/8 rule, fuel by the "
                                          "trapezoidal rule with u = 0 appended (the thesis's shev_dynaprog.m)"},
                               {"fuel_g", s.published_evaluation.fuel_g},
                               {"soc_final", s.published_evaluation.soc_final}};
  if (two_state) j["published_evaluation"]["temperature_final_C"] = s.published_evaluation.temperature_final_C;
  j["battery_current"] = {{"limits_enforced", s.current_limits},
                          {"limit_A", s.current_limit_A},
                          {"max_A", s.battery_current_max_A},
                          {"min_A", s.battery_current_min_A},
                          {"steps_above_limit", s.steps_above_current_limit}};
  j["feasible"] = s.feasible;
  j["grid"] = {{"soc", grid_json(s.soc_grid)}, {"u", grid_json(s.u_grid)}};
  if (two_state) j["grid"]["temperature_C"] = grid_json(s.temperature_grid);
  j["n_states"] = s.n_states;
  j["n_controls"] = s.n_controls;
  j["n_stages"] = s.n_stages;
  j["backend"] = s.backend;
  j["device"] = s.device;
  j["solve_seconds"] = s.solve_seconds;
  j["memory_mode"] = s.checkpoint_spacing > 0 ? "checkpointed" : "full";
  if (s.checkpoint_spacing > 0) {
    j["checkpoints"] = s.checkpoints;
    j["checkpoint_spacing"] = s.checkpoint_spacing;
    j["recomputed"] = recompute_json(s.recomputed);
  }
  return j;
}

Table trajectory_table(const shev::ShevRun& run) {
  Table t;
  const std::size_t n = run.steps.size();
  const auto real = [&](const char* name, auto field) {
    Column& c = t.add(name, Column::Kind::real);
    for (std::size_t k = 0; k < n; ++k) c.reals.push_back(field(k, run.steps[k]));
  };
  Column& step = t.add("step", Column::Kind::integer);
  for (std::size_t k = 0; k < n; ++k) step.integers.push_back(static_cast<long long>(k));
  using S = shev::ShevStep;
  real("time_s", [](std::size_t, const S& s) { return s.time_s; });
  real("speed_m_per_s", [](std::size_t, const S& s) { return s.speed_mps; });
  real("motor_power_W", [](std::size_t, const S& s) { return s.motor_power_W; });
  real("u", [](std::size_t, const S& s) { return s.u; });
  real("gen_power_W", [](std::size_t, const S& s) { return s.gen_power_W; });
  real("battery_power_W", [](std::size_t, const S& s) { return s.battery_power_W; });
  real("battery_current_A", [](std::size_t, const S& s) { return s.battery_current_A; });
  real("soc", [](std::size_t, const S& s) { return s.soc; });
  real("temperature_C", [](std::size_t, const S& s) { return s.temperature_C; });
  real("fuel_g", [](std::size_t, const S& s) { return s.fuel_g; });
  real("soc_next", [&](std::size_t k, const S&) { return k + 1 == n ? run.soc_end : run.steps[k + 1].soc; });
  real("temperature_next_C", [&](std::size_t k, const S&) {
    return k + 1 == n ? run.temperature_end_C : run.steps[k + 1].temperature_C;
  });
  return t;
}

hdf5_export::DpExportLabels shev_labels(bool two_state) {
  hdf5_export::DpExportLabels l;
  l.stage_inputs = {"motor_electric_power_W"};
  l.cost_unit = "g";
  l.violation_unit = two_state ? "soc (past the temperature grid's edges: degC times the soc step per temperature "
                                 "step; the larger distance)"
                               : "soc";
  l.descriptions = {
      {"/states/soc", "battery state of charge at the stage's start (fraction)"},
      {"/controls/u", "gen-set electric power as a share of its maximum"},
      {"/stage_inputs/motor_electric_power_W", "e-machine electric power at the stage's left node, W"},
      {"/cost_to_go", "cost-to-go in g of fuel; the last row is the terminal cost"},
      {"/violation", "level-set value of the constraints (grid bounds, final soc window): <= 0 where they can be "
                     "met (docs/dp_engine.md); the last row is the terminal violation"},
      {"/policy", "optimal control per stage and state as a flat index into /controls/u"},
  };
  if (two_state)
    l.descriptions.emplace_back("/states/battery_temperature_C", "battery temperature at the stage's start, degC");
  return l;
}

// The engine names its generic grids; a series-hybrid request sets the
// state grid as the soc grid (and the temperature grid) and the control grid
// as the u grid.
InputError in_request_words(const InputError& e, bool two_state) {
  const std::vector<std::string> state = two_state ? std::vector<std::string>{"soc_grid", "temperature_grid"}
                                                   : std::vector<std::string>{"soc_grid"};
  return e.with_field_as("state_grid", two_state ? "{soc_grid}, {temperature_grid}" : "{soc_grid}", state)
      .with_field_as("control_grid", "{u_grid}", {"u_grid"});
}

ShevSolveResult solve_with(const ShevSolveRequest& r, const shev::ShevOptions& options, RunListener& listener) {
  shev::ShevData data = r.shev_data.empty() ? shev::builtin_shev_data() : shev::load_shev_data_dir(r.shev_data);
  if (!r.cycle.empty() || r.cycle_given || !r.mission.empty())
    shev::set_cycle(data, load_cycles(r.cycle, r.cycle_given, r.mission, listener));
  set_soc_conditions(r, data);
  set_temperature_conditions(r, options, data);
  const bool two_state = shev::has_temperature_state(options);
  shev::check_shev_options(data, options);
  const auto group = single_process();
  const dp::ProblemShape shape = shev::shev_problem_shape(data, options);
  DpExportFiles exports(r.export_dp, r.memory_limit_mib, shape,
                        shev::shev_memory_estimate(data, options, r.backend), 1, listener, *group);
  shev::ShevSettings settings;
  settings.memory_limit_bytes = memory_limit_bytes(r.memory_limit_mib);
  settings.backend = r.backend;
  settings.notice = [&listener](const std::string& message, bool warning) { listener.notice(message, warning); };
  settings.stop = listener.stop;
  settings.full_store = exports.enabled();
  const std::string& name = r.name;
  if (listener.wants_progress())
    settings.progress = [&listener, &name](int done, int total) { listener.progress(name, done, total); };
  listener.notice(fmt::format("series hybrid, experiment {}, data {}, cycle {}: {} stages, {} states x {} controls",
                              r.experiment, data.source, data.cycle_name, data.cycle_time_s.size() - 1,
                              shape.n_states(), options.u_grid.count()),
                  false);
  shev::ShevSolver solver(std::move(data), options, settings);
  if (listener.wants_progress()) listener.progress(name, 0, solver.problem().n_stages);
  shev::ShevSolutionSink sink;
  if (exports.enabled())
    sink = [&](const dp::Problem& problem, const dp::Solution& solution, const shev::ShevRun& run) {
      hdf5_export::DpExportAttributes attributes{
          {"hevdp_version", std::string(hevdp_version())},
          {"hevdp_revision", std::string(hevdp_revision())},
          {"model", std::string("shev")},
          {"experiment", r.experiment},
          {"data", run.summary.data_source},
          {"mission", run.summary.cycle_name},
          {"soc_grid", options.soc_grid.to_string()},
          {"u_grid", options.u_grid.to_string()},
          {"temperature_grid", two_state ? options.temperature_grid.to_string() : std::string("none")},
          {"current_limits", static_cast<long long>(options.current_limits)},
          {"soc_init", run.summary.soc_initial},
          {"soc_final_min", run.summary.soc_final_window[0]},
          {"soc_final_max", run.summary.soc_final_window[1]},
          {"ambient_temperature_C", run.summary.ambient_temperature_C},
          {"forward_pass", std::string("value_based")},
          {"backend", run.summary.backend},
          {"device", run.summary.device}};
      if (two_state) attributes.emplace_back("temperature_init_C", run.summary.temperature_initial_C);
      exports.write("", problem, solution, shev_labels(two_state), attributes);
    };
  const shev::ShevRun run = solver.solve(name, sink);
  const shev::ShevSummary& sum = run.summary;
  // The level-set value says no strategy meets the constraints from the
  // initial state (the grids' edges, the final window), and the one that
  // comes closest, which the forward pass followed, misses the window by more
  // than a soc step: the cycle asks more than the gen-set's shares, the
  // battery's soc range and (two states) the temperature ceiling give, which
  // no finer grid cures. A miss within a step is the grid's interpolation (a
  // window narrower than a step holds one node at most, which no move lands
  // on exactly), and gets the notice below.
  const std::array<double, 2>& window = solver.data().soc_final_window;
  const double miss = std::max(window[0] - sum.soc_final, sum.soc_final - window[1]);
  if (sum.feasible && sum.initial_violation > 0 && miss > options.soc_grid.step) {
    const std::vector<double> soc = options.soc_grid.values();
    std::string temperatures, reached;
    InputError::About about{{"soc_grid", "u_grid"}, {}, 0};
    if (two_state) {
      temperatures = fmt::format(", the temperature within {{temperature_grid}} [{}, {}] C",
                                 options.temperature_grid.lo, options.temperature_grid.values().back());
      reached = fmt::format(" after a highest temperature of {:.2f} C", sum.temperature_max_C);
      about.fields.push_back("temperature_grid");
    }
    throw InputError(about, fmt::format("{}: no strategy on cycle {} keeps the soc within {{soc_grid}} [{}, {}]{} and "
                                        "ends in the final soc window [{}, {}] from the initial state: the strategy "
                                        "that comes closest ends at soc {:.4f}{} (level-set value {:.3g}, how far "
                                        "past a grid's edge or the window it must go); the cycle asks more than the "
                                        "gen-set's shares {{u_grid}} {} and the grids allow",
                                        name, sum.cycle_name, soc.front(), soc.back(), temperatures, window[0],
                                        window[1], sum.soc_final, reached, sum.initial_violation,
                                        options.u_grid.to_string()));
  }
  if (!sum.feasible)
    throw std::runtime_error(fmt::format(
        "{}: the forward pass reaches a state with no feasible control at step {} of {}; a finer grid may help", name,
        sum.first_infeasible_step, run.steps.size()));
  if (!sum.soc_final_in_window)
    listener.notice(fmt::format("{}: final soc {:.9g} lies outside the final window [{}, {}] (the grid's "
                                "interpolation error; a finer {{soc_grid}} narrows it)",
                                name, sum.soc_final, window[0], window[1]),
                    true);
  exports.commit();
  ShevSolveResult result;
  result.options = options;
  result.data_json = shev::shev_data_json_text(solver.data());
  result.summary = run.summary;
  result.trajectory = trajectory_table(run);
  return result;
}

}  // namespace

ShevSolveResult solve_shev(const ShevSolveRequest& r, RunListener& listener) {
  check_cycle_choice(r.cycle, r.cycle_given, r.mission);
  const shev::ShevOptions options = shev_options(r);
  try {
    return solve_with(r, options, listener);
  } catch (const InputError& e) {
    throw in_request_words(e, shev::has_temperature_state(options));
  }
}

nlohmann::ordered_json shev_summary_json(const ShevSolveResult& result) {
  return summary_json_of(result.summary, shev::has_temperature_state(result.options));
}

ResultFiles shev_solve_files(const ShevSolveResult& result) {
  ResultFiles files;
  files.add("summary.json", shev_summary_json(result).dump(2) + "\n");
  files.add("trajectory.csv", table_csv(result.trajectory));
  files.add("shev_data.json", result.data_json);
  return files;
}

}  // namespace hevdp::app
