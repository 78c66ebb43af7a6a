// Backward and forward passes of finite-horizon DP, independent of the model
// and of the backend that runs the Bellman stage.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host/dp_memory_estimate.hpp"
#include "host/dp_model.hpp"
#include "host/dp_policy_store.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_stop.hpp"
#include "host/dp_value_array.hpp"

namespace hevdp::dp {

struct Solution;
using Progress = std::function<void(int stages_done, int stages_total)>;

// The two value functions of the level-set method (dp_common.h), one value
// per state each: the stage's, written, from the next stage's, read.
struct StageRows {
  const dp_real* cost_to_go_next;
  const dp_real* violation_next;
  dp_real* cost_to_go;
  dp_real* violation;
  uint32_t* policy;
};

// One stage of the backward pass: cost-to-go and violation of `stage` from
// those of stage+1, and the argmin control of every state (dp_better).
class BellmanStage {
 public:
  virtual ~BellmanStage() = default;
  virtual std::string backend_name() const = 0;  // "reference", "cpu", "opencl"
  virtual std::string device_name() const = 0;
  virtual void run(int stage, const StageRows& rows) = 0;
  // The problem's params were changed in place (a sweep's next point): re-derive
  // everything prepared from them, so that a stage serves many solves.
  virtual void params_changed() = 0;
  // All stages, last to first, into a solution whose terminal row is set.
  // The default runs one stage at a time; a device backend batches transfers.
  virtual void run_backward(Solution& solution, const Progress& progress);
  // Once the flag is set, run_backward throws Stopped at its next check: between
  // stages, and within a stage or a batch where one lasts long. Null: never.
  void set_stop_flag(const StopFlag* flag) { stop_ = flag; }

 protected:
  const StopFlag* stop_ = nullptr;
};

// The stage's kind for the memory estimate (host/dp_memory_estimate.hpp), from its backend_name().
StageKind stage_kind(const BellmanStage& stage);

struct Solution {
  int n_stages = 0;
  long long n_states = 0;
  ValueArray cost_to_go;  // (n_stages + 1) x n_states; the last row is the terminal cost
  ValueArray violation;   // the same for the level-set value; the last row is the terminal violation
  PolicyStore policy;
  const dp_real* cost_to_go_at(int stage) const { return cost_to_go.data() + stage * n_states; }
  const dp_real* violation_at(int stage) const { return violation.data() + stage * n_states; }
  StageRows rows(int stage, uint32_t* policy_row) {
    return {cost_to_go_at(stage + 1), violation_at(stage + 1), cost_to_go.data() + stage * n_states,
            violation.data() + stage * n_states, policy_row};
  }
};

// Refuses what will not fit (the estimate of host/dp_memory_estimate.hpp, which
// a caller should also check before building the problem), then runs the
// stages from last to first.
Solution solve_backward(const Problem& problem, const Model& model, BellmanStage& stage,
                        std::size_t memory_limit_bytes, const Progress& progress = {});


struct ForwardResult {
  int n_dims = 0;
  std::vector<dp_real> states;       // (n_stages + 1) x n_dims, the true (off-grid) states
  std::vector<long long> controls;   // flat control index per stage
  std::vector<dp_real> stage_costs;  // per stage
  double total_cost = 0;             // sum of stage_costs, in stage order
  // The level-set value at the true initial state (interpolated): <= 0 when
  // the backward pass found that the constraints can be met from it.
  dp_real initial_violation = 0;
  // The terminal violation at the true final state: > 0 when it misses the
  // terminal constraint (by the grid's approximation error, when the
  // initial violation is <= 0).
  dp_real final_violation = 0;
  // The grid's edges are constraints too: the largest distance of a
  // continuous state past them along the trajectory (-INFINITY when it stays
  // on the grid; > 0 by the grid's approximation error when the initial
  // violation is <= 0), and the first stage whose next state lies past one.
  dp_real max_outside_grid = -INFINITY;
  int first_outside_stage = -1;
  // Infeasible from the first stage where no control is feasible at the
  // state reached (or the next state is not a state of the grid).
  bool feasible = true;
  int first_infeasible_stage = -1;
  const dp_real* state_at(int k) const { return states.data() + static_cast<size_t>(k) * n_dims; }
};

// Whether any control is feasible from any grid state at a stage (some
// transition finite). A stage where none is makes the problem unsolvable on
// any grid, however fine, so it is worth knowing before the backward pass.
// Reads the problem's exogenous inputs at each call.
class FeasibilityCheck {
 public:
  FeasibilityCheck(const Problem& problem, const Model& model);
  // It refers to both: temporaries would dangle, so they do not compile.
  FeasibilityCheck(const Problem&& problem, const Model& model) = delete;
  FeasibilityCheck(const Problem& problem, const Model&& model) = delete;
  FeasibilityCheck(const Problem&& problem, const Model&& model) = delete;
  bool stage_has_feasible_control(int stage) const;
  // Whether every grid state has one: a stage where only some have constrains
  // the states before it to reach those, and one where a single state has
  // none it reaches between grid points (dp_interpolate is INFINITY beside an
  // infinite value).
  bool stage_feasible_from_every_state(int stage) const;
  std::vector<int> stages_without_feasible_control() const;  // on all cores

 private:
  const Problem& problem_;
  const Model& model_;
  std::vector<dp_real> u_;
  std::vector<dp_real> base_values_;  // the base states (memory dimensions at 0) stand for all
  std::vector<dp_real> sinter_;
};

// Re-evaluates every control at the true continuous state against the stored
// cost-to-go (as DynaProg does). x0 gives the value of every state dimension.
ForwardResult forward_value_based(const Problem& problem, const Model& model, const Solution& solution,
                                  const std::vector<dp_real>& x0);
// Applies the stored policy of the nearest grid state.
ForwardResult forward_stored_policy(const Problem& problem, const Model& model, const Solution& solution,
                                    const std::vector<dp_real>& x0);

}  // namespace hevdp::dp
