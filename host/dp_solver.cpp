#include "host/dp_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "host/dp_checkpoints.hpp"
#include "host/dp_memory_layout.hpp"
#include "host/dp_state_bellman.hpp"
#include "host/input_error.hpp"

namespace hevdp::dp {

Solution solve_backward(const Problem& problem, const Model& model, BellmanStage& stage,
                        std::size_t memory_limit_bytes, const Progress& progress) {
  problem.check();
  const ProblemShape shape = shape_of(problem);
  check_index_range(shape, model, stage.kind(), stage.batch_stages());
  const MemoryEstimate plan = plan_memory(shape, model, stage.bytes(shape, model), memory_limit_bytes);
  return solve_backward_with(problem, model, stage, plan.checkpoint_spacing, progress);
}

Solution solve_backward_with(const Problem& problem, const Model& model, BellmanStage& stage, int checkpoint_spacing,
                             const Progress& progress) {
  problem.check();
  Solution sol;
  sol.n_stages = problem.n_stages;
  sol.n_states = problem.states.n_states();
  std::vector<dp_real> zero_violation;
  const dp_real* terminal_violation = problem.terminal_violation.data();
  if (problem.terminal_violation.empty()) {
    zero_violation.assign(static_cast<std::size_t>(sol.n_states), dp_real{0});
    terminal_violation = zero_violation.data();
  }
  if (checkpoint_spacing > 0) {
    sol.checkpoints = std::make_shared<Checkpoints>(problem, model, stage, checkpoint_spacing);
    sol.checkpoints->run_backward(problem.terminal_cost.data(), terminal_violation, progress);
    return sol;
  }
  const std::size_t values = (static_cast<std::size_t>(sol.n_stages) + 1) * sol.n_states;
  const auto terminal_row = static_cast<std::ptrdiff_t>(sol.n_stages * sol.n_states);
  sol.cost_to_go.resize(values);
  sol.violation.resize(values);
  sol.policy = PolicyStore(sol.n_stages, sol.n_states, problem.controls.n_controls());
  std::copy(problem.terminal_cost.begin(), problem.terminal_cost.end(), sol.cost_to_go.begin() + terminal_row);
  std::copy(terminal_violation, terminal_violation + sol.n_states, sol.violation.begin() + terminal_row);
  stage.run_backward(sol.all_stages(0, sol.n_stages - 1), progress);
  return sol;
}

StageRange Solution::all_stages(int first, int last) {
  StageRange r;
  r.first = first;
  r.last = last;
  r.n_states = n_states;
  r.cost_to_go_next = cost_to_go_at(last + 1);
  r.violation_next = violation_at(last + 1);
  r.cost_to_go = cost_to_go.data() + static_cast<std::ptrdiff_t>(first) * n_states;
  r.violation = violation.data() + static_cast<std::ptrdiff_t>(first) * n_states;
  r.policy = [this](int k, const uint32_t* controls) { policy.set_stage(k, controls); };
  return r;
}

Solution::ValueRows Solution::rows_at(int stage) const {
  if (checkpoints) return checkpoints->rows_at(stage);
  return {cost_to_go_at(stage), violation_at(stage)};
}

Solution::ValueRows Solution::rows_on(int stage, const NodeBox& nodes) const {
  if (checkpoints) return checkpoints->rows_on(stage, nodes);
  return rows_at(stage);
}

void Solution::set_checkpoint_recompute(CheckpointRecompute how) const {
  if (checkpoints) checkpoints->set_recompute(how);
}

bool Solution::rows_on_reads_nodes() const { return checkpoints && checkpoints->recomputes_on_nodes(); }

RecomputeCounts Solution::recompute_counts() const {
  return checkpoints ? checkpoints->recompute_counts() : RecomputeCounts{};
}

uint32_t Solution::policy_at(int stage, long long state) const {
  if (checkpoints) return checkpoints->policy_at(stage, state);
  return policy.get(stage, state);
}

void BellmanStage::run_backward(const StageRange& range, const Progress& progress) {
  std::vector<uint32_t> policy_row(static_cast<std::size_t>(range.n_states));
  throw_if_stopped(stop_);
  for (int k = range.last; k >= range.first; --k) {
    run(k, range.rows(k, policy_row.data()));
    throw_if_stopped(stop_);  // before a stage that saw the flag, and may have left its rows unfinished, is kept
    if (range.policy) range.policy(k, policy_row.data());
    if (progress) progress(range.last - k + 1, range.n_stages());
  }
}

namespace {

void check_initial_state(const Problem& problem, const std::vector<dp_real>& x0) {
  if (static_cast<int>(x0.size()) != problem.states.n_dims())
    throw InputError(fmt::format("initial state has {} values for {} state dimensions", x0.size(), problem.states.n_dims()));
  for (int d = 0; d < problem.states.n_dims(); ++d) {
    const StateDim& dim = problem.states.dims()[d];
    const double hi = dim.kind == DP_DISCRETE ? dim.size - 1 : dim.lo + (dim.size - 1) * dim.step;
    const double lo = dim.kind == DP_DISCRETE ? 0 : dim.lo;
    if (!(x0[d] >= lo && x0[d] <= hi) || (dim.kind == DP_DISCRETE && x0[d] != std::floor(x0[d])))
      throw InputError(fmt::format("initial {} = {} lies outside the state grid [{}, {}]", dim.name, x0[d], lo, hi));
  }
}

// Drives the model from x0, choosing each stage's control with `choose`
// (-1: no control has a finite total there). The trajectory is infeasible
// from the first stage where no control has a finite total, the chosen
// control is infeasible, or the next state is no state of the grid (a
// discrete value that is not an index). How far it strays past the grid's
// edges and whether its final state meets the terminal constraint are
// max_outside_grid's and final_violation's to say.
template <class Choose>
ForwardResult simulate(const Problem& problem, const Model& model, const Solution& solution,
                       const std::vector<dp_real>& x0, const StepObserver& after_step, Choose choose) {
  check_initial_state(problem, x0);
  const int nd = problem.states.n_dims();
  const int nu = problem.controls.n_dims();
  const long long nc = problem.controls.n_controls();
  const int ni = model.n_intermediate();
  const std::vector<dp_real> u = problem.controls.flat_values();
  // Every control of a block of stages is prepared at once, on all cores:
  // on one thread this was 7 % of a whole paper solve.
  constexpr int kBlockStages = 64;
  std::vector<dp_real> block_inter(static_cast<std::size_t>(kBlockStages * nc) * ni);
  std::vector<dp_real> sinter(static_cast<std::size_t>(model.n_state_intermediate()));
  ForwardResult r;
  r.n_dims = nd;
  r.states.assign(x0.begin(), x0.end());
  r.states.resize((static_cast<std::size_t>(problem.n_stages) + 1) * nd);
  std::vector<dp_real> x_next(nd);
  const dp_state_grid grid = problem.states.to_shared();
  r.initial_violation = dp_interpolate(&grid, solution.rows_at(0).violation, x0.data());
  for (int k = 0; k < problem.n_stages; ++k) {
    const dp_real* exo = problem.exo_at(k);
    if (k % kBlockStages == 0) {
      const long long pairs = std::min(kBlockStages, problem.n_stages - k) * static_cast<long long>(nc);
#pragma omp parallel for schedule(static)
      for (long long j = 0; j < pairs; ++j)
        model.prepare_control(problem.params.data(), problem.exo_at(k + static_cast<int>(j / nc)), &u[(j % nc) * nu],
                              &block_inter[j * ni]);
    }
    const dp_real* inter = &block_inter[(k % kBlockStages) * nc * ni];
    const dp_real* x = r.state_at(k);
    model.prepare_state(problem.params.data(), x, sinter.data());
    long long c = choose(k, x, sinter.data(), u.data(), inter);
    const bool no_feasible_control = c < 0;
    if (no_feasible_control) c = 0;  // recorded, and the state held below
    const dp_real partial =
        model.transition(problem.params.data(), exo, &inter[c * ni], sinter.data(), x, &u[c * nu], x_next.data());
    const dp_real cost = dp_add_memory_penalty(partial, model.memory_penalty(problem.params.data(), x, x_next.data()));
    dp_location next;
    dp_locate(&grid, x_next.data(), &next);
    if ((no_feasible_control || !(cost < INFINITY) || !next.valid) && r.feasible) {
      r.feasible = false;
      r.first_infeasible_stage = k;
    }
    if (r.feasible && next.outside > r.max_outside_grid) {
      if (r.first_outside_stage < 0) r.first_outside_stage = k;
      r.max_outside_grid = next.outside;
    }
    if (!r.feasible) std::copy(x, x + nd, x_next.begin());  // hold the state: nothing after is meaningful
    r.controls.push_back(c);
    r.stage_costs.push_back(cost);
    std::copy(x_next.begin(), x_next.end(), r.states.begin() + static_cast<std::ptrdiff_t>((k + 1) * nd));
    if (after_step) after_step(k, r);
  }
  r.final_violation =
      dp_interpolate(&grid, solution.rows_at(problem.n_stages).violation, r.state_at(problem.n_stages));
  double total = 0;
  for (dp_real c : r.stage_costs) total += c;
  r.total_cost = total;
  return r;
}

}  // namespace

ForwardResult forward_value_based(const Problem& problem, const Model& model, const Solution& solution,
                                  const std::vector<dp_real>& x0, const StepObserver& after_step) {
  const dp_state_grid grid = problem.states.to_shared();
  return simulate(problem, model, solution, x0, after_step, [&](int k, const dp_real* x, const dp_real* sinter,
                                                                const dp_real* u, const dp_real* inter) {
    const StagePairs pairs{problem, model, grid, k, u, inter};
    NodeBox reads = NodeBox::empty(grid.n_dims);
    if (solution.rows_on_reads_nodes()) {
      include_loads(pairs, x, sinter, reads);
      reads.widen(grid, Solution::kReadMarginNodes);
    }
    const Solution::ValueRows next = solution.rows_on(k + 1, reads);
    const StateBest b = bellman_at_state(pairs, x, sinter, next.cost_to_go, next.violation);
    return b.best.total < INFINITY ? static_cast<long long>(b.best.control) : -1LL;
  });
}

ForwardResult forward_stored_policy(const Problem& problem, const Model& model, const Solution& solution,
                                    const std::vector<dp_real>& x0, const StepObserver& after_step) {
  const dp_state_grid grid = problem.states.to_shared();
  return simulate(problem, model, solution, x0, after_step,
                  [&](int k, const dp_real* x, const dp_real*, const dp_real*, const dp_real*) {
    long long flat = 0;
    for (int d = 0; d < grid.n_dims; ++d) {
      long long i = static_cast<long long>(x[d]);
      if (grid.kind[d] == DP_CONTINUOUS) {
        double t = std::floor((x[d] - grid.lo[d]) / grid.step[d] + 0.5);  // nearest node
        i = static_cast<long long>(std::min(std::max(t, 0.0), static_cast<double>(grid.size[d] - 1)));
      }
      flat += i * grid.stride[d];
    }
    return static_cast<long long>(solution.policy_at(k, flat));
  });
}

FeasibilityCheck::FeasibilityCheck(const Problem& problem, const Model& model)
    : problem_(problem), model_(model), u_(problem.controls.flat_values()) {
  // The transition does not read the memory dimensions, so base states stand
  // for all; their intermediates once.
  const MemoryLayout layout(problem.states);
  base_values_ = layout.base_values;
  const int nsi = model.n_state_intermediate();
  const std::size_t n_base = layout.base_states.size();
  sinter_.resize(n_base * nsi);
  for (std::size_t b = 0; b < n_base; ++b)
    model.prepare_state(problem.params.data(), &base_values_[b * DP_MAX_DIMS], &sinter_[b * nsi]);
}

bool FeasibilityCheck::stage_has_feasible_control(int k) const {
  const int nu = problem_.controls.n_dims();
  const long long nc = problem_.controls.n_controls();
  const int nsi = model_.n_state_intermediate();
  const std::size_t n_base = base_values_.size() / DP_MAX_DIMS;
  std::vector<dp_real> inter(static_cast<std::size_t>(model_.n_intermediate()));
  dp_real x_next[DP_MAX_DIMS];
  // Most stages stop at their first few pairs.
  for (long long c = 0; c < nc; ++c) {
    model_.prepare_control(problem_.params.data(), problem_.exo_at(k), &u_[c * nu], inter.data());
    for (std::size_t b = 0; b < n_base; ++b)
      if (model_.transition(problem_.params.data(), problem_.exo_at(k), inter.data(), &sinter_[b * nsi],
                            &base_values_[b * DP_MAX_DIMS], &u_[c * nu], x_next) < INFINITY)
        return true;
  }
  return false;
}

bool FeasibilityCheck::stage_feasible_from_every_state(int k) const {
  const int nu = problem_.controls.n_dims();
  const long long nc = problem_.controls.n_controls();
  const int nsi = model_.n_state_intermediate();
  const std::size_t n_base = base_values_.size() / DP_MAX_DIMS;
  std::vector<dp_real> inter(static_cast<std::size_t>(nc) * model_.n_intermediate());
  for (long long c = 0; c < nc; ++c)
    model_.prepare_control(problem_.params.data(), problem_.exo_at(k), &u_[c * nu], &inter[c * model_.n_intermediate()]);
  dp_real x_next[DP_MAX_DIMS];
  for (std::size_t b = 0; b < n_base; ++b) {
    bool feasible = false;
    for (long long c = 0; c < nc && !feasible; ++c)
      feasible = model_.transition(problem_.params.data(), problem_.exo_at(k), &inter[c * model_.n_intermediate()],
                                   &sinter_[b * nsi], &base_values_[b * DP_MAX_DIMS], &u_[c * nu], x_next) < INFINITY;
    if (!feasible) return false;
  }
  return true;
}

std::vector<int> FeasibilityCheck::stages_without_feasible_control() const {
  std::vector<char> impossible(static_cast<std::size_t>(problem_.n_stages), 0);
#pragma omp parallel for schedule(dynamic, 16)
  for (int k = 0; k < problem_.n_stages; ++k) impossible[k] = !stage_has_feasible_control(k);
  std::vector<int> stages;
  for (int k = 0; k < problem_.n_stages; ++k)
    if (impossible[k]) stages.push_back(k);
  return stages;
}

}  // namespace hevdp::dp
