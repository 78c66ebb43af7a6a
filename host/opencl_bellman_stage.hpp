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
  static constexpr int kAuto = -1;  // chosen by the kind of device, below
  // States per work item of the line-form kernel: 1, or 8 as OpenCL vectors
  // (kernels/dp_vector_lanes.h). kAuto: 1 on GPUs, whose work items are
  // lanes already; 8 on CPU devices, where PoCL keeps work items scalar
  // around the loop over controls. Same bits either way.
  int lanes = kAuto;
  // Work-group size; 0 lets the runtime choose (PoCL then runs the whole
  // stage on one thread, so the default is explicit). kAuto: 64 on GPUs; 2
  // on CPU devices, where each work group is one task for a core, so that
  // the paper grid's 401 soc states in lanes of 8 make 26 tasks (PoCL, paper
  // workload: 0.50 s with 1 or 2, 0.52 s with 4, 0.56 s with 8; same bits).
  int local_size = kAuto;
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
  void run(int stage, const StageRows& rows) override;
  void run_backward(Solution& solution, const Progress& progress) override;
  void params_changed() override;  // uploads the params (and the memory penalty table) and prepares the states again

  // Device memory the solve needs with a given batch size.
  static std::size_t device_bytes(const Problem& problem, const Model& model, int batch_stages);

 private:
  void enqueue_stage(int stage, int next_row, int out_row, int policy_row);
  void upload_block_violation(const dp_real* violation, int ring_row);
  cl::NDRange global_range(long long items) const;

  const Problem& problem_;
  const Model& model_;
  MemoryLayout layout_;
  bool line_form_ = false;  // the line-form kernels
  int lanes_ = 1;           // states per work item of the line-form kernel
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
  cl::Buffer params_, grid_, exo_, stage_exo_, controls_, inter_, states_, sinter_;
  cl::Buffer cost_to_go_ring_, violation_ring_, policy_ring_;
  cl::Buffer base_states_, memory_layout_, memory_penalty_, same_penalty_rows_, line_controls_;
  // Line kernel: per ring row and work item, its states' violation if one value, else NaN.
  cl::Buffer block_violation_ring_;
  std::vector<dp_real> block_violation_upload_;
};

}  // namespace hevdp::dp
