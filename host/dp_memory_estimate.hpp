// What a solve will take, from the sizes alone, before anything proportional
// to them is allocated: the memory of every array of every backend (host and
// device), the number of (state, control) evaluations and whether every flat
// index fits the 32-bit ints of the kernels and stages. Generic in the model.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "host/dp_grid.hpp"

namespace hevdp::dp {

class Model;
struct Problem;

// The sizes a problem will have. `state_grid` holds no per-state arrays, so
// it is cheap to build before the problem itself.
struct ProblemShape {
  StateGrid state_grid;
  std::vector<long long> control_sizes;  // values per control dimension
  int n_stages = 0;
  int n_exo = 0;
  std::size_t n_params = 0;
  std::size_t result_bytes_per_stage = 0;  // the caller's description of a trajectory (rows, text)

  long long n_states() const { return state_grid.n_states(); }
  long long n_controls() const;
  long long n_groups() const;  // combinations of the memory dimensions
  long long n_base() const { return n_states() / n_groups(); }
};
ProblemShape shape_of(const Problem& problem);

enum class StageKind { reference, structure_aware, opencl };

struct MemoryEstimate {
  // The memory mode (dp::Solution): 0, the full store of every stage's rows;
  // else rows kept every checkpoint_spacing stages (host/dp_checkpoints.hpp).
  int checkpoint_spacing = 0;
  int checkpoints = 0;               // checkpoint rows when checkpointed
  std::size_t problem_bytes = 0;     // exogenous inputs, terminal cost, control values, parameters
  // Every stage's, kept for the forward pass; when checkpointed, the
  // checkpoints' and one segment's.
  std::size_t cost_to_go_bytes = 0;
  // The level-set method's constraint-violation value function, the same size
  // as the cost-to-go (counted ahead of its arrival in dp::Solution).
  std::size_t violation_bytes = 0;
  std::size_t policy_bytes = 0;     // every stage's; one segment's when checkpointed
  std::size_t stage_bytes = 0;    // the backend's own host arrays: per-state tables, control tables, line rows
  std::size_t device_bytes = 0;   // OpenCL buffers, rings included; in host memory on a CPU device (PoCL)
  std::size_t forward_bytes = 0;  // forward pass (block of prepared controls) and the described trajectory
  std::size_t runtime_bytes = 0;  // what the process holds besides: libraries, threads, the OpenCL runtime
  std::size_t total() const;      // host memory, counting device buffers as host memory (exact on CPU devices)
  std::string breakdown() const;  // "cost-to-go 12.0 MiB, ...", after the checkpoints when checkpointed
};

// What a backend's stage holds besides the value rows and the policy: its
// own host arrays, its device buffers (host memory on a CPU device) and its
// runtime. Each backend reports its own: reference_stage_bytes and
// structure_aware_stage_bytes (fallback/), OpenClStage::bytes
// (host/opencl_stage.hpp); BellmanStage::bytes gives the running stage's,
// stage_bytes (host/backend.hpp) the chosen backend's before it exists.
struct StageBytes {
  std::size_t host = 0;
  std::size_t device = 0;
  std::size_t runtime = 0;
};
// The arrays every CPU stage and the OpenCL stage's host side share: the
// prepared controls (values and intermediates, fallback/prepared_controls.hpp)
// and the memory layout of the states (host/dp_memory_layout.hpp).
std::size_t prepared_controls_bytes(const ProblemShape& shape, const Model& model);
std::size_t memory_layout_bytes(const ProblemShape& shape);

// Stages per transfer of the OpenCL backend (OpenClOptions::batch_stages, capped by the stages).
int opencl_batch(const ProblemShape& shape, int batch_stages);
// checkpoint_spacing: 0 for the full store (MemoryEstimate::checkpoint_spacing).
MemoryEstimate estimate_memory(const ProblemShape& shape, const Model& model, const StageBytes& stage,
                               int checkpoint_spacing = 0);
// The spacing that keeps the fewest rows: ceil(sqrt(n_stages)), for
// checkpoints + spacing rows (their sum is least where the two are equal).
int least_rows_checkpoint_spacing(int n_stages);
// The memory mode a solve runs in: the full store where it fits the limit,
// else checkpointed at least_rows_checkpoint_spacing or, without memory
// dimensions, at the shortest spacing whose estimate fits half of what the
// limit leaves above that one's; throws
// check_memory's InputError (with the checkpointed breakdown) when neither
// mode fits.
MemoryEstimate plan_memory(const ProblemShape& shape, const Model& model, const StageBytes& stage,
                           std::size_t limit_bytes);

// Bytes the solver may use: MemAvailable of /proc/meminfo, or physical memory.
std::size_t available_memory_bytes();
// Throws InputError with the breakdown when the estimate exceeds the limit.
void check_memory(const MemoryEstimate& estimate, std::size_t limit_bytes);

// Throws InputError when a flat index (state x dimension, control x
// intermediate, on OpenCL ring row x state, ...) would pass INT32_MAX.
void check_index_range(const ProblemShape& shape, const Model& model, StageKind kind, int opencl_batch_stages);

// (state, control) pairs the backward pass evaluates: every pair on the
// reference, each non-memory state's pairs once on the structure-aware stages.
double backward_evaluations(const ProblemShape& shape, StageKind kind);
// A rough duration of the backward pass on `threads` cores, from the rates
// measured on a CI-class machine (docs/performance.md).
double rough_backward_seconds(double evaluations, StageKind kind, unsigned threads);

}  // namespace hevdp::dp
