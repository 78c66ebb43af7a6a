#include "model/shev/shev_solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "host/input_error.hpp"
#include "model/shev/shev_driveline.hpp"
#include "model/shev/shev_impossible_stages.hpp"
#include "model/shev/shev_physics.h"

namespace hevdp::shev {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

dp::MemoryEstimate shev_memory_estimate(const ShevData& data, const ShevOptions& options,
                                        const dp::BackendChoice& backend) {
  const dp::ProblemShape shape = shev_problem_shape(data, options);
  const ShevModel model;
  return dp::estimate_memory(shape, model, dp::stage_bytes(shape, model, backend));
}

ShevSolver::ShevSolver(ShevData data, ShevOptions options, ShevSettings settings)
    : data_(std::move(data)), options_(std::move(options)), settings_(std::move(settings)) {
  const auto start = std::chrono::steady_clock::now();
  check_shev_options(data_, options_);
  const dp::ProblemShape shape = shev_problem_shape(data_, options_);
  const dp::StageKind kind = dp::stage_kind_of(settings_.backend);
  dp::check_index_range(shape, model_, kind, settings_.backend.opencl.batch_stages);
  memory_limit_ = settings_.memory_limit_bytes ? settings_.memory_limit_bytes : dp::available_memory_bytes();
  // The full store where it fits (and always for an export, which reads every stage), else checkpointed.
  if (settings_.full_store) {
    estimate_ = shev_memory_estimate(data_, options_, settings_.backend);
    dp::check_memory(estimate_, memory_limit_);
  } else {
    estimate_ = dp::plan_memory(shape, model_, dp::stage_bytes(shape, model_, settings_.backend), memory_limit_);
  }
  if (settings_.notice) {
    const double evaluations = dp::backward_evaluations(shape, kind);
    settings_.notice(fmt::format("memory estimate: {:.1f} MiB ({}); backward pass: {:.3g} (state, control) evaluations",
                                 estimate_.total() / 1048576.0, estimate_.breakdown(), evaluations),
                     false);
  }
  problem_ = build_shev_problem(data_, options_);
  refuse_impossible_stages(problem_, model_, data_, options_);
  stage_ = dp::make_bellman_stage(problem_, model_, settings_.backend, settings_.notice);
  stage_->set_stop_flag(settings_.stop);
  setup_seconds_ = seconds_since(start);
}

ShevRun ShevSolver::solve(const std::string& name, const ShevSolutionSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  const dp::Solution solution =
      dp::solve_backward_with(problem_, model_, *stage_, estimate_.checkpoint_spacing, settings_.progress);
  solution.set_checkpoint_recompute(settings_.checkpoint_recompute);
  // The forward pass evaluates the open-circuit voltage at the true soc,
  // also where the backward pass reproduces the published code's quirk.
  const std::vector<dp_real> x0 = shev_initial_state(data_, options_);
  dp::ForwardResult forward;
  if (options_.published_ocv_quirk) {
    dp::Problem plain = problem_;
    ShevOptions o = options_;
    o.published_ocv_quirk = false;
    plain.params = pack_shev_params(data_, o);
    forward = dp::forward_value_based(plain, model_, solution, x0);
  } else {
    forward = dp::forward_value_based(problem_, model_, solution, x0);
  }
  ShevRun run = describe_shev_run(data_, options_, problem_, forward);
  run.summary.name = name;
  run.summary.backend = stage_->backend_name();
  run.summary.device = stage_->device_name();
  run.summary.checkpoint_spacing = estimate_.checkpoint_spacing;
  run.summary.checkpoints = estimate_.checkpoints;
  run.summary.recomputed = solution.recompute_counts();
  run.summary.solve_seconds = seconds_since(start) + setup_seconds_;
  setup_seconds_ = 0;  // counted once
  if (sink) sink(problem_, solution, run);
  return run;
}

ShevRun describe_shev_run(const ShevData& data, const ShevOptions& options, const dp::Problem& problem,
                          const dp::ForwardResult& forward) {
  ShevOptions plain = options;
  plain.published_ocv_quirk = false;
  const std::vector<dp_real> p = pack_shev_params(data, plain);
  const bool two_state = has_temperature_state(options);
  ShevRun run;
  ShevSummary& s = run.summary;
  s.experiment = options.experiment;
  s.data_source = data.source;
  s.cycle_name = data.cycle_name;
  s.current_limits = options.current_limits;
  s.current_limit_A = data.current_limit_A;
  s.soc_grid = options.soc_grid;
  s.temperature_grid = options.temperature_grid;
  s.u_grid = options.u_grid;
  s.n_states = problem.states.n_states();
  s.n_controls = problem.controls.n_controls();
  s.n_stages = problem.n_stages;
  s.feasible = forward.feasible;
  s.first_infeasible_step = forward.first_infeasible_stage;
  s.initial_violation = forward.initial_violation;
  const std::vector<double> u_values = problem.controls.flat_values();
  std::vector<double> u_sequence;
  s.battery_current_max_A = -INFINITY;
  s.battery_current_min_A = INFINITY;
  s.temperature_max_C = -INFINITY;
  double fuel_g = 0;
  for (int k = 0; k < problem.n_stages; ++k) {
    const dp_real* x = forward.state_at(k);
    ShevStep step;
    step.time_s = data.cycle_time_s[k];
    step.speed_mps = data.cycle_speed_mps[k];
    step.motor_power_W = problem.exo_at(k)[SHEV_EXO_MOTOR_POWER_W];
    step.u = u_values[forward.controls[k]];
    step.gen_power_W = step.u * p[SHEV_GEN_POWER_MAX_W];
    dp_real inter[SHEV_N_INTERMEDIATE], sinter[SHEV_N_STATE_INTERMEDIATE];
    shev_prepare_control(p.data(), problem.exo_at(k), &step.u, inter);
    shev_prepare_state(p.data(), x, sinter);
    step.battery_power_W = inter[SHEV_INTER_BATTERY_POWER_W];
    shev_battery_current(p.data(), sinter, step.battery_power_W, &step.battery_current_A);
    step.soc = x[SHEV_X_SOC];
    step.temperature_C = two_state ? x[SHEV_X_TEMPERATURE] : data.temperature_base_C;
    step.fuel_g = forward.stage_costs[k];
    fuel_g += step.fuel_g;
    s.battery_current_max_A = std::max(s.battery_current_max_A, step.battery_current_A);
    s.battery_current_min_A = std::min(s.battery_current_min_A, step.battery_current_A);
    if (std::fabs(step.battery_current_A) > data.current_limit_A) ++s.steps_above_current_limit;
    s.temperature_max_C = std::max(s.temperature_max_C, step.temperature_C);
    u_sequence.push_back(step.u);
    run.steps.push_back(step);
  }
  const dp_real* end = forward.state_at(problem.n_stages);
  run.soc_end = end[SHEV_X_SOC];
  run.temperature_end_C = two_state ? end[SHEV_X_TEMPERATURE] : data.temperature_base_C;
  s.temperature_max_C = std::max(s.temperature_max_C, run.temperature_end_C);
  s.fuel_g = fuel_g;
  s.soc_initial = forward.state_at(0)[SHEV_X_SOC];
  s.soc_final = run.soc_end;
  s.soc_final_window = data.soc_final_window;
  s.ambient_temperature_C = two_state ? data.ambient_C : data.temperature_base_C;
  // The window itself, not the terminal violation interpolated on the soc
  // grid, which is positive between a window node and the next node outside.
  s.soc_final_in_window = s.soc_final >= data.soc_final_window[0] && s.soc_final <= data.soc_final_window[1];
  s.temperature_initial_C = run.steps.empty() ? run.temperature_end_C : run.steps.front().temperature_C;
  s.temperature_final_C = run.temperature_end_C;
  s.published_evaluation = published_evaluation(data, options, u_sequence);
  return run;
}

}  // namespace hevdp::shev
