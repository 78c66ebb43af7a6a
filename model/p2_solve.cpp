#include "p2_solve.hpp"

#include <chrono>

#include "p2_model.hpp"

namespace hevdp {

P2Run solve_p2(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const SolveSettings& settings,
               const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  const dp::Problem problem = build_p2_problem(vehicle, cycle, options);
  const P2Model model;
  auto stage = dp::make_bellman_stage(problem, model, settings.backend, settings.notice);
  const std::size_t limit = settings.memory_limit_bytes ? settings.memory_limit_bytes : dp::available_memory_bytes();
  const dp::Solution solution = dp::solve_backward(problem, model, *stage, limit, settings.progress);
  const std::vector<dp_real> x0 = p2_initial_state(options);
  const dp::ForwardResult forward = settings.stored_policy ? dp::forward_stored_policy(problem, model, solution, x0)
                                                           : dp::forward_value_based(problem, model, solution, x0);
  P2Run run = describe_p2_run(vehicle, cycle, options, problem, forward);
  run.summary.name = name;
  run.summary.backend = stage->backend_name();
  run.summary.device = stage->device_name();
  run.summary.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace hevdp
