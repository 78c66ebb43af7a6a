#include "cli/app.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "model/errors.hpp"

namespace hevdp::cli {
namespace {

const CLI::Validator& penalty_value() {
  static const CLI::Validator v = finite_within(0, 1e12, "from 0 to 1e12 g");
  return v;
}

void add_penalty(CLI::App* cmd, const std::string& name, double& value, const std::string& what) {
  cmd->add_option(name, value, what)->check(penalty_value())->capture_default_str();
}

void add_penalty_list(CLI::App* cmd, const std::string& name, std::vector<double>& values, const std::string& what) {
  cmd->add_option(name, values, what + " values, comma-separated")->delimiter(',')->check(penalty_value());
}

int fail(ProcessGroup& group, int code, const std::string& message) {
  fmt::print(stderr, "hevdp: {}{}\n", group.size() > 1 ? fmt::format("rank {}: ", group.rank()) : "", message);
  if (group.size() > 1) group.abort(code);  // the other ranks may be waiting for this one
  return code;
}

}  // namespace

int run(int argc, char** argv) {
  auto group = single_process();
  return run(argc, argv, *group);
}

int run(int argc, char** argv, ProcessGroup& group) {
  CLI::App app{"hevdp: dynamic programming for hybrid-vehicle energy management under driveability constraints"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hevdp 0.1.0");

  MissionOptions solve_opts;
  Penalties penalties;
  std::string name = "solve";
  auto* solve = app.add_subcommand("solve", "Solve one strategy and write summary.json and trajectory.csv");
  add_mission_options(solve, solve_opts);
  add_penalty(solve, "--gear-penalty", penalties.gear_g, "phi_gear: g of fuel per gear shift");
  add_penalty(solve, "--start-penalty", penalties.start_g, "phi_start: g per engine start");
  add_penalty(solve, "--reserve-penalty", penalties.reserve_g, "phi_reserve: g per step at full torque use");
  solve->add_option("--name", name, "Name recorded in the summary")->capture_default_str();

  MissionOptions study_opts;
  StudyRequest study_request;
  StudyFactors& factors = study_request.factors;
  StudyTargets& targets_bcd = study_request.targets;
  auto* study = app.add_subcommand("study", "The paper's four strategies a-d; writes study.json, both tables and "
                                            "the trajectories");
  add_mission_options(study, study_opts);
  add_penalty(study, "--study-gear-penalty", factors.gear_g, "phi_gear of strategy b");
  add_penalty(study, "--study-start-penalty", factors.start_g, "phi_start of strategy c");
  add_penalty(study, "--study-reserve-penalty", factors.reserve_g, "phi_reserve of strategy d");
  // Not `--tune`: Open MPI's mpirun takes `--tune` for itself wherever it appears.
  study->add_flag("--tune-penalties", study_request.tune,
                  "Tune b, c and d to their targets on this mission first (instead of the --study-*-penalty factors)");
  study->add_option("--target-b", targets_bcd.gear, "Target of strategy b")->capture_default_str();
  study->add_option("--target-c", targets_bcd.start, "Target of strategy c")->capture_default_str();
  study->add_option("--target-d", targets_bcd.reserve, "Target of strategy d")->capture_default_str();
  study->add_option("--report", study_request.report_dir,
                    "Also write a report (report.md, report.html, tables, figures) into this folder");
  study->add_option("--report-sweep", study_request.sweep_dirs,
                    "Sweep folder whose trade-off curves go into the report; repeatable")
      ->check(CLI::ExistingDirectory);

  MissionOptions sweep_opts;
  std::vector<double> sweep_gear, sweep_start, sweep_reserve;
  auto* sweep = app.add_subcommand(
      "sweep", "A grid of penalty factors; writes sweep.json (points, Pareto fronts) and sweep.csv. "
               "Under mpirun the points are spread over the ranks");
  add_mission_options(sweep, sweep_opts);
  add_penalty_list(sweep, "--gear-penalty", sweep_gear, "phi_gear");
  add_penalty_list(sweep, "--start-penalty", sweep_start, "phi_start");
  add_penalty_list(sweep, "--reserve-penalty", sweep_reserve, "phi_reserve");

  MissionOptions tune_opts;
  std::vector<std::string> targets;
  auto* tune = app.add_subcommand("tune", "Smallest penalty factors that meet driveability targets; writes tune.json");
  add_mission_options(tune, tune_opts);
  tune->add_option("--target", targets,
                   "gear_shifts_per_min<1, engine_starts_per_min<0.67, torque_reserve_mean>=0.65 or "
                   "torque_reserve_mean>=fuel_optimal+0.075; repeatable")
      ->required();

  std::vector<std::string> plot_from;
  std::string plot_out;
  auto* plot = app.add_subcommand("plot", "Figures (PNG and SVG) from study, solve or sweep folders");
  plot->add_option("--from", plot_from, "Result folder; repeatable (e.g. a study and its sweeps)")
      ->required()
      ->check(CLI::ExistingDirectory);
  plot->add_option("--out", plot_out, "Output folder")->required();

  std::string vehicle_file, vehicle_out;
  auto* vehicle = app.add_subcommand("vehicle", "Vehicle files");
  vehicle->require_subcommand(1);
  auto* vexport = vehicle->add_subcommand("export", "Write a vehicle's JSON and its maps as CSV tables");
  vexport->add_option("--vehicle", vehicle_file, "Vehicle JSON (default: built-in)")->check(CLI::ExistingFile);
  vexport->add_option("--out", vehicle_out, "Output folder")->required();

  std::vector<std::string> cycle_files;
  auto* cycle = app.add_subcommand("cycle", "Duration, distance and phases of a mission");
  cycle->add_option("--cycle", cycle_files, "Cycle CSV, repeatable (default: NEDC)")->check(CLI::ExistingFile);

  auto* devices = app.add_subcommand("devices", "List OpenCL platforms and devices with fp64 support and memory");

  try {
    app.parse(argc, argv);
    // Commands that are not spread over ranks run on the root only.
    const bool root = group.is_root();
    if (*devices) return root ? cmd_devices() : 0;
    if (*solve) return cmd_solve(solve_opts, penalties, name, group);
    if (*study) return cmd_study(study_opts, study_request, group);
    if (*sweep) return cmd_sweep(sweep_opts, sweep_gear, sweep_start, sweep_reserve, group);
    if (*tune) return cmd_tune(tune_opts, targets, group);
    if (*plot) return root ? cmd_plot(plot_from, plot_out) : 0;
    if (*vexport) return root ? cmd_vehicle_export(vehicle_file, vehicle_out) : 0;
    if (*cycle) return root ? cmd_cycle_info(cycle_files) : 0;
  } catch (const CLI::ParseError& e) {
    const int code = group.is_root() ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    return fail(group, 2, fmt::format("error: {}", e.what()));
  } catch (const std::exception& e) {
    return fail(group, 1, fmt::format("failed: {}", e.what()));
  }
  return 1;
}

}  // namespace hevdp::cli
