#include "p2_solve.hpp"

#include <fmt/format.h>

#include <chrono>

#include "errors.hpp"
#include "p2_impossible_stages.hpp"

namespace hevdp {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

P2Solver::P2Solver(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, SolveSettings settings)
    : vehicle_(vehicle), cycle_(cycle), options_(options), settings_(std::move(settings)) {
  const auto start = std::chrono::steady_clock::now();
  problem_ = build_p2_problem(vehicle_, cycle_, options_);
  const std::vector<ImpossibleStage> impossible = find_impossible_stages(problem_, model_);
  if (!impossible.empty() && !options_.clip_impossible_stages)
    throw InputError(fmt::format(
        "mission {}: {} step(s) ask for more than the powertrain can deliver, at any soc (no control is feasible "
        "there, so no grid can solve the mission):{}\n--clip-infeasible drives them at the powertrain's limit instead",
        cycle_.name, impossible.size(), describe_impossible_stages(impossible)));
  if (!impossible.empty()) {
    wheel_energy_missed_J_ = clip_impossible_stages(problem_, model_, impossible);
    clipped_stages_ = static_cast<int>(impossible.size());
  }
  stage_ = dp::make_bellman_stage(problem_, model_, settings_.backend, settings_.notice);
  setup_seconds_ = seconds_since(start);
}

P2Run P2Solver::solve(const Penalties& penalties, const std::string& name, const dp::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  set_p2_penalties(problem_.params, penalties);
  options_.penalties = penalties;
  stage_->params_changed();
  const std::size_t limit = settings_.memory_limit_bytes ? settings_.memory_limit_bytes : dp::available_memory_bytes();
  const dp::Solution solution =
      dp::solve_backward(problem_, model_, *stage_, limit, progress ? progress : settings_.progress);
  const std::vector<dp_real> x0 = p2_initial_state(options_);
  const dp::ForwardResult forward = settings_.stored_policy ? dp::forward_stored_policy(problem_, model_, solution, x0)
                                                            : dp::forward_value_based(problem_, model_, solution, x0);
  P2Run run = describe_p2_run(vehicle_, cycle_, options_, problem_, forward);
  run.summary.name = name;
  run.summary.backend = stage_->backend_name();
  run.summary.device = stage_->device_name();
  run.summary.clipped_steps = clipped_stages_;
  run.summary.wheel_energy_missed_kJ = wheel_energy_missed_J_ / 1000.0;
  run.summary.solve_seconds = seconds_since(start);
  return run;
}

P2Run solve_p2(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const SolveSettings& settings,
               const std::string& name) {
  P2Solver solver(vehicle, cycle, options, settings);
  P2Run run = solver.solve(options.penalties, name);
  run.summary.solve_seconds += solver.setup_seconds();
  return run;
}

}  // namespace hevdp
