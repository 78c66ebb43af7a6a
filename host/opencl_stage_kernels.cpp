#include "host/opencl_stage_kernels.hpp"

namespace hevdp::dp {
namespace {

// A kernel with its arguments bound in order, from argument 0.
template <class... Args>
cl::Kernel bound_kernel(const cl::Program& program, const char* name, const Args&... args) {
  cl::Kernel kernel(program, name);
  cl_uint i = 0;
  (kernel.setArg(i++, args), ...);
  return kernel;
}

constexpr cl_int kStageSetLater = 0;
constexpr dp_ring_rows kRowsSetLater = {0, 0, 0};

cl::Kernel prepare_controls_kernel(const cl::Program& program, const OpenClStageBuffers& b) {
  return bound_kernel(program, "dp_prepare_controls", kStageSetLater, b.params, b.exo, b.n_exo, b.controls, b.n_u,
                      b.n_controls, b.inter, b.stage_exo);
}

}  // namespace

cl::Kernel prepare_states_kernel(const cl::Program& program, const OpenClStageBuffers& b) {
  return bound_kernel(program, "dp_prepare_states", b.params, b.grid, b.states, b.sinter);
}

OpenClStageKernels reference_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b) {
  return {prepare_controls_kernel(program, b),
          bound_kernel(program, "dp_reference_stage", kRowsSetLater, b.params, b.grid, b.stage_exo, b.n_exo,
                       b.controls, b.n_u, b.n_controls, b.inter, b.states, b.sinter, b.cost_to_go_ring,
                       b.violation_ring, b.policy_ring)};
}

OpenClStageKernels structure_aware_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b) {
  return {prepare_controls_kernel(program, b),
          bound_kernel(program, "dp_structure_aware_stage", kRowsSetLater, b.params, b.grid, b.stage_exo, b.n_exo,
                       b.controls, b.n_u, b.n_controls, b.inter, b.states, b.sinter, b.base_states, b.n_base,
                       b.memory_layout, b.memory_penalty, b.same_penalty_rows, b.cost_to_go_ring, b.violation_ring,
                       b.policy_ring)};
}

OpenClStageKernels line_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b) {
  return {bound_kernel(program, "dp_prepare_line_controls", kStageSetLater, b.params, b.exo, b.n_exo, b.controls,
                       b.n_u, b.n_controls, b.inter, b.grid, b.memory_layout, b.line_controls),
          bound_kernel(program, "dp_line_stage", kRowsSetLater, b.params, b.grid, b.n_controls, b.inter, b.states,
                       b.sinter, b.base_states, b.n_base, b.memory_layout, b.memory_penalty, b.same_penalty_rows,
                       b.cost_to_go_ring, b.violation_ring, b.policy_ring, b.line_dim, b.line_controls,
                       b.uniform_mismatch)};
}

OpenClStageKernels plane_stage_kernels(const cl::Program& program, const OpenClStageBuffers& b) {
  return {bound_kernel(program, "dp_prepare_plane_controls", kStageSetLater, b.params, b.exo, b.n_exo, b.controls,
                       b.n_u, b.n_controls, b.inter, b.plane_costs),
          bound_kernel(program, "dp_plane_stage", kRowsSetLater, b.params, b.grid, b.n_controls, b.inter, b.states,
                       b.sinter, b.memory_penalty, b.cost_to_go_ring, b.violation_ring, b.policy_ring, b.plane_costs,
                       b.uniform_mismatch)};
}

cl::Kernel uniform_violation_kernel(const cl::Program& program, const OpenClStageBuffers& b) {
  return bound_kernel(program, "dp_check_uniform_violation", kStageSetLater, b.violation_ring, b.n_states,
                      b.uniform_mismatch);
}

}  // namespace hevdp::dp
