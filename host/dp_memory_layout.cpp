#include "host/dp_memory_layout.hpp"

#include <cstring>

namespace hevdp::dp {

MemoryLayout::MemoryLayout(const StateGrid& grid) {
  const dp_state_grid g = grid.to_shared();
  const auto& d = grid.dims();
  int stride = 1;
  for (int k = g.n_dims - 1; k >= 0; --k)
    if (d[k].memory) {
      dims.insert(dims.begin(), k);
      group_strides.insert(group_strides.begin(), stride);
      stride *= d[k].size;
    }
  n_groups = stride;
  for (int m = 0; m < n_groups; ++m) {
    int offset = 0;
    for (size_t j = 0; j < dims.size(); ++j) offset += (m / group_strides[j]) % g.size[dims[j]] * g.stride[dims[j]];
    offsets.push_back(offset);
  }
  for (int s = 0; s < g.n_states; ++s) {
    bool base = true;
    for (int k : dims) base = base && dp_state_index(&g, s, k) == 0;
    if (!base) continue;
    base_states.push_back(s);
    dp_real x[DP_MAX_DIMS];
    dp_state_values(&g, s, x);
    base_values.insert(base_values.end(), x, x + DP_MAX_DIMS);
  }
}

std::vector<int> MemoryLayout::packed() const {
  std::vector<int> out{static_cast<int>(dims.size())};
  out.insert(out.end(), dims.begin(), dims.end());
  out.insert(out.end(), group_strides.begin(), group_strides.end());
  out.insert(out.end(), offsets.begin(), offsets.end());
  return out;
}

std::vector<int> first_equal_penalty_rows(const std::vector<dp_real>& table, int n_groups) {
  std::vector<int> first(static_cast<std::size_t>(n_groups));
  const std::size_t row_bytes = sizeof(dp_real) * static_cast<std::size_t>(n_groups);
  for (int m = 0; m < n_groups; ++m) {
    first[m] = m;
    for (int earlier = 0; earlier < m; ++earlier)
      if (std::memcmp(&table[static_cast<std::size_t>(m) * n_groups],
                      &table[static_cast<std::size_t>(earlier) * n_groups], row_bytes) == 0) {
        first[m] = earlier;
        break;
      }
  }
  return first;
}

int line_dimension(const StateGrid& grid) {
  int line_dim = -1;
  for (int d = 0; d < grid.n_dims(); ++d) {
    const StateDim& dim = grid.dims()[d];
    if (dim.memory) continue;
    if (line_dim >= 0 || dim.kind != DP_CONTINUOUS || dim.size < 2) return -1;
    line_dim = d;
  }
  return line_dim;
}

bool is_plane_grid(const StateGrid& grid) {
  if (grid.n_dims() != 2) return false;
  for (const StateDim& dim : grid.dims())
    if (dim.memory || dim.kind != DP_CONTINUOUS || dim.size < 2) return false;
  return true;
}

}  // namespace hevdp::dp
