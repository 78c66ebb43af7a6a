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

namespace hevdp::dp {

// One stage of the backward pass: cost-to-go of `stage` from that of
// stage+1, and the argmin control of every state (ties: lowest flat index).
struct Solution;
using Progress = std::function<void(int stages_done, int stages_total)>;

class BellmanStage {
 public:
  virtual ~BellmanStage() = default;
  virtual std::string backend_name() const = 0;  // "reference", "cpu", "opencl"
  virtual std::string device_name() const = 0;
  virtual void run(int stage, const dp_real* cost_to_go_next, dp_real* cost_to_go, uint32_t* policy) = 0;
  // The problem's params were changed in place (a sweep's next point): re-derive
  // everything prepared from them, so that a stage serves many solves.
  virtual void params_changed() = 0;
  // All stages, last to first, into a solution whose terminal row is set.
  // The default runs one stage at a time; a device backend batches transfers.
  virtual void run_backward(Solution& solution, const Progress& progress);
};

// The stage's kind for the memory estimate (host/dp_memory_estimate.hpp), from its backend_name().
StageKind stage_kind(const BellmanStage& stage);

struct Solution {
  int n_stages = 0;
  long long n_states = 0;
  std::vector<dp_real> cost_to_go;  // (n_stages + 1) x n_states; the last row is the terminal cost
  PolicyStore policy;
  const dp_real* cost_to_go_at(int stage) const { return cost_to_go.data() + stage * n_states; }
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
  bool feasible = true;
  int first_infeasible_stage = -1;
  const dp_real* state_at(int k) const { return states.data() + static_cast<size_t>(k) * n_dims; }
};

// Re-evaluates every control at the true continuous state against the stored
// cost-to-go (as DynaProg does). x0 gives the value of every state dimension.
ForwardResult forward_value_based(const Problem& problem, const Model& model, const Solution& solution,
                                  const std::vector<dp_real>& x0);
// Applies the stored policy of the nearest grid state.
ForwardResult forward_stored_policy(const Problem& problem, const Model& model, const Solution& solution,
                                    const std::vector<dp_real>& x0);

}  // namespace hevdp::dp
