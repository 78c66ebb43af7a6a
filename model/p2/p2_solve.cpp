#include "model/p2/p2_solve.hpp"

#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "model/p2/p2_costate.hpp"
#include "model/p2/p2_problem.hpp"

#include "host/input_error.hpp"
#include "model/p2/p2_impossible_stages.hpp"

namespace hevdp {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

dp::ProblemShape p2_problem_shape(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options) {
  dp::ProblemShape s;
  s.state_grid.add_continuous("soc", options.soc_grid);
  s.state_grid.add_discrete("previous_gear", vehicle.n_gears(), /*memory=*/true);
  s.state_grid.add_discrete("previous_engine_on", 2, /*memory=*/true);
  s.control_sizes = {options.alpha_grid.count(), vehicle.n_gears()};
  s.n_stages = cycle.n_intervals();
  s.n_exo = P2_N_EXO;
  s.n_params = pack_p2_params(vehicle, options.penalties, cycle.dt_s).size();
  // A P2Step, and its trajectory.csv row and JSON text (a study holds four).
  s.result_bytes_per_stage = sizeof(P2Step) + 4 * 512;
  return s;
}

dp::MemoryEstimate p2_memory_estimate(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                                      const dp::BackendChoice& backend) {
  const dp::ProblemShape shape = p2_problem_shape(vehicle, cycle, options);
  const P2Model model;
  return dp::estimate_memory(shape, model, dp::stage_bytes(shape, model, backend));
}

dp::MemoryEstimate p2_memory_plan(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                                  const dp::BackendChoice& backend, std::size_t limit_bytes, bool full_store) {
  if (full_store) {
    const dp::MemoryEstimate full = p2_memory_estimate(vehicle, cycle, options, backend);
    dp::check_memory(full, limit_bytes);
    return full;
  }
  const dp::ProblemShape shape = p2_problem_shape(vehicle, cycle, options);
  const P2Model model;
  return dp::plan_memory(shape, model, dp::stage_bytes(shape, model, backend), limit_bytes);
}

P2Solver::P2Solver(Vehicle vehicle, Cycle cycle, P2Options options, SolveSettings settings)
    : vehicle_(std::move(vehicle)), cycle_(std::move(cycle)), options_(std::move(options)),
      settings_(std::move(settings)) {
  const auto start = std::chrono::steady_clock::now();
  const dp::ProblemShape shape = p2_problem_shape(vehicle_, cycle_, options_);
  const dp::StageKind kind = dp::stage_kind_of(settings_.backend);
  const int batch = settings_.backend.opencl.batch_stages;
  dp::check_index_range(shape, model_, kind, batch);
  memory_limit_ = settings_.memory_limit_bytes ? settings_.memory_limit_bytes : dp::available_memory_bytes();
  estimate_ = p2_memory_plan(vehicle_, cycle_, options_, settings_.backend, memory_limit_, settings_.full_store);
  if (settings_.notice) {
    const double evaluations = dp::backward_evaluations(shape, kind);
    const double seconds = dp::rough_backward_seconds(evaluations, kind, std::thread::hardware_concurrency());
    settings_.notice(fmt::format("memory estimate: {:.1f} MiB ({}); backward pass: {:.3g} (state, control) "
                                 "evaluations per solve, roughly {:.2g} s on {} cores",
                                 estimate_.total() / 1048576.0, estimate_.breakdown(), evaluations, seconds,
                                 std::thread::hardware_concurrency()),
                     false);
  }
  problem_ = build_p2_problem(vehicle_, cycle_, options_);
  const ClippedStages clipped =
      refuse_or_clip_impossible_stages(problem_, model_, cycle_.name, options_.clip_impossible_stages);
  wheel_energy_missed_J_ = clipped.wheel_energy_missed_J;
  clipped_stages_ = clipped.count;
  stage_ = dp::make_bellman_stage(problem_, model_, settings_.backend, settings_.notice);
  stage_->set_stop_flag(settings_.stop);
  setup_seconds_ = seconds_since(start);
}

P2Run P2Solver::solve(const Penalties& penalties, const std::string& name, const dp::Progress& progress,
                      const SolutionSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  set_p2_penalties(problem_.params, penalties);
  options_.penalties = penalties;
  stage_->params_changed();
  // The mode the estimate picked; its check came before the problem was built.
  const dp::Solution solution = dp::solve_backward_with(problem_, model_, *stage_, estimate_.checkpoint_spacing,
                                                        progress ? progress : settings_.progress);
  solution.set_checkpoint_recompute(settings_.checkpoint_recompute);
  const std::vector<dp_real> x0 = p2_initial_state(options_);
  // The costate as the forward pass goes, while each step's rows are at hand:
  // a checkpointed solution would recompute every segment for a second pass.
  std::vector<P2CostateSample> costate;
  const dp::StepObserver costate_step = [&](int k, const dp::ForwardResult& so_far) {
    costate.push_back(p2_costate_at(problem_, solution, so_far, k, cycle_.dt_s));
  };
  const dp::ForwardResult forward = settings_.stored_policy
                                        ? dp::forward_stored_policy(problem_, model_, solution, x0, costate_step)
                                        : dp::forward_value_based(problem_, model_, solution, x0, costate_step);
  P2Run run = describe_p2_run(vehicle_, cycle_, options_, problem_, forward);
  run.costate = std::move(costate);
  run.summary.name = name;
  run.summary.backend = stage_->backend_name();
  run.summary.device = stage_->device_name();
  run.summary.clipped_steps = clipped_stages_;
  run.summary.checkpoint_spacing = estimate_.checkpoint_spacing;
  run.summary.checkpoints = estimate_.checkpoints;
  run.summary.recomputed = solution.recompute_counts();
  run.summary.wheel_energy_missed_kJ = wheel_energy_missed_J_ / 1000.0;
  run.summary.solve_seconds = seconds_since(start);
  if (sink) sink(problem_, solution, run);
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
