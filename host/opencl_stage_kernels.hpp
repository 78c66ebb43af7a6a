// The kernels of the three OpenCL stages, side by side, each with its
// argument list written once (bound when the stage is built): the twins of
// the CPU stages in fallback/, found by name.
//   reference_stage_kernels        dp_prepare_controls, dp_reference_stage        (kernels/reference_stage.cl)
//   structure_aware_stage_kernels  dp_prepare_controls, dp_structure_aware_stage  (kernels/structure_aware_stage.cl)
//   line_stage_kernels             dp_prepare_line_controls, dp_line_stage        (kernels/line_stage.cl)
//   plane_stage_kernels            dp_prepare_plane_controls, dp_plane_stage      (kernels/plane_stage.cl)
// Argument 0 is what changes per stage: the stage for the prepare kernel,
// the ring rows (dp_ring_rows) for the stage kernel; OpenClStage sets it.
#pragma once

#include <CL/opencl.hpp>

#include "dp_common.h"

namespace hevdp::dp {

// What the kernels read and write on the device (host/opencl_stage.cpp
// allocates them); the counts as the kernels take them.
struct OpenClStageBuffers {
  cl::Buffer params, grid, exo, stage_exo, controls, inter, states, sinter;
  cl::Buffer cost_to_go_ring, violation_ring, policy_ring;
  // Structure-aware stages: host/dp_memory_layout.hpp
  cl::Buffer base_states, memory_layout, memory_penalty, same_penalty_rows;
  // Line stage: per control its line cost and group. Plane stage: per
  // control its plane cost. Both: per ring row whether its violation is not
  // one value (kernels/uniform_violation.cl).
  cl::Buffer line_controls, plane_costs, uniform_mismatch;
  cl_int n_exo = 0, n_u = 0, n_controls = 0, n_base = 0, line_dim = -1, n_states = 0;
};

struct OpenClStageKernels {
  cl::Kernel prepare_controls;  // once per stage, before `stage`
  cl::Kernel stage;
};

// dp_prepare_states (kernels/prepared_controls.cl): once per solve and
// whenever the params change.
cl::Kernel prepare_states_kernel(const cl::Program& program, const OpenClStageBuffers& b);

OpenClStageKernels reference_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b);
OpenClStageKernels structure_aware_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b);
OpenClStageKernels line_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b);
OpenClStageKernels plane_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b);

// dp_check_uniform_violation (kernels/uniform_violation.cl): after each
// stage kernel of the line and plane forms, on the row it wrote (argument 0, set
// later), and on each violation row the host uploads.
cl::Kernel uniform_violation_kernel(const cl::Program& program, const OpenClStageBuffers& b);

}  // namespace hevdp::dp
