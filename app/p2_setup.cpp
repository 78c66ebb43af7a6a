#include "app/p2_setup.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "app/field_checks.hpp"
#include "app/mission_cycles.hpp"
#include "model/cycles/builtin_cycles.hpp"
#include "model/vehicles/builtin_vehicles.hpp"
#include "host/input_error.hpp"
#include "model/vehicles/vehicle_io.hpp"

namespace hevdp::app {
namespace {

P2Options p2_options(const P2Request& r, const Vehicle& vehicle) {
  P2Options p;
  p.soc_grid = r.soc_grid;
  p.alpha_grid = r.alpha_grid;
  p.soc_init = r.soc_init;
  p.soc_final_min = r.soc_final_min;
  p.soc_final_max = r.soc_final_max;
  if (r.initial_gear < 1 || r.initial_gear > vehicle.n_gears())
    throw InputError(about_field("initial_gear"),
                     fmt::format("{{initial_gear}} {}: the vehicle has gears 1 to {}", r.initial_gear, vehicle.n_gears()));
  p.initial_gear = r.initial_gear - 1;
  p.final_soc_penalty_g = r.final_soc_penalty;
  p.brake_blending = r.brake_blending;
  p.clip_impossible_stages = r.clip_infeasible;
  return p;
}

}  // namespace

void check_p2_request(const P2Request& r) {
  check_grid(r.soc_grid, "soc_grid");
  check_grid(r.alpha_grid, "alpha_grid");
  check_number(r.soc_init, 0, 1, "soc_init", "within [0, 1]");
  if (r.soc_final_min) check_number(*r.soc_final_min, 0, 1, "soc_final_min", "within [0, 1]");
  if (r.soc_final_max) check_number(*r.soc_final_max, 0, 1, "soc_final_max", "within [0, 1]");
  if (r.final_soc_penalty) check_number(*r.final_soc_penalty, 0, 1e12, "final_soc_penalty", "from 0 to 1e12 g");
  check_memory_limit(r.memory_limit_mib);
  check_cycle_choice(r.cycle, r.cycle_given, r.mission);
  check_backend_choice(r.backend);
}

void check_penalties(const Penalties& p, const std::string& prefix) {
  check_number(p.gear_g, 0, 1e12, prefix + "gear_penalty", "from 0 to 1e12 g");
  check_number(p.start_g, 0, 1e12, prefix + "start_penalty", "from 0 to 1e12 g");
  check_number(p.reserve_g, 0, 1e12, prefix + "reserve_penalty", "from 0 to 1e12 g");
}

Vehicle load_vehicle(const P2Request& r) {
  if (r.vehicle_given) return *r.vehicle_given;
  try {
    return choose_vehicle(r.vehicle, "{vehicle}");
  } catch (const InputError& e) {
    throw e.about_field_if_none("vehicle");
  }
}

Cycle load_mission(const P2Request& r, RunListener& listener) {
  const bool none = r.cycle.empty() && !r.cycle_given && r.mission.empty();
  return load_cycles(r.cycle, r.cycle_given, none ? kPaperMission : r.mission, listener);
}

Setup load_setup(const P2Request& r, RunListener& listener, const ProcessGroup& group) {
  check_p2_request(r);
  return load_setup(r, load_vehicle(r), listener, group);
}

Setup load_setup(const P2Request& r, Vehicle vehicle, RunListener& listener, const ProcessGroup& group) {
  Setup s{std::move(vehicle), load_mission(r, listener), {}};
  s.options = p2_options(r, s.vehicle);
  // Fuel per 100 km and the per-distance figures of a summary need a distance.
  if (!(s.cycle.distance_m() >= 1))
    throw InputError(fmt::format("mission {} covers {:.3g} m; a solve needs one that covers at least 1 m",
                                 s.cycle.name, s.cycle.distance_m()));
  listener.notice(fmt::format("vehicle {}, mission {}: {} intervals, {:.0f} s, {:.2f} km{}", s.vehicle.name,
                              s.cycle.name, s.cycle.n_intervals(), s.cycle.duration_s(), s.cycle.distance_m() / 1000.0,
                              group.size() > 1 ? fmt::format(", {} MPI ranks", group.size()) : ""),
                  false);
  return s;
}

ResultFiles setup_files(const Setup& setup) {
  ResultFiles files;
  files.add("vehicle.json", vehicle_to_json(setup.vehicle).dump(2) + "\n");
  return files;
}

SolveSettings solve_settings(const P2Request& r, RunListener& listener) {
  SolveSettings s;
  s.memory_limit_bytes = memory_limit_bytes(r.memory_limit_mib);
  s.stored_policy = r.stored_policy;
  s.full_store = r.export_dp.has_value();  // the export reads every stage's rows
  s.backend = r.backend;
  s.stop = listener.stop;
  s.notice = [&listener](const std::string& message, bool warning) { listener.notice(message, warning); };
  return s;
}

P2Run run_one(P2Solver& solver, const Penalties& penalties, RunListener& listener, const std::string& name,
              const SolutionSink& sink) {
  if (listener.wants_progress()) listener.progress(name, 0, solver.n_stages());
  dp::Progress progress;  // none when nobody listens: the solve then runs no progress relay at all
  if (listener.wants_progress())
    progress = [&listener, &name](int done, int total) { listener.progress(name, done, total); };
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
    throw InputError(
        {{"soc_final_min", "soc_init", "soc_grid"}, {}, 0},
        fmt::format("{}: no strategy on this mission keeps the soc within the grid [{}, {}] and ends in the final soc "
                    "window {} from the initial soc {}: {}; lower {{soc_final_min}}, raise {{soc_init}} or widen "
                    "{{soc_grid}}",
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
        "backward pass found the constraints can be met; make the soc grid finer",
        name, sum.first_infeasible_step, run.steps.size(), run.steps.at(sum.first_infeasible_step).soc));
  if (unreachable)
    // The strategy that comes closest meets every constraint after all: the
    // level-set value erred on the safe side by the grid's interpolation.
    listener.notice(fmt::format("{}: the backward pass found no strategy within the constraints from the initial soc "
                                "(level-set value {:.3g}), yet the one that comes closest meets them (the grid's "
                                "interpolation error); it was chosen for least violation first, so its fuel need not "
                                "be optimal: a finer {{soc_grid}} helps",
                                name, sum.initial_violation),
                    true);
  if (sum.soc_outside_grid > 0)
    listener.notice(fmt::format("{}: the soc leaves the grid [{}, {}] by up to {:.6f} from step {} (the grid's "
                                "interpolation error; a finer {{soc_grid}} narrows it)",
                                name, opt.soc_grid.lo, opt.soc_grid.values().back(), sum.soc_outside_grid,
                                sum.first_step_outside_grid),
                    true);
  if (!run.summary.soc_final_in_window)
    listener.notice(fmt::format("{}: final soc {:.9g} lies outside the final window {}", name, sum.soc_final, window),
                    true);
  return run;
}

}  // namespace hevdp::app
