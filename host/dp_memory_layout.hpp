// Where the memory dimensions of a state grid sit (dp_common.h): the base
// states (memory dimensions at index 0), the groups of next memory values and
// the offset of every memory combination from its base state. Used by the
// structure-aware stages on the CPU and on OpenCL devices.
#pragma once

#include <vector>

#include "host/dp_grid.hpp"

namespace hevdp::dp {

struct MemoryLayout {
  explicit MemoryLayout(const StateGrid& grid);

  std::vector<int> dims;           // memory dimensions, in grid order
  std::vector<int> group_strides;  // group index = sum value(dims[j]) * group_strides[j]
  std::vector<int> offsets;        // flat-state offset of memory combination m (= group m)
  int n_groups = 1;
  std::vector<int> base_states;
  std::vector<dp_real> base_values;  // DP_MAX_DIMS values per base state

  int group_of(const dp_real* x_next) const {
    int group = 0;
    for (size_t j = 0; j < dims.size(); ++j) group += static_cast<int>(x_next[dims[j]]) * group_strides[j];
    return group;
  }
  // Memory dimension values of combination m written into x.
  void set_memory_values(int m, const dp_state_grid& g, dp_real* x) const {
    for (size_t j = 0; j < dims.size(); ++j) x[dims[j]] = (dp_real)((m / group_strides[j]) % g.size[dims[j]]);
  }
  // [n_dims, dims.., group_strides.., offsets..] for the kernel.
  std::vector<int> packed() const;
};

// The dimension of the line form (kernels/dp_common.h): the only non-memory
// dimension when it is continuous with two nodes or more, else -1.
int line_dimension(const StateGrid& grid);

}  // namespace hevdp::dp
