#include "host/dp_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "model/errors.hpp"

namespace hevdp::dp {

StageKind stage_kind(const BellmanStage& stage) {
  const std::string name = stage.backend_name();
  return name == "reference" ? StageKind::reference : name == "opencl" ? StageKind::opencl : StageKind::structure_aware;
}

Solution solve_backward(const Problem& problem, const Model& model, BellmanStage& stage,
                        std::size_t memory_limit_bytes, const Progress& progress) {
  problem.check();
  const ProblemShape shape = shape_of(problem);
  check_index_range(shape, model, stage_kind(stage), kDefaultOpenClBatch);
  check_memory(estimate_memory(shape, model, stage_kind(stage), kDefaultOpenClBatch), memory_limit_bytes);
  Solution sol;
  sol.n_stages = problem.n_stages;
  sol.n_states = problem.states.n_states();
  sol.cost_to_go.resize((static_cast<std::size_t>(sol.n_stages) + 1) * sol.n_states);
  sol.policy = PolicyStore(sol.n_stages, sol.n_states, problem.controls.n_controls());
  std::copy(problem.terminal_cost.begin(), problem.terminal_cost.end(),
            sol.cost_to_go.begin() + static_cast<std::ptrdiff_t>(sol.n_stages * sol.n_states));
  stage.run_backward(sol, progress);
  return sol;
}

void BellmanStage::run_backward(Solution& sol, const Progress& progress) {
  std::vector<uint32_t> policy_row(static_cast<std::size_t>(sol.n_states));
  for (int k = sol.n_stages - 1; k >= 0; --k) {
    run(k, sol.cost_to_go_at(k + 1), sol.cost_to_go.data() + k * sol.n_states, policy_row.data());
    sol.policy.set_stage(k, policy_row.data());
    if (progress) progress(sol.n_stages - k, sol.n_stages);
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

// Whether x lies on the state grid as dp_interpolate sees it: continuous
// values within the snap tolerance of the edges, discrete ones exact indices.
bool on_grid(const dp_state_grid& g, const dp_real* x) {
  for (int d = 0; d < g.n_dims; ++d) {
    const bool on = g.kind[d] == DP_DISCRETE ? dp_is_index(x[d], g.size[d])
                                             : dp_on_dimension((x[d] - g.lo[d]) * g.inv_step[d], g.size[d]) != 0;
    if (!on) return false;
  }
  return true;
}

// Drives the model from x0, choosing each stage's control with `choose`
// (-1: no control has a finite total there). The trajectory is infeasible
// from the first stage where no control has a finite total, the chosen
// control is infeasible, or the next state leaves the grid (where the
// cost-to-go is not defined).
template <class Choose>
ForwardResult simulate(const Problem& problem, const Model& model, const std::vector<dp_real>& x0, Choose choose) {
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
    if ((no_feasible_control || !(cost < INFINITY && on_grid(grid, x_next.data()))) && r.feasible) {
      r.feasible = false;
      r.first_infeasible_stage = k;
    }
    if (!r.feasible) std::copy(x, x + nd, x_next.begin());  // hold the state: nothing after is meaningful
    r.controls.push_back(c);
    r.stage_costs.push_back(cost);
    std::copy(x_next.begin(), x_next.end(), r.states.begin() + static_cast<std::ptrdiff_t>((k + 1) * nd));
  }
  double total = 0;
  for (dp_real c : r.stage_costs) total += c;
  r.total_cost = total;
  return r;
}

}  // namespace

ForwardResult forward_value_based(const Problem& problem, const Model& model, const Solution& solution,
                                  const std::vector<dp_real>& x0) {
  const dp_state_grid grid = problem.states.to_shared();
  const int nu = problem.controls.n_dims();
  const int nc = static_cast<int>(problem.controls.n_controls());
  const int ni = model.n_intermediate();
  std::vector<dp_real> x_next(problem.states.n_dims());
  return simulate(problem, model, x0, [&](int k, const dp_real* x, const dp_real* sinter, const dp_real* u,
                                          const dp_real* inter) {
    dp_candidate best = dp_no_candidate();
    for (int c = 0; c < nc; ++c) {
      const dp_real cost =
          model.transition(problem.params.data(), problem.exo_at(k), inter + c * ni, sinter, x, u + c * nu, x_next.data());
      const dp_real before = dp_total_cost(cost, &grid, solution.cost_to_go_at(k + 1), x_next.data());
      const dp_real total = dp_add_memory_penalty(before, model.memory_penalty(problem.params.data(), x, x_next.data()));
      if (dp_is_better(total, before, c, &best)) dp_take(&best, total, before, c);
    }
    return best.total < INFINITY ? static_cast<long long>(best.control) : -1LL;
  });
}

ForwardResult forward_stored_policy(const Problem& problem, const Model& model, const Solution& solution,
                                    const std::vector<dp_real>& x0) {
  const dp_state_grid grid = problem.states.to_shared();
  return simulate(problem, model, x0, [&](int k, const dp_real* x, const dp_real*, const dp_real*, const dp_real*) {
    long long flat = 0;
    for (int d = 0; d < grid.n_dims; ++d) {
      long long i = static_cast<long long>(x[d]);
      if (grid.kind[d] == DP_CONTINUOUS) {
        double t = std::floor((x[d] - grid.lo[d]) / grid.step[d] + 0.5);  // nearest node
        i = static_cast<long long>(std::min(std::max(t, 0.0), static_cast<double>(grid.size[d] - 1)));
      }
      flat += i * grid.stride[d];
    }
    return static_cast<long long>(solution.policy.get(k, flat));
  });
}

}  // namespace hevdp::dp
