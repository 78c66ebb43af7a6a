// hevdp solve --model shev: the series-hybrid benchmark (docs/shev.md).
#include <fmt/format.h>

#include <iostream>

#include "cli/build_info.hpp"
#include "cli/commands.hpp"
#include "cli/dp_export_files.hpp"
#include "cli/progress.hpp"
#include "model/errors.hpp"
#include "model/shev/shev_physics.h"
#include "model/shev/shev_solve.hpp"

namespace hevdp::cli {
namespace {

shev::ShevOptions shev_options(const MissionOptions& o, const ShevRequest& r) {
  shev::ShevOptions s;
  s.experiment = shev::parse_experiment(r.experiment, "experiment");
  if (r.soc_grid_given) s.soc_grid = grid_option(o.soc_grid, "soc_grid");
  if (r.temperature_grid) {
    if (!shev::has_temperature_state(s))
      throw InputError(about_field("temperature_grid"), "{temperature_grid}: only the two-state experiment has a temperature state");
    s.temperature_grid = grid_option(*r.temperature_grid, "temperature_grid");
  }
  if (r.u_grid) s.u_grid = grid_option(*r.u_grid, "u_grid");
  s.current_limits = r.current_limits;
  if (r.published_ocv_quirk && shev::has_temperature_state(s))
    throw InputError(about_field("published_ocv_quirk"),
                     "{published_ocv_quirk}: the two-state experiment's published code has no such quirk");
  s.published_ocv_quirk = r.published_ocv_quirk;
  return s;
}

nlohmann::ordered_json grid_json(const dp::UniformRange& r) { return r.to_string(); }

nlohmann::ordered_json summary_json(const shev::ShevSummary& s, bool two_state) {
  nlohmann::ordered_json j{{"hevdp", build_info_json()}};
  j["model"] = "shev";
  j["name"] = s.name;
  j["experiment"] = shev::experiment_name(s.experiment);
  j["data"] = s.data_source;
  j["fuel_g"] = s.fuel_g;
  j["soc_initial"] = s.soc_initial;
  j["soc_final"] = s.soc_final;
  j["soc_final_in_window"] = s.soc_final_in_window;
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
  }
  return j;
}

std::string trajectory_csv(const shev::ShevRun& run) {
  std::string out =
      "step,time_s,speed_m_per_s,motor_power_W,u,gen_power_W,battery_power_W,battery_current_A,soc,temperature_C,"
      "fuel_g,soc_next,temperature_next_C\n";
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const shev::ShevStep& s = run.steps[k];
    const bool last = k + 1 == run.steps.size();
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k, s.time_s, s.speed_mps, s.motor_power_W, s.u,
                       s.gen_power_W, s.battery_power_W, s.battery_current_A, s.soc, s.temperature_C, s.fuel_g,
                       last ? run.soc_end : run.steps[k + 1].soc,
                       last ? run.temperature_end_C : run.steps[k + 1].temperature_C);
  }
  return out;
}

DpExportLabels shev_labels(bool two_state) {
  DpExportLabels l;
  l.stage_inputs = {"motor_electric_power_W"};
  l.cost_unit = "g";
  l.violation_unit = two_state ? "soc or degC (the larger distance)" : "soc";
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

}  // namespace

ResultFiles shev_solve_files(const MissionOptions& o, const ShevRequest& r, const std::string& name,
                             ProcessGroup& group) {
  if (!group.is_root()) return {};
  const shev::ShevOptions options = shev_options(o, r);
  shev::ShevData data = r.data_dir.empty() ? shev::builtin_shev_data() : shev::load_shev_data_dir(r.data_dir);
  const bool two_state = shev::has_temperature_state(options);
  shev::check_shev_options(data, options);
  DpExportFiles exports(o, shev::shev_problem_shape(data, options), shev::shev_memory_estimate(data, options, o.backend),
                        1, group);
  const SolveSettings p2_settings = solve_settings(o, group);  // the notices and limits every solve shares
  shev::ShevSettings settings;
  settings.memory_limit_bytes = p2_settings.memory_limit_bytes;
  settings.backend = p2_settings.backend;
  settings.notice = p2_settings.notice;
  settings.stop = p2_settings.stop;
  settings.full_store = exports.enabled();
  const bool talk = !o.quiet;
  ProgressBar bar(name, talk);
  if (bar.enabled() || o.progress)
    settings.progress = [&bar, &o, &name](int done, int total) {
      if (bar.enabled()) bar.update(done, total);
      if (o.progress) o.progress(name, done, total);
    };
  if (talk)
    fmt::print(stderr, "series hybrid, experiment {}, data {}: {} stages, {} states x {} controls\n", r.experiment,
               data.source, data.cycle_time_s.size() - 1, shev::shev_problem_shape(data, options).n_states(),
               options.u_grid.count());
  shev::ShevSolver solver(std::move(data), options, settings);
  if (o.progress) o.progress(name, 0, solver.problem().n_stages);
  shev::ShevSolutionSink sink;
  if (exports.enabled())
    sink = [&](const dp::Problem& problem, const dp::Solution& solution, const shev::ShevRun& run) {
      exports.write("", problem, solution, shev_labels(two_state),
                    {{"hevdp_version", std::string(hevdp_version())},
                     {"hevdp_revision", std::string(hevdp_revision())},
                     {"model", std::string("shev")},
                     {"experiment", r.experiment},
                     {"data", run.summary.data_source},
                     {"soc_grid", options.soc_grid.to_string()},
                     {"u_grid", options.u_grid.to_string()},
                     {"temperature_grid", two_state ? options.temperature_grid.to_string() : std::string("none")},
                     {"current_limits", static_cast<long long>(options.current_limits)},
                     {"forward_pass", std::string("value_based")},
                     {"backend", run.summary.backend},
                     {"device", run.summary.device}});
    };
  const shev::ShevRun run = solver.solve(name, sink);
  if (!run.summary.feasible)
    throw std::runtime_error(fmt::format(
        "{}: the forward pass reaches a state with no feasible control at step {} of {}; a finer grid may help", name,
        run.summary.first_infeasible_step, run.steps.size()));
  if (!run.summary.soc_final_in_window) {
    end_progress_line();
    fmt::print(stderr, "hevdp: warning: {}: final soc {:.6f} lies outside the final window [{}, {}]\n", name,
               run.summary.soc_final, solver.data().soc_final_window[0], solver.data().soc_final_window[1]);
  }
  ResultFiles files;
  files.add("summary.json", summary_json(run.summary, two_state).dump(2) + "\n");
  files.add("trajectory.csv", trajectory_csv(run));
  files.add("shev_data.json", shev::shev_data_json_text(solver.data()));
  exports.commit();
  return files;
}

int cmd_solve_shev(const MissionOptions& o, const ShevRequest& r, const std::string& name, ProcessGroup& group) {
  if (!group.is_root()) return 0;
  check_output_location(o.out, "--out");
  const ResultFiles files = shev_solve_files(o, r, name, group);
  files.write(o.out);
  if (!o.quiet) {
    const auto s = nlohmann::ordered_json::parse(files.at("summary.json"));
    fmt::print("| experiment | fuel g (DP) | final soc | fuel g (published evaluation) | final soc (RK4) | backend | "
               "solve s |\n|---|---|---|---|---|---|---|\n");
    fmt::print("| {} | {:.2f} | {:.5f} | {:.2f} | {:.5f} | {} | {:.2f} |\n", s["experiment"].get<std::string>(),
               s["fuel_g"].get<double>(), s["soc_final"].get<double>(),
               s["published_evaluation"]["fuel_g"].get<double>(), s["published_evaluation"]["soc_final"].get<double>(),
               s["backend"].get<std::string>(), s["solve_seconds"].get<double>());
  }
  return 0;
}

}  // namespace hevdp::cli
