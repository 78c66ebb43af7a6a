#include "cli/command_line.hpp"

#include "app/build_info.hpp"
#include "cli/option_checks.hpp"

#include <cstdlib>

namespace hevdp::cli {
namespace {

void add_penalty(CLI::App* cmd, const std::string& name, double& value, const std::string& what) {
  cmd->add_option(name, value, what)->capture_default_str();
}

// A comma-separated list, repeatable; its items' values are the request's to check.
void add_penalty_list(CLI::App* cmd, const std::string& name, std::vector<double>& values, const std::string& what) {
  cmd->add_option_function<std::vector<std::string>>(
         name,
         [&values](const std::vector<std::string>& lists) {
           values.clear();  // each list is checked (number_list) before this runs
           for (const std::string& text : lists)
             for (const std::string& item : comma_items(text)) values.push_back(std::strtod(item.c_str(), nullptr));
         },
         what + " values in g, comma-separated")
      ->check(number_list());
}

// solve --model shev and its options; the options of the other model are refused.
void add_shev_options(CLI::App* solve, std::string& model, app::SolveRequest& p2, app::ShevSolveRequest& r) {
  solve->add_option("--model", model, "p2 (the paper's parallel hybrid) or shev (the series-hybrid benchmark, "
                                      "docs/shev.md)")
      ->check(CLI::IsMember({"p2", "shev"}))
      ->capture_default_str();
  // The initial soc and final window of the p2 options serve both models; their defaults differ.
  const auto shev_default = [solve](const char* name, const std::string& words) {
    CLI::Option* o = solve->get_option(name);
    o->description(o->get_description() + "; --model shev: " + words);
  };
  shev_default("--soc-init", "default the data's, 0.6");
  shev_default("--soc-final-min", "default the low edge of the data's window [0.6, 0.601], or --soc-init when given");
  shev_default("--soc-final-max", "default the low edge plus the data's window width, 0.001");
  const std::vector<CLI::Option*> shev_only = {
      solve->add_option("--experiment", r.experiment, "shev: base, small-battery or two-state")
          ->check(CLI::IsMember({"base", "small-battery", "two-state"}))
          ->capture_default_str(),
      solve->add_option("--shev-data", r.shev_data,
                        "shev: folder laid out as ../shared/data/shev; read: scalars.json, cycle_wltp3.csv, "
                        "mot_eff_map.csv, batt_ocv.csv (default: the built-in copy)")
          ->check(CLI::ExistingDirectory),
      add_grid_option(solve, "--temperature-grid", r.temperature_grid, "temperature_grid",
                      "shev two-state: battery temperature grid LO:STEP:HI in degC (default -10:0.1:20)"),
      add_grid_option(solve, "--u-grid", r.u_grid, "u_grid", "shev: gen-set power share grid LO:STEP:HI (default 0:0.0125:1)"),
      solve->add_option("--temperature-init", r.temperature_init,
                        "shev two-state: initial battery temperature in degC (default: the data's, -10)"),
      solve->add_option("--ambient-temperature", r.ambient_temperature,
                        "shev: ambient temperature in degC, the one-state battery's fixed temperature and "
                        "two-state's heat exchange's (default: the data's, 20)"),
      solve->add_flag("--battery-current-limits", r.battery_current_limits,
                      "shev: enforce the data's +-108 A battery current limits (the published set-up does not)"),
      solve->add_flag("--published-ocv-quirk", r.published_ocv_quirk,
                      "shev one-state: the published code's backward pass, open-circuit voltage at the soc grid's "
                      "first node (docs/shev.md)")};
  solve->callback([solve, &model, &p2, &r, shev_only] {
    if (model == "shev") {
      for (const char* p2_only : {"--vehicle", "--alpha-grid", "--initial-gear", "--final-soc-penalty",
                                  "--no-brake-blending", "--clip-infeasible", "--stored-policy", "--gear-penalty",
                                  "--start-penalty", "--reserve-penalty"})
        if (solve->get_option(p2_only)->count() > 0)
          throw CLI::ValidationError(p2_only, "a p2 option; --model shev takes --experiment, --shev-data, --cycle, "
                                              "--mission, --soc-grid, --temperature-grid, --u-grid, --soc-init, "
                                              "--soc-final-min, --soc-final-max, --temperature-init, "
                                              "--ambient-temperature, --battery-current-limits, "
                                              "--published-ocv-quirk");
      // The options both models take are bound to the p2 request; each
      // unset one is the data's.
      const auto given = [solve](const char* name) { return solve->get_option(name)->count() > 0; };
      if (given("--soc-grid")) r.soc_grid = p2.p2.soc_grid;
      if (given("--soc-init")) r.soc_init = p2.p2.soc_init;
      r.soc_final_min = p2.p2.soc_final_min;
      r.soc_final_max = p2.p2.soc_final_max;
      r.cycle = p2.p2.cycle;
      r.mission = p2.p2.mission;
      r.memory_limit_mib = p2.p2.memory_limit_mib;
      r.export_dp = p2.p2.export_dp;
      r.backend = p2.p2.backend;
      r.name = p2.name;
    } else {
      for (const CLI::Option* o : shev_only)
        if (o->count() > 0) throw CLI::ValidationError(o->get_name(), "an option of --model shev");
    }
  });
}

}  // namespace

CommandLine::CommandLine() {
  app.require_subcommand(1);
  app.set_version_flag("--version", app::version_text());

  solve = app.add_subcommand("solve", "Solve one strategy and write summary.json and trajectory.csv");
  add_mission_options(solve, solve_request.p2, solve_output);
  Penalties& penalties = solve_request.penalties;
  add_penalty(solve, "--gear-penalty", penalties.gear_g, "phi_gear: g of fuel per gear shift");
  add_penalty(solve, "--start-penalty", penalties.start_g, "phi_start: g per engine start");
  add_penalty(solve, "--reserve-penalty", penalties.reserve_g, "phi_reserve: g per step at full torque use");
  solve->add_option("--name", solve_request.name, "Name recorded in the summary")->capture_default_str();
  add_shev_options(solve, model, solve_request, shev_request);

  StudyTargets& targets_bcd = study_request.targets;
  study = app.add_subcommand("study", "The paper's four strategies a-d; writes study.json, both tables and "
                                      "the trajectories");
  add_mission_options(study, study_request.p2, study_output);
  const std::string stored = " (default: the factor stored for the vehicle, model/vehicles/study_factors.json)";
  study->add_option("--study-gear-penalty", study_request.study_gear_penalty, "phi_gear of strategy b" + stored);
  study->add_option("--study-start-penalty", study_request.study_start_penalty, "phi_start of strategy c" + stored);
  study->add_option("--study-reserve-penalty", study_request.study_reserve_penalty, "phi_reserve of strategy d" + stored);
  // Not `--tune`: Open MPI's mpirun takes `--tune` for itself wherever it appears.
  study->add_flag("--tune-penalties", study_request.tune_penalties,
                  "Tune b, c and d to their targets on this mission first (instead of the --study-*-penalty factors)");
  study->add_option("--target-b", targets_bcd.gear, "Target of strategy b")->capture_default_str();
  study->add_option("--target-c", targets_bcd.start, "Target of strategy c")->capture_default_str();
  study->add_option("--target-d", targets_bcd.reserve, "Target of strategy d")->capture_default_str();
  study->add_option("--report", study_report.report_dir,
                    "Also write a report (report.md, report.html, tables, figures) into this folder");
  study->add_option("--report-sweep", study_report.sweep_dirs,
                    "Sweep folder whose trade-off curves go into the report; repeatable")
      ->check(CLI::ExistingDirectory);

  sweep = app.add_subcommand("sweep", "A grid of penalty factors; writes sweep.json (points, Pareto fronts) and "
                                      "sweep.csv. Under mpirun the points are spread over the ranks");
  add_mission_options(sweep, sweep_request.p2, sweep_output);
  add_penalty_list(sweep, "--gear-penalty", sweep_request.gear_penalty, "phi_gear");
  add_penalty_list(sweep, "--start-penalty", sweep_request.start_penalty, "phi_start");
  add_penalty_list(sweep, "--reserve-penalty", sweep_request.reserve_penalty, "phi_reserve");

  tune = app.add_subcommand("tune", "Smallest penalty factors that meet driveability targets; writes tune.json");
  add_mission_options(tune, tune_request.p2, tune_output);
  tune->add_option("--target", tune_request.target,
                   "gear_shifts_per_min<1, engine_starts_per_min<0.67, torque_reserve_mean>=0.65 or "
                   "torque_reserve_mean>=fuel_optimal+0.075; repeatable")
      ->required();

  plot = app.add_subcommand("plot", "Figures (PNG and SVG) from study, solve or sweep folders");
  plot->add_option("--from", plot_from, "Result folder; repeatable (e.g. a study and its sweeps)")
      ->required()
      ->check(CLI::ExistingDirectory);
  plot->add_option("--out", plot_out, "Output folder")->required();

  auto* controller = app.add_subcommand("controller", "Causal controllers derived from DP solutions: rules and ECMS");
  controller->require_subcommand(1);
  controller_fit = controller->add_subcommand(
      "fit", "Fit gear schedule, engine on/off and split rules and the ECMS factors from DP result folders; writes "
             "rules.json");
  controller_fit->add_option("--from", controller_fit_request.from_dirs,
                             "Solve or study folder; repeatable (pooled per strategy)")
      ->required();
  controller_fit->add_option("--out", controller_fit_output.out, "Output folder")->required();
  controller_fit->add_flag("-q,--quiet", controller_fit_output.quiet, "No table on stdout");
  controller_run = controller->add_subcommand(
      "run", "Simulate a controller from rules.json on a mission; writes summary.json and trajectory.csv");
  add_mission_options(controller_run, controller_run_request.p2, controller_run_output);
  controller_run->add_option("--rules", controller_run_request.rules, "rules.json from `hevdp controller fit`")
      ->required();
  controller_run->add_option("--kind", controller_run_request.kind,
                             "rules, ecms (constant factor) or a-ecms (soc feedback)")
      ->capture_default_str();
  controller_run->add_option("--strategy", controller_run_request.strategy,
                             "Which fitted strategy (e.g. fuel_optimal; default: the first in the file); its "
                             "penalties are the run's");
  controller_run->add_option("--s0", controller_run_request.s0, "ECMS factor, g per unit soc (default: the fitted one)");
  controller_run->add_option("--kp", controller_run_request.kp, "A-ECMS gain, g per unit soc^2 (default: the fitted one)");

  auto* vehicle = app.add_subcommand("vehicle", "Built-in vehicles and vehicle files");
  vehicle->require_subcommand(1);
  vehicle_list = vehicle->add_subcommand("list", "The built-in vehicles, one line each");
  vehicle_export = vehicle->add_subcommand("export", "Write a vehicle's JSON and its maps as CSV tables");
  add_vehicle_option(vehicle_export, vehicle_choice);
  vehicle_export->add_option("--out", vehicle_out, "Output folder")->required();

  cycle = app.add_subcommand("cycle", "Duration, distance and phases of a mission; `cycle list`: the built-in ones");
  add_cycle_options(cycle, cycle_request);
  cycle_list = cycle->add_subcommand("list", "The built-in cycles and missions with duration and distance");

  devices = app.add_subcommand("devices", "List OpenCL platforms and devices with fp64 support and memory");
}

}  // namespace hevdp::cli
