#include "cli/mission_options.hpp"

#include <fmt/format.h>

#include "cli/option_checks.hpp"
#include "cli/progress.hpp"
#include "model/default_vehicle.hpp"
#include "model/errors.hpp"
#include "model/vehicle_io.hpp"

namespace hevdp::cli {
namespace {

Vehicle load_vehicle(const MissionOptions& o) {
  if (o.vehicle_file.empty()) return default_vehicle();
  return load_vehicle_json(o.vehicle_file);
}

P2Options p2_options(const MissionOptions& o, const Vehicle& vehicle) {
  P2Options p;
  p.soc_grid = dp::parse_range(o.soc_grid, "--soc-grid");
  p.alpha_grid = dp::parse_range(o.alpha_grid, "--alpha-grid");
  p.soc_init = o.soc_init;
  p.soc_final_min = o.soc_final_min;
  p.soc_final_max = o.soc_final_max;
  if (o.initial_gear < 1 || o.initial_gear > vehicle.n_gears())
    throw InputError(fmt::format("--initial-gear {}: the vehicle has gears 1 to {}", o.initial_gear, vehicle.n_gears()));
  p.initial_gear = o.initial_gear - 1;
  return p;
}

bool talks(const MissionOptions& o, const ProcessGroup& group) { return !o.quiet && group.is_root(); }

}  // namespace

void add_mission_options(CLI::App* cmd, MissionOptions& o) {
  cmd->add_option("--vehicle", o.vehicle_file, "Vehicle JSON file (default: the built-in Table 1 vehicle)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--cycle", o.cycle_files, "Cycle CSV (time_s,speed_kmh); repeat to drive several back to back "
                                            "(default: the built-in NEDC)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--soc-grid", o.soc_grid, "State-of-charge grid LO:STEP:HI")->capture_default_str();
  cmd->add_option("--alpha-grid", o.alpha_grid, "Torque-split grid LO:STEP:HI (alpha = T_eng / T_d)")
      ->capture_default_str();
  const CLI::Validator soc = finite_within(0, 1, "within [0, 1]");
  cmd->add_option("--soc-init", o.soc_init, "Initial state of charge")->check(soc)->capture_default_str();
  cmd->add_option("--soc-final-min", o.soc_final_min, "Lowest final soc (default: --soc-init, charge-sustaining)")
      ->check(soc);
  cmd->add_option("--soc-final-max", o.soc_final_max, "Highest final soc (default: top of --soc-grid)")->check(soc);
  cmd->add_option("--initial-gear", o.initial_gear, "Gear engaged before the first step")->capture_default_str();
  // From 1 MiB (less cannot hold a solve) to 2^40 MiB (beyond, bytes overflow 64 bits).
  cmd->add_option("--memory-limit-mib", o.memory_limit_mib, "Memory the solve may use (default: what is available)")
      ->check(finite_within(1, 1099511627776.0, "from 1 to 2^40 MiB"));
  cmd->add_flag("--stored-policy", o.stored_policy,
                "Forward pass with the stored policy of the nearest grid state instead of re-evaluating controls");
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
  cmd->add_flag("-q,--quiet", o.quiet, "No progress bar, tables or backend notice (warnings still print)");
  cmd->add_option("--out", o.out, "Output folder")->required();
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

Setup load_setup(const MissionOptions& o, const ProcessGroup& group) {
  check_output_location(o.out, "--out");
  Setup s{load_vehicle(o), load_mission(o), {}};
  s.options = p2_options(o, s.vehicle);
  // Fuel per 100 km and the per-distance figures of a summary need a distance.
  if (!(s.cycle.distance_m() >= 1))
    throw InputError(fmt::format("mission {} covers {:.3g} m; a solve needs one that covers at least 1 m",
                                 s.cycle.name, s.cycle.distance_m()));
  if (talks(o, group))
    fmt::print(stderr, "mission {}: {} intervals, {:.0f} s, {:.2f} km{}\n", s.cycle.name, s.cycle.n_intervals(),
               s.cycle.duration_s(), s.cycle.distance_m() / 1000.0,
               group.size() > 1 ? fmt::format(", {} MPI ranks", group.size()) : "");
  return s;
}

SolveSettings solve_settings(const MissionOptions& o, const ProcessGroup& group) {
  SolveSettings s;
  if (o.memory_limit_mib) s.memory_limit_bytes = static_cast<std::size_t>(*o.memory_limit_mib * 1024 * 1024);
  s.stored_policy = o.stored_policy;
  s.backend = o.backend;
  const bool talk = talks(o, group);
  const std::string prefix = group.size() > 1 ? fmt::format("rank {}: ", group.rank()) : "";
  s.notice = [talk, prefix](const std::string& message, bool warning) {
    if (warning || talk) fmt::print(stderr, "hevdp: {}{}\n", prefix, message);
  };
  return s;
}

P2Run run_one(P2Solver& solver, const Penalties& penalties, const MissionOptions& o, const ProcessGroup& group,
              const std::string& name) {
  ProgressBar bar(name, talks(o, group));
  P2Run run = solver.solve(penalties, name, [&bar](int done, int total) { bar.update(done, total); });
  if (!run.summary.feasible) {
    const int step = run.summary.first_infeasible_step;
    throw std::runtime_error(fmt::format(
        "{}: {}; widen --soc-grid or make its step finer, or widen the final soc window", name,
        step == 0 ? std::string("no feasible strategy from the initial state (its cost-to-go is infinite on this grid)")
                  : fmt::format("the strategy reaches a state with no feasible control at step {} of {}", step,
                                run.steps.size())));
  }
  if (!run.summary.soc_final_in_window)
    fmt::print(stderr, "hevdp: warning: {}: final soc {:.4f} lies outside the final window [{}, {}]\n", name,
               run.summary.soc_final, solver.options().final_soc_min(), solver.options().final_soc_max());
  return run;
}

OutputDir result_folder(const MissionOptions& o, const Setup& setup) {
  OutputDir out(o.out);
  out.add("vehicle.json", vehicle_to_json(setup.vehicle).dump(2) + "\n");
  return out;
}

}  // namespace hevdp::cli
