#include "cli/mission_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "cli/error_words.hpp"
#include "cli/option_checks.hpp"
#include "cli/progress.hpp"
#include "model/builtin_cycles.hpp"
#include "model/builtin_vehicles.hpp"
#include "model/errors.hpp"
#include "model/vehicle_io.hpp"

namespace hevdp::cli {

dp::UniformRange grid_option(const std::string& text, const std::string& field) {
  try {
    return dp::parse_range(text, "{" + field + "}");
  } catch (const InputError& e) {
    throw InputError(about_field(field), e.text());
  }
}

namespace {

P2Options p2_options(const MissionOptions& o, const Vehicle& vehicle) {
  P2Options p;
  p.soc_grid = grid_option(o.soc_grid, "soc_grid");
  p.alpha_grid = grid_option(o.alpha_grid, "alpha_grid");
  p.soc_init = o.soc_init;
  p.soc_final_min = o.soc_final_min;
  p.soc_final_max = o.soc_final_max;
  if (o.initial_gear < 1 || o.initial_gear > vehicle.n_gears())
    throw InputError(about_field("initial_gear"),
                     fmt::format("{{initial_gear}} {}: the vehicle has gears 1 to {}", o.initial_gear, vehicle.n_gears()));
  p.initial_gear = o.initial_gear - 1;
  p.final_soc_penalty_g = o.final_soc_penalty_g;
  p.brake_blending = o.brake_blending;
  p.clip_impossible_stages = o.clip_infeasible;
  return p;
}

bool talks(const MissionOptions& o, const ProcessGroup& group) { return !o.quiet && group.is_root(); }

}  // namespace

void add_vehicle_option(CLI::App* cmd, std::string& vehicle) {
  cmd->add_option("--vehicle", vehicle,
                  "Built-in vehicle (`hevdp vehicle list`) or vehicle JSON file (default: " +
                      default_builtin_vehicle().name + ")");
}

void add_cycle_options(CLI::App* cmd, MissionOptions& o) {
  auto* cycle = cmd->add_option("--cycle", o.cycles,
                                "Built-in cycle name (`hevdp cycle list`) or CSV file (time_s,speed_kmh); repeat to "
                                "drive several back to back (default: --mission artemis)");
  cmd->add_option("--mission", o.mission,
                  "Built-in mission or cycle by name (`hevdp cycle list`; default: artemis, the paper's)")
      ->excludes(cycle);
}

void add_mission_options(CLI::App* cmd, MissionOptions& o) {
  add_vehicle_option(cmd, o.vehicle);
  add_cycle_options(cmd, o);
  cmd->add_option("--soc-grid", o.soc_grid, "State-of-charge grid LO:STEP:HI")->capture_default_str();
  cmd->add_option("--alpha-grid", o.alpha_grid, "Torque-split grid LO:STEP:HI (alpha = T_eng / T_d)")
      ->capture_default_str();
  const CLI::Validator soc = finite_within(0, 1, "within [0, 1]");
  cmd->add_option("--soc-init", o.soc_init, "Initial state of charge")->check(soc)->capture_default_str();
  cmd->add_option("--soc-final-min", o.soc_final_min, "Lowest final soc (default: --soc-init, charge-sustaining)")
      ->check(soc);
  cmd->add_option("--soc-final-max", o.soc_final_max, "Highest final soc (default: top of --soc-grid)")->check(soc);
  cmd->add_option("--initial-gear", o.initial_gear, "Gear engaged before the first step")->capture_default_str();
  cmd->add_option("--final-soc-penalty", o.final_soc_penalty_g,
                  "Make the final soc window a terminal cost of G grams per unit soc outside it (default: a "
                  "constraint, through the level-set method)");
  cmd->add_flag("!--no-brake-blending", o.brake_blending,
                "Braking regenerates all the e-machine can (default: alpha in [0, 1] is the friction brakes' share)");
  cmd->add_flag("--clip-infeasible", o.clip_infeasible,
                "Drive steps that need more than the powertrain can deliver at its limit (default: refuse the "
                "mission, naming them)");
  // From 1 MiB (less cannot hold a solve) to 2^40 MiB (beyond, bytes overflow 64 bits).
  cmd->add_option("--memory-limit-mib", o.memory_limit_mib, "Memory the solve may use (default: what is available)")
      ->check(finite_within(1, 1099511627776.0, "from 1 to 2^40 MiB"));
  cmd->add_flag("--stored-policy", o.stored_policy,
                "Forward pass with the stored policy of the nearest grid state instead of re-evaluating controls");
  cmd->add_option("--export-dp", o.export_dp,
                  "Also write the grids, stage inputs, cost-to-go, violation and policy of every stage as HDF5 "
                  "(docs/export.md); study: FILE_<strategy>, sweep: FILE_point<i>; not for tune");
  cmd->add_option("--backend", o.backend.kind, "auto (OpenCL if usable, else CPU), opencl, cpu or reference")
      ->check(CLI::IsMember({"auto", "opencl", "cpu", "reference"}))
      ->capture_default_str();
  cmd->add_option("--device", o.backend.device, "OpenCL device number from `hevdp devices` (default: first with fp64)")
      ->check(device_number());
  cmd->add_option("--work-group-size", o.backend.opencl.local_size,
                  "OpenCL work-group size (0: the runtime's choice; default: 64 on GPUs, 2 on CPU devices)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--work-item-lanes", o.backend.opencl.lanes,
                  "soc states per OpenCL work item, 1 or 8 (vector types; default: 1 on GPUs, 8 on CPU devices)")
      ->check(CLI::IsMember({1, 8}));
  cmd->add_option("--opencl-cache", o.backend.opencl.program_cache,
                  "Built OpenCL programs: off, or the folder to keep them in (default: $HEVDP_OPENCL_CACHE_DIR, "
                  "else $XDG_CACHE_HOME/hevdp/opencl or ~/.cache/hevdp/opencl; HEVDP_OPENCL_CACHE=off: none)")
      ->check(CLI::NonexistentPath | CLI::ExistingDirectory | CLI::IsMember({"off"}));
  cmd->add_flag("-q,--quiet", o.quiet, "No progress display, tables or backend notice (warnings still print)");
  cmd->add_option("--out", o.out, "Output folder")->required();
}

Vehicle load_vehicle(const MissionOptions& o) { return choose_vehicle(o.vehicle, "--vehicle"); }

Cycle load_mission(const MissionOptions& o) {
  if (o.cycles.empty()) {
    try {
      return builtin_mission(o.mission.empty() ? kPaperMission : o.mission);
    } catch (const InputError& e) {
      throw InputError("--mission " + o.mission + ": " + e.what());
    }
  }
  std::vector<Cycle> parts;
  for (const auto& c : o.cycles) {
    // A name wins over a file of the same name in the working folder (./NAME reads the file).
    if (is_builtin_cycle(c)) {
      parts.push_back(builtin_cycle(c));
    } else if (std::filesystem::exists(c)) {
      parts.push_back(load_cycle_csv(c));
      const double offset = parts.back().phases.front().time_offset_s;
      if (offset != 0 && !o.quiet)
        fmt::print(stderr, "hevdp: {}: time starts at {:g} s; counted from there (file_time_offset_s in the mission)\n",
                   c, offset);
    } else {
      throw InputError("--cycle " + c + ": no such file, and no built-in cycle of that name (`hevdp cycle list`)");
    }
  }
  return join_mission(parts);
}

Cycle join_mission(const std::vector<Cycle>& parts) {
  std::string name;
  for (const Cycle& c : parts) name += (name.empty() ? "" : "+") + c.name;
  return concatenate(parts, name);
}

Setup load_setup(const MissionOptions& o, const ProcessGroup& group) {
  check_output_location(o.out, "--out");
  return make_setup(o, load_vehicle(o), load_mission(o), group);
}

Setup make_setup(const MissionOptions& o, Vehicle vehicle, Cycle mission, const ProcessGroup& group) {
  Setup s{std::move(vehicle), std::move(mission), {}};
  s.options = p2_options(o, s.vehicle);
  // Fuel per 100 km and the per-distance figures of a summary need a distance.
  if (!(s.cycle.distance_m() >= 1))
    throw InputError(fmt::format("mission {} covers {:.3g} m; a solve needs one that covers at least 1 m",
                                 s.cycle.name, s.cycle.distance_m()));
  if (talks(o, group))
    fmt::print(stderr, "vehicle {}, mission {}: {} intervals, {:.0f} s, {:.2f} km{}\n", s.vehicle.name, s.cycle.name,
               s.cycle.n_intervals(), s.cycle.duration_s(), s.cycle.distance_m() / 1000.0,
               group.size() > 1 ? fmt::format(", {} MPI ranks", group.size()) : "");
  return s;
}

SolveSettings solve_settings(const MissionOptions& o, const ProcessGroup& group) {
  SolveSettings s;
  if (o.memory_limit_mib) s.memory_limit_bytes = static_cast<std::size_t>(*o.memory_limit_mib * 1024 * 1024);
  s.stored_policy = o.stored_policy;
  s.full_store = o.export_dp.has_value();  // the export reads every stage's rows
  s.backend = o.backend;
  s.stop = o.stop;
  const bool talk = talks(o, group);
  const std::string prefix = group.size() > 1 ? fmt::format("rank {}: ", group.rank()) : "";
  s.notice = [talk, prefix](const std::string& message, bool warning) {
    if (!warning && !talk) return;
    end_progress_line();
    fmt::print(stderr, "hevdp: {}{}\n", prefix, word_notice(message, cli_option_name));
  };
  return s;
}

P2Run run_one(P2Solver& solver, const Penalties& penalties, const MissionOptions& o, const ProcessGroup& group,
              const std::string& name, const SolutionSink& sink) {
  ProgressBar bar(name, talks(o, group));
  if (o.progress) o.progress(name, 0, solver.n_stages());
  dp::Progress progress;  // none when nobody listens: the solve then runs no progress relay at all
  if (bar.enabled() || o.progress)
    progress = [&bar, &o, &name](int done, int total) {
      if (bar.enabled()) bar.update(done, total);
      if (o.progress) o.progress(name, done, total);
    };
  P2Run run = solver.solve(penalties, name, progress, sink);
  const P2Summary& sum = run.summary;
  const P2Options& opt = solver.options();
  const std::string window = fmt::format("[{}, {}]", opt.final_soc_min(), opt.final_soc_max());
  // The level-set value says no strategy meets the constraints from here,
  // and the one that comes closest (the forward pass followed it) misses
  // them too.
  // Violations below a millionth of a soc step are rounding (lerps of a zero
  // and a tiny value, stage after stage), not a constraint missed.
  const bool unreachable = sum.initial_violation > 1e-6 * opt.soc_grid.step;
  const bool window_is_constraint = !opt.final_soc_penalty_g.has_value();
  const bool misses = sum.soc_outside_grid > 0 || (window_is_constraint && !sum.soc_final_in_window);
  if (unreachable && misses) {
    const std::string closest =
        sum.soc_outside_grid > 0
            ? fmt::format("the strategy that comes closest leaves the soc grid [{}, {}] by up to {:.4f} from step {} "
                          "(t = {} s)",
                          opt.soc_grid.lo, opt.soc_grid.values().back(), sum.soc_outside_grid,
                          sum.first_step_outside_grid, run.steps.at(sum.first_step_outside_grid).time_s)
            : fmt::format("the strategy that comes closest ends at soc {:.4f}", sum.soc_final);
    throw InputError(fmt::format(
        "{}: no strategy on this mission keeps the soc within the grid [{}, {}] and ends in the final soc window {} "
        "from the initial soc {}: {}; lower --soc-final-min, raise --soc-init or widen --soc-grid",
        name, opt.soc_grid.lo, opt.soc_grid.values().back(), window, opt.soc_init, closest));
  }
  // The level-set value is infinite where the cost-to-go is: no strategy at
  // all from here, which a finer grid does not cure.
  if (!sum.feasible && !(sum.initial_violation < INFINITY))
    throw std::runtime_error(fmt::format(
        "{}: no strategy from the initial soc {} has a finite cost (the backward pass's cost-to-go is infinite "
        "there), so the forward pass finds no feasible control from step {} of {} (soc {:.6f}): some step ahead can "
        "be driven from too few socs of the grid for any strategy to reach them",
        name, opt.soc_init, sum.first_infeasible_step, run.steps.size(), run.steps.at(sum.first_infeasible_step).soc));
  if (!sum.feasible)
    throw std::runtime_error(fmt::format(
        "{}: the forward pass reaches a state with no feasible control at step {} of {} (soc {:.6f}) although the "
        "backward pass found the constraints can be met; make --soc-grid finer",
        name, sum.first_infeasible_step, run.steps.size(), run.steps.at(sum.first_infeasible_step).soc));
  if (unreachable) {
    // The strategy that comes closest meets every constraint after all: the
    // level-set value erred on the safe side by the grid's interpolation.
    end_progress_line();
    fmt::print(stderr,
               "hevdp: warning: {}: the backward pass found no strategy within the constraints from the initial soc "
               "(level-set value {:.3g}), yet the one that comes closest meets them (the grid's interpolation error); "
               "it was chosen for least violation first, so its fuel need not be optimal: a finer --soc-grid helps\n",
               name, sum.initial_violation);
  }
  if (sum.soc_outside_grid > 0) {
    end_progress_line();
    fmt::print(stderr,
               "hevdp: warning: {}: the soc leaves the grid [{}, {}] by up to {:.6f} from step {} (the grid's "
               "interpolation error; a finer --soc-grid narrows it)\n",
               name, opt.soc_grid.lo, opt.soc_grid.values().back(), sum.soc_outside_grid, sum.first_step_outside_grid);
  }
  if (!run.summary.soc_final_in_window) {
    end_progress_line();
    fmt::print(stderr, "hevdp: warning: {}: final soc {:.6f} lies outside the final window {}\n", name, sum.soc_final,
               window);
  }
  return run;
}

ResultFiles result_files(const Setup& setup) {
  ResultFiles files;
  files.add("vehicle.json", vehicle_to_json(setup.vehicle).dump(2) + "\n");
  return files;
}

}  // namespace hevdp::cli
