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
  // The memory penalty from each memory combination m into each group k, at
  // [m * n_groups + k]: it reads only memory dimensions (dp_common.h), so
  // this table is all of it. penalty(x, x_next) -> dp_real.
  template <class Penalty>
  std::vector<dp_real> penalty_table(const dp_state_grid& g, Penalty&& penalty) const {
    std::vector<dp_real> table(static_cast<std::size_t>(n_groups) * n_groups);
    dp_real xm[DP_MAX_DIMS];
    dp_real xk[DP_MAX_DIMS];
    for (int m = 0; m < n_groups; ++m)
      for (int k = 0; k < n_groups; ++k) {
        for (int d = 0; d < DP_MAX_DIMS; ++d) xm[d] = xk[d] = base_values[d];
        set_memory_values(m, g, xm);
        set_memory_values(k, g, xk);
        table[static_cast<std::size_t>(m) * n_groups + k] = penalty(xm, xk);
      }
    return table;
  }
  // [n_dims, dims.., group_strides.., offsets..] for the kernel.
  std::vector<int> packed() const;
};

// For each memory combination m, the first m' <= m whose row of a penalty
// table (MemoryLayout::penalty_table) has the same bits as m's: combinations
// with equal rows choose among the groups alike, so a stage reduces once per
// distinct row and copies the result to the others. Without penalties every
// row is zero: one reduction instead of n_groups.
std::vector<int> first_equal_penalty_rows(const std::vector<dp_real>& table, int n_groups);

// The dimension of the line form (kernels/dp_common.h): the only non-memory
// dimension when it is continuous with two nodes or more, else -1.
int line_dimension(const StateGrid& grid);

// Whether a grid has the plane form's shape (kernels/dp_common.h): exactly
// two dimensions, both continuous with two nodes or more, none a memory one.
bool is_plane_grid(const StateGrid& grid);

}  // namespace hevdp::dp
