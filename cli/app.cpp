#include "cli/app.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "cli/output_dir.hpp"
#include "cli/progress.hpp"
#include "cli/report.hpp"
#include "model/default_vehicle.hpp"
#include "model/errors.hpp"
#include "model/p2_solve.hpp"
#include "model/p2_study.hpp"
#include "model/p2_tuning.hpp"
#include "host/opencl_device.hpp"
#include "model/vehicle_io.hpp"

namespace hevdp::cli {
namespace {

// Options shared by solve and study.
struct MissionOptions {
  std::string vehicle_file;
  std::vector<std::string> cycle_files;
  std::string soc_grid = "0.4:0.001:0.8";
  std::string alpha_grid = "0:0.05:2";
  double soc_init = 0.6;
  double soc_final_min = -1;  // negative: charge-sustaining (soc_init)
  double soc_final_max = -1;  // negative: top of the grid
  int initial_gear = 1;
  double memory_limit_mib = 0;
  bool stored_policy = false;
  dp::BackendChoice backend;
  bool quiet = false;
  std::string out;
};

void add_mission_options(CLI::App* cmd, MissionOptions& o) {
  cmd->add_option("--vehicle", o.vehicle_file, "Vehicle JSON file (default: the built-in Table 1 vehicle)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cycle", o.cycle_files, "Cycle CSV (time_s,speed_kmh); repeat to drive several back to back "
                                            "(default: the built-in NEDC)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--soc-grid", o.soc_grid, "State-of-charge grid LO:STEP:HI")->capture_default_str();
  cmd->add_option("--alpha-grid", o.alpha_grid, "Torque-split grid LO:STEP:HI (alpha = T_eng / T_d)")
      ->capture_default_str();
  cmd->add_option("--soc-init", o.soc_init, "Initial state of charge")->capture_default_str();
  cmd->add_option("--soc-final-min", o.soc_final_min, "Lowest final soc (default: --soc-init, charge-sustaining)");
  cmd->add_option("--soc-final-max", o.soc_final_max, "Highest final soc (default: top of --soc-grid)");
  cmd->add_option("--initial-gear", o.initial_gear, "Gear engaged before the first step")->capture_default_str();
  cmd->add_option("--memory-limit-mib", o.memory_limit_mib, "Memory the solve may use (default: what is available)");
  cmd->add_flag("--stored-policy", o.stored_policy,
                "Forward pass with the stored policy of the nearest grid state instead of re-evaluating controls");
  cmd->add_option("--backend", o.backend.kind, "auto (OpenCL if usable, else CPU), opencl or cpu")
      ->check(CLI::IsMember({"auto", "opencl", "cpu", "reference"}))
      ->capture_default_str();
  cmd->add_option("--device", o.backend.device, "OpenCL device number from `hevdp devices` (default: first with fp64)");
  cmd->add_option("--work-group-size", o.backend.opencl.local_size, "OpenCL work-group size (0: the runtime's choice)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", o.quiet, "No progress bar, tables or backend notice (warnings still print)");
  cmd->add_option("--out", o.out, "Output folder")->required();
}

Vehicle load_vehicle(const MissionOptions& o) {
  if (o.vehicle_file.empty()) return default_vehicle();
  return load_vehicle_json(o.vehicle_file);
}

Cycle load_mission(const MissionOptions& o) {
  if (o.cycle_files.empty()) return nedc();
  std::vector<Cycle> parts;
  std::string name;
  for (const auto& f : o.cycle_files) {
    parts.push_back(load_cycle_csv(f));
    name += (name.empty() ? "" : "+") + parts.back().name;
  }
  return concatenate(parts, name);
}

P2Options p2_options(const MissionOptions& o, const Vehicle& vehicle) {
  P2Options p;
  p.soc_grid = dp::parse_range(o.soc_grid, "--soc-grid");
  p.alpha_grid = dp::parse_range(o.alpha_grid, "--alpha-grid");
  p.soc_init = o.soc_init;
  if (o.soc_final_min >= 0) p.soc_final_min = o.soc_final_min;
  if (o.soc_final_max >= 0) p.soc_final_max = o.soc_final_max;
  if (o.initial_gear < 1 || o.initial_gear > vehicle.n_gears())
    throw InputError(fmt::format("--initial-gear {}: the vehicle has gears 1 to {}", o.initial_gear, vehicle.n_gears()));
  p.initial_gear = o.initial_gear - 1;
  return p;
}

SolveSettings solve_settings(const MissionOptions& o) {
  SolveSettings s;
  s.memory_limit_bytes = static_cast<std::size_t>(o.memory_limit_mib * 1024 * 1024);
  s.stored_policy = o.stored_policy;
  s.backend = o.backend;
  const bool quiet = o.quiet;
  s.notice = [quiet](const std::string& message, bool warning) {
    if (warning || !quiet) fmt::print(stderr, "hevdp: {}\n", message);
  };
  return s;
}

void print_mission(const Cycle& cycle, bool quiet) {
  if (quiet) return;
  fmt::print(stderr, "mission {}: {} intervals, {:.0f} s, {:.2f} km\n", cycle.name, cycle.n_intervals(),
             cycle.duration_s(), cycle.distance_m() / 1000.0);
}

// What every solving command starts from: vehicle, mission and options.
struct Setup {
  Vehicle vehicle;
  Cycle cycle;
  P2Options options;
};

Setup load_setup(const MissionOptions& o) {
  Setup s{load_vehicle(o), load_mission(o), {}};
  s.options = p2_options(o, s.vehicle);
  print_mission(s.cycle, o.quiet);
  return s;
}

P2Run run_one(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const MissionOptions& o,
              const std::string& name) {
  SolveSettings settings = solve_settings(o);
  ProgressBar bar(name, !o.quiet);
  settings.progress = [&bar](int done, int total) { bar.update(done, total); };
  P2Run run = solve_p2(vehicle, cycle, options, settings, name);
  if (!run.summary.feasible)
    throw std::runtime_error(fmt::format("{}: no feasible strategy from the initial state (the cost-to-go is infinite): "
                                         "widen --soc-grid or the final soc window",
                                         name));
  if (!run.summary.soc_final_in_window)
    fmt::print(stderr, "hevdp: warning: {}: final soc {:.4f} lies outside the final window [{}, {}]\n", name,
               run.summary.soc_final, options.final_soc_min(), options.final_soc_max());
  return run;
}

int cmd_solve(const MissionOptions& o, const Penalties& penalties, const std::string& name) {
  Setup setup = load_setup(o);
  const Vehicle& vehicle = setup.vehicle;
  const Cycle& cycle = setup.cycle;
  P2Options& options = setup.options;
  options.penalties = penalties;
  const P2Run run = run_one(vehicle, cycle, options, o, name);
  OutputDir out(o.out);
  out.add("summary.json", summary_json(run.summary).dump(2) + "\n");
  out.add("trajectory.csv", trajectory_csv(run));
  out.commit();
  if (!o.quiet) std::cout << performance_table_markdown({run.summary});
  return 0;
}

int cmd_study(const MissionOptions& o, const StudyFactors& factors) {
  const Setup setup = load_setup(o);
  const Vehicle& vehicle = setup.vehicle;
  const Cycle& cycle = setup.cycle;
  const P2Options& base = setup.options;
  std::vector<P2Summary> summaries;
  std::vector<P2Run> runs;
  for (const Strategy& s : paper_strategies(factors)) {
    P2Options options = base;
    options.penalties = s.penalties;
    runs.push_back(run_one(vehicle, cycle, options, o, s.name));
    summaries.push_back(runs.back().summary);
  }
  nlohmann::ordered_json study;
  study["cycle"] = cycle.name;
  study["distance_km"] = cycle.distance_m() / 1000.0;
  study["duration_s"] = cycle.duration_s();
  study["vehicle"] = vehicle.name;
  study["strategies"] = nlohmann::ordered_json::array();
  for (const auto& s : summaries) study["strategies"].push_back(summary_json(s));
  const std::string table2 = performance_table_markdown(summaries);
  const std::string table3 = mode_share_table_markdown(summaries);
  OutputDir out(o.out);
  out.add("study.json", study.dump(2) + "\n");
  out.add("table_performance.md", table2);
  out.add("table_performance.csv", performance_table_csv(summaries));
  out.add("table_mode_shares.md", table3);
  out.add("table_mode_shares.csv", mode_share_table_csv(summaries));
  for (const auto& r : runs) out.add("trajectory_" + r.summary.name + ".csv", trajectory_csv(r));
  out.commit();
  if (!o.quiet)
    std::cout << "Fuel economy and driveability (Table 2 analogue)\n\n"
              << table2 << "\nTime share of each operating mode (Table 3 analogue)\n\n"
              << table3 << "\n"
              << paper_tables_markdown();
  return 0;
}

// Solves one point of a sweep or tuning run, with its own progress bar.
P2Summary solve_point(const Vehicle& vehicle, const Cycle& cycle, P2Options options, const MissionOptions& o,
                      const Penalties& penalties, const std::string& label) {
  options.penalties = penalties;
  return run_one(vehicle, cycle, options, o, label).summary;
}

int cmd_sweep(const MissionOptions& o, const std::vector<double>& gear, const std::vector<double>& start,
              const std::vector<double>& reserve) {
  const Setup setup = load_setup(o);
  const Vehicle& vehicle = setup.vehicle;
  const Cycle& cycle = setup.cycle;
  const P2Options& base = setup.options;
  const std::vector<Penalties> grid = sweep_points(gear, start, reserve);
  std::vector<P2Summary> points;
  for (size_t i = 0; i < grid.size(); ++i)
    points.push_back(solve_point(vehicle, cycle, base, o, grid[i],
                                 fmt::format("point {}/{} ({}, {}, {} g)", i + 1, grid.size(), grid[i].gear_g,
                                             grid[i].start_g, grid[i].reserve_g)));
  nlohmann::ordered_json j;
  j["cycle"] = cycle.name;
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& p : points) j["points"].push_back(summary_json(p));
  for (const char* metric : {"gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean"})
    j["pareto"][metric] = pareto_front(points, metric);
  j["pareto_note"] = "indices into points of those not dominated in (fuel_g, metric)";
  OutputDir out(o.out);
  out.add("sweep.json", j.dump(2) + "\n");
  out.add("sweep.csv", sweep_csv(points));
  out.commit();
  if (!o.quiet) std::cout << sweep_csv(points);
  return 0;
}

int cmd_tune(const MissionOptions& o, const std::vector<std::string>& target_texts) {
  std::vector<Target> targets;
  for (const auto& t : target_texts) targets.push_back(parse_target(t));
  const Setup setup = load_setup(o);
  const Vehicle& vehicle = setup.vehicle;
  const Cycle& cycle = setup.cycle;
  const P2Options& base = setup.options;
  int solves = 0;
  const TuneResult r = tune_penalties(targets, [&](const Penalties& p) {
    ++solves;
    return solve_point(vehicle, cycle, base, o, p,
                       fmt::format("tune solve {} ({}, {}, {} g)", solves, p.gear_g, p.start_g, p.reserve_g));
  });
  nlohmann::ordered_json j;
  j["targets"] = target_texts;
  j["penalties"] = {{"gear", r.penalties.gear_g}, {"start", r.penalties.start_g}, {"reserve", r.penalties.reserve_g}};
  j["fuel_increase"] = r.fuel_increase;
  j["solves"] = r.solves;
  j["summary"] = summary_json(r.summary);
  j["fuel_optimal"] = summary_json(r.fuel_optimal);
  j["history"] = nlohmann::ordered_json::array();
  for (const auto& [p, s] : r.history)
    j["history"].push_back({{"penalties", {{"gear", p.gear_g}, {"start", p.start_g}, {"reserve", p.reserve_g}}},
                            {"fuel_g", s.fuel_g},
                            {"gear_shifts_per_min", s.gear_shifts_per_min},
                            {"engine_starts_per_min", s.engine_starts_per_min},
                            {"torque_reserve_mean", s.torque_reserve_mean}});
  OutputDir out(o.out);
  out.add("tune.json", j.dump(2) + "\n");
  out.commit();
  if (!o.quiet)
    fmt::print("penalties (gear, start, reserve) = ({}, {}, {}) g: fuel {:+.2f} % against fuel-optimal, {} solves\n",
               r.penalties.gear_g, r.penalties.start_g, r.penalties.reserve_g, 100 * r.fuel_increase, r.solves);
  return 0;
}

int cmd_vehicle_export(const std::string& vehicle_file, const std::string& out_dir) {
  const Vehicle vehicle = vehicle_file.empty() ? default_vehicle() : load_vehicle_json(vehicle_file);
  validate_vehicle(vehicle, vehicle_file.empty() ? "built-in vehicle" : vehicle_file);
  std::filesystem::create_directories(out_dir);
  save_vehicle_json(vehicle, (std::filesystem::path(out_dir) / "vehicle.json").string());
  export_vehicle_maps_csv(vehicle, (std::filesystem::path(out_dir) / "maps").string());
  return 0;
}

int cmd_devices() {
  const std::vector<dp::OpenClDevice> devices = dp::list_opencl_devices();
  if (devices.empty()) {
    fmt::print("no OpenCL platform or device found; `--backend auto` uses the CPU reference\n");
    return 0;
  }
  fmt::print("| device | platform | name | type | fp64 | global memory MiB | largest buffer MiB | version |\n");
  fmt::print("|---|---|---|---|---|---|---|---|\n");
  for (const auto& d : devices)
    fmt::print("| {} | {} | {} | {} | {} | {:.0f} | {:.0f} | {} |\n", d.index, d.platform, d.name,
               d.is_gpu ? "gpu" : "other", d.fp64 ? "yes" : "no", d.global_memory_bytes / 1048576.0,
               d.max_allocation_bytes / 1048576.0, d.version);
  return 0;
}

int cmd_cycle_info(const std::vector<std::string>& files) {
  MissionOptions o;
  o.cycle_files = files;
  const Cycle c = load_mission(o);
  fmt::print("{}: {} intervals of {} s, {:.0f} s ({:.1f} min), {:.3f} km\n", c.name, c.n_intervals(), c.dt_s,
             c.duration_s(), c.duration_s() / 60, c.distance_m() / 1000);
  for (const auto& p : c.phases) fmt::print("  phase {}: samples {}..{}\n", p.name, p.first_sample, p.last_sample);
  return 0;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"hevdp: dynamic programming for hybrid-vehicle energy management under driveability constraints"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hevdp 0.1.0");

  MissionOptions solve_opts;
  Penalties penalties;
  std::string name = "solve";
  auto* solve = app.add_subcommand("solve", "Solve one strategy and write summary.json and trajectory.csv");
  add_mission_options(solve, solve_opts);
  solve->add_option("--gear-penalty", penalties.gear_g, "phi_gear: g of fuel per gear shift")->capture_default_str();
  solve->add_option("--start-penalty", penalties.start_g, "phi_start: g per engine start")->capture_default_str();
  solve->add_option("--reserve-penalty", penalties.reserve_g, "phi_reserve: g per step at full torque use")
      ->capture_default_str();
  solve->add_option("--name", name, "Name recorded in the summary")->capture_default_str();

  MissionOptions study_opts;
  StudyFactors factors;
  auto* study = app.add_subcommand("study", "The paper's four strategies a-d; writes study.json and both tables");
  add_mission_options(study, study_opts);
  study->add_option("--study-gear-penalty", factors.gear_g, "phi_gear of strategy b")->capture_default_str();
  study->add_option("--study-start-penalty", factors.start_g, "phi_start of strategy c")->capture_default_str();
  study->add_option("--study-reserve-penalty", factors.reserve_g, "phi_reserve of strategy d")->capture_default_str();

  MissionOptions sweep_opts;
  std::vector<double> sweep_gear, sweep_start, sweep_reserve;
  auto* sweep = app.add_subcommand("sweep", "A grid of penalty factors; writes sweep.json (points, Pareto fronts) and sweep.csv");
  add_mission_options(sweep, sweep_opts);
  sweep->add_option("--gear-penalty", sweep_gear, "phi_gear values, comma-separated")->delimiter(',');
  sweep->add_option("--start-penalty", sweep_start, "phi_start values, comma-separated")->delimiter(',');
  sweep->add_option("--reserve-penalty", sweep_reserve, "phi_reserve values, comma-separated")->delimiter(',');

  MissionOptions tune_opts;
  std::vector<std::string> targets;
  auto* tune = app.add_subcommand("tune", "Smallest penalty factors that meet driveability targets; writes tune.json");
  add_mission_options(tune, tune_opts);
  tune->add_option("--target", targets,
                   "gear_shifts_per_min<1, engine_starts_per_min<0.67 or torque_reserve_mean>=0.65; repeatable")
      ->required();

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
    if (*devices) return cmd_devices();
    if (*solve) return cmd_solve(solve_opts, penalties, name);
    if (*study) return cmd_study(study_opts, factors);
    if (*sweep) return cmd_sweep(sweep_opts, sweep_gear, sweep_start, sweep_reserve);
    if (*tune) return cmd_tune(tune_opts, targets);
    if (*vexport) return cmd_vehicle_export(vehicle_file, vehicle_out);
    if (*cycle) return cmd_cycle_info(cycle_files);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    fmt::print(stderr, "hevdp: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hevdp: failed: {}\n", e.what());
    return 1;
  }
  return 1;
}

}  // namespace hevdp::cli
