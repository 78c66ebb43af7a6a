// How the OpenCL stage runs (host/opencl_stage.hpp), apart from it so
// that choosing a backend (host/backend.hpp) needs no OpenCL header.
#pragma once

#include <string>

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
  // One work item per non-memory state (dp_structure_aware_stage) rather
  // than per state over the full control grid (dp_reference_stage); same bits.
  bool structure_aware = true;
  // The program binary cache (host/opencl_program_cache.hpp): empty for its
  // default location (the environment, then XDG), "off" for none, else the
  // folder to use.
  std::string program_cache;
};

}  // namespace hevdp::dp
