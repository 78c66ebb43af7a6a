// The Bellman stage on an OpenCL device (kernels/bellman_stage.cl), generic
// in the model: the program is built from the sources embedded in the binary
// and the model's own shared header. Cost-to-go stays on the device between
// stages; cost-to-go and policy come back in batches of stages.
#pragma once

#include <CL/opencl.hpp>

#include "host/dp_memory_layout.hpp"
#include "host/dp_model.hpp"
#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"
#include "host/opencl_device.hpp"

namespace hevdp::dp {

struct OpenClOptions {
  // Work-group size; 0 lets the runtime choose (PoCL then runs the whole
  // stage on one thread, so the default is explicit). kAutoLocalSize: 64 on
  // GPUs; 16 on CPU devices, where each work group is one task for a core
  // and 401 soc states in groups of 64 leave one core with 4 of 7 groups
  // (paper workload on PoCL: 1.49 s with 16, 1.80 s with 64; same bits).
  static constexpr int kAutoLocalSize = -1;
  int local_size = kAutoLocalSize;
  int batch_stages = 64;  // stages per read-back of cost-to-go and policy
  // One work item per non-memory state (dp_bellman_stage_structured) rather
  // than per state over the full control grid (dp_bellman_stage); same bits.
  bool structure_aware = true;
};

class OpenClBellmanStage : public BellmanStage {
 public:
  // Throws OpenClUnavailable when the program does not build or the problem
  // does not fit the device's memory.
  OpenClBellmanStage(const Problem& problem, const Model& model, const OpenClDevice& device,
                     const OpenClOptions& options = {});

  std::string backend_name() const override { return "opencl"; }
  std::string device_name() const override { return device_.name; }
  void run(int stage, const dp_real* cost_to_go_next, dp_real* cost_to_go, uint32_t* policy) override;
  void run_backward(Solution& solution, const Progress& progress) override;
  void params_changed() override;  // uploads the params (and the memory penalty table) and prepares the states again

  // Device memory the solve needs with a given batch size.
  static std::size_t device_bytes(const Problem& problem, const Model& model, int batch_stages);

 private:
  void enqueue_stage(int stage, int next_row, int out_row, int policy_row);
  cl::NDRange global_range(long long items) const;

  const Problem& problem_;
  const Model& model_;
  MemoryLayout layout_;
  bool line_form_ = false;  // the line-form kernels, with their memory penalty table
  OpenClDevice device_;
  OpenClOptions options_;
  int batch_ = 1;
  long long n_states_ = 0;
  long long n_controls_ = 0;
  cl::Context context_;
  cl::CommandQueue queue_;
  cl::Program program_;
  cl::Kernel prepare_controls_;
  cl::Kernel prepare_states_;
  cl::Kernel bellman_;
  long long work_items_ = 0;  // states, or base states when structure-aware
  int stage_arg_ = 0, offsets_arg_ = 0;  // positions of the per-stage kernel arguments
  cl::Buffer params_, grid_, exo_, controls_, inter_, states_, sinter_, cost_to_go_ring_, policy_ring_;
  cl::Buffer base_states_, memory_layout_, memory_penalty_, line_controls_;
};

}  // namespace hevdp::dp
