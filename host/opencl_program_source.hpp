// The text of the OpenCL program for a model: the shared headers and the
// kernels, with their #include lines of one another expanded from the copies
// embedded in the binary, so that it builds from the same files, in the same
// order, as the C++ side compiles them.
#pragma once

#include <string>

#include "host/dp_model.hpp"

namespace hevdp::dp {

// lanes: states per work item of the line kernel (1, or 8 for vector lanes,
// kernels/dp_vector_lanes.h); n_groups: memory combinations (DP_N_GROUPS).
std::string opencl_program_source(const Model& model, int n_groups, int lanes);

}  // namespace hevdp::dp
