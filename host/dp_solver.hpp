// Backward and forward passes of finite-horizon DP, independent of the model
// and of the backend that runs the Bellman stage.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "host/dp_memory_estimate.hpp"
#include "host/dp_model.hpp"
#include "host/dp_node_box.hpp"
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

// A run of the backward pass: stages last, last - 1, ..., first, from the
// rows of stage last + 1. The rows of stage k go to row k - first of the
// caller's arrays; its argmin controls to `policy` (once per stage, from any
// thread, never two at once), when set. A whole backward pass is the range
// [0, n_stages - 1] from the terminal rows; the checkpointed solve
// (host/dp_checkpoints.hpp) runs one segment at a time.
struct StageRange {
  int first = 0;
  int last = -1;
  long long n_states = 0;
  const dp_real* cost_to_go_next = nullptr;  // the rows of stage last + 1
  const dp_real* violation_next = nullptr;
  dp_real* cost_to_go = nullptr;  // (last - first + 1) x n_states each
  dp_real* violation = nullptr;
  std::function<void(int stage, const uint32_t* controls)> policy;
  int n_stages() const { return last - first + 1; }
  StageRows rows(int stage, uint32_t* policy_row) const {
    const auto at = [&](int k) { return static_cast<std::ptrdiff_t>(k - first) * n_states; };
    const bool last_stage = stage == last;
    return {last_stage ? cost_to_go_next : cost_to_go + at(stage + 1),
            last_stage ? violation_next : violation + at(stage + 1), cost_to_go + at(stage), violation + at(stage),
            policy_row};
  }
};

// One stage of the backward pass: cost-to-go and violation of `stage` from
// those of stage+1, and the argmin control of every state (dp_better).
class BellmanStage {
 public:
  virtual ~BellmanStage() = default;
  virtual std::string backend_name() const = 0;  // "reference", "cpu", "opencl"
  virtual std::string device_name() const = 0;
  // What the memory estimate and the index checks (host/dp_memory_estimate.hpp)
  // count for this stage: its kind, and the stages it moves per transfer (the
  // OpenCL rings' batch; 1 for the others).
  virtual StageKind kind() const = 0;
  virtual int batch_stages() const { return 1; }
  // What the stage holds for a problem of this shape, as its backend counts it.
  virtual StageBytes bytes(const ProblemShape& shape, const Model& model) const = 0;
  virtual void run(int stage, const StageRows& rows) = 0;
  // The problem's params were changed in place (a sweep's next point): re-derive
  // everything prepared from them, so that a stage serves many solves.
  virtual void params_changed() = 0;
  // The stages of a range, last to first, with the bits of run() stage by
  // stage whatever the range. `progress` hears the stages of the range done.
  // The default runs one stage at a time; a device backend batches transfers.
  virtual void run_backward(const StageRange& range, const Progress& progress);
  // Once the flag is set, run_backward throws Stopped at its next check: between
  // stages, and within a stage or a batch where one lasts long. Null: never.
  void set_stop_flag(const StopFlag* flag) { stop_ = flag; }

 protected:
  const StopFlag* stop_ = nullptr;
};

class Checkpoints;

// How a checkpointed forward pass recomputes a segment (host/dp_checkpoints.hpp):
// automatic, the default, on the cone of what it can reach (host/dp_reach_cone.hpp)
// until a cone takes most of its whole segment's time, then whole segments;
// reachable, always on cones; whole_segments, never on cones. The bits are the
// same in each.
enum class CheckpointRecompute { automatic, reachable, whole_segments };

// What a checkpointed solution's forward passes recomputed so far.
struct RecomputeCounts {
  int whole_segments = 0;
  double whole_segment_seconds = 0;
  int cones = 0;                    // built (ReachCone::build), a rebuild counted again
  long long cone_state_stages = 0;  // states the cones computed, once per stage
  double cone_seconds = 0;          // with the cones that gave up
};

// The backward pass's result. Full store: the rows of every stage and the
// policy. Checkpointed (bounded memory): the rows of every `spacing`-th
// stage, each segment between two recomputed from the later one when the
// forward pass reads it (host/dp_checkpoints.hpp), with the bits of the full
// store. rows_at() and policy_at() serve both; the forward passes read stages
// in increasing order, which recomputes each segment once.
struct Solution {
  int n_stages = 0;
  long long n_states = 0;
  // Full store only: (n_stages + 1) x n_states; the last row is the terminal
  // cost (violation).
  ValueArray cost_to_go;
  ValueArray violation;
  PolicyStore policy;
  // Checkpointed only. It recomputes with the stage of the backward pass,
  // which must outlive the solution with its params unchanged.
  std::shared_ptr<Checkpoints> checkpoints;

  bool full_store() const { return !checkpoints; }
  // Full store only.
  const dp_real* cost_to_go_at(int stage) const { return cost_to_go.data() + stage * n_states; }
  const dp_real* violation_at(int stage) const { return violation.data() + stage * n_states; }
  StageRange all_stages(int first, int last);  // the full store's rows of [first, last], from stage last + 1's
  // Either mode. The pointers stay valid until a stage of another segment is read.
  struct ValueRows {
    const dp_real* cost_to_go;
    const dp_real* violation;
  };
  ValueRows rows_at(int stage) const;
  uint32_t policy_at(int stage, long long state) const;
  // The rows of `stage`, valid at least on `nodes` (a checkpointed solution
  // recomputes only there and on what the states there can reach in the
  // rest of the segment, host/dp_reach_cone.hpp; the full store's rows are
  // whole). The forward pass reads the loads of its state's pairs
  // (include_loads) widened by kReadMarginNodes.
  ValueRows rows_on(int stage, const NodeBox& nodes) const;
  // Checkpointed only (else nothing): how the forward pass recomputes.
  void set_checkpoint_recompute(CheckpointRecompute how) const;
  // Whether rows_on reads its nodes (checkpointed, recomputing on them):
  // else a reader need not find them.
  bool rows_on_reads_nodes() const;
  RecomputeCounts recompute_counts() const;  // all zero for the full store
  static constexpr int kReadMarginNodes = 1;
};

// Refuses what will not fit (the estimate of host/dp_memory_estimate.hpp, which
// a caller should also check before building the problem): the full store
// where it fits, else checkpointed (plan_memory); then runs the stages from
// last to first.
Solution solve_backward(const Problem& problem, const Model& model, BellmanStage& stage,
                        std::size_t memory_limit_bytes, const Progress& progress = {});
// With the memory mode chosen by the caller (MemoryEstimate::checkpoint_spacing;
// 0: the full store), unchecked.
Solution solve_backward_with(const Problem& problem, const Model& model, BellmanStage& stage, int checkpoint_spacing,
                             const Progress& progress = {});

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
  // continuous state past them along the trajectory, times its dimension's
  // edge weight as the violation counts it (-INFINITY when it stays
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

// Hears each step k once its next state (the trajectory's k + 1) is known,
// while the rows of stage k + 1 are at hand (Solution::rows_at reads them
// without recomputing): what reads the value functions along the trajectory
// (a costate) reads them here rather than in a second pass, which would
// recompute every segment of a checkpointed solution again.
using StepObserver = std::function<void(int step, const ForwardResult& so_far)>;

// Re-evaluates every control at the true continuous state against the stored
// cost-to-go (as DynaProg does). x0 gives the value of every state dimension.
ForwardResult forward_value_based(const Problem& problem, const Model& model, const Solution& solution,
                                  const std::vector<dp_real>& x0, const StepObserver& after_step = {});
// Applies the stored policy of the nearest grid state.
ForwardResult forward_stored_policy(const Problem& problem, const Model& model, const Solution& solution,
                                    const std::vector<dp_real>& x0, const StepObserver& after_step = {});

}  // namespace hevdp::dp
