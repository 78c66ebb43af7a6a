// A box of grid nodes: per dimension a range of node indices (a discrete
// dimension's values), for the part of a stage's rows that a checkpointed
// forward pass recomputes (host/dp_reach_cone.hpp).
#pragma once

#include <algorithm>

#include "dp_common.h"

namespace hevdp::dp {

struct NodeBox {
  int n_dims = 0;
  int lo[DP_MAX_DIMS] = {0, 0, 0, 0};
  int hi[DP_MAX_DIMS] = {-1, -1, -1, -1};  // inclusive; hi < lo: empty

  static NodeBox empty(int n_dims) {
    NodeBox b;
    b.n_dims = n_dims;
    for (int d = 0; d < DP_MAX_DIMS; ++d) {
      b.lo[d] = 1 << 30;
      b.hi[d] = -1;
    }
    return b;
  }
  static NodeBox whole(const dp_state_grid& g) {
    NodeBox b = empty(g.n_dims);
    for (int d = 0; d < g.n_dims; ++d) {
      b.lo[d] = 0;
      b.hi[d] = g.size[d] - 1;
    }
    return b;
  }

  bool is_empty() const {
    for (int d = 0; d < n_dims; ++d)
      if (hi[d] < lo[d]) return true;
    return n_dims == 0;
  }
  long long n_states() const {
    if (is_empty()) return 0;
    long long n = 1;
    for (int d = 0; d < n_dims; ++d) n *= hi[d] - lo[d] + 1;
    return n;
  }
  bool contains(const NodeBox& other) const {
    if (other.is_empty()) return true;
    for (int d = 0; d < n_dims; ++d)
      if (other.lo[d] < lo[d] || other.hi[d] > hi[d]) return false;
    return true;
  }
  void include(const NodeBox& other) {
    for (int d = 0; d < n_dims; ++d) {
      lo[d] = std::min(lo[d], other.lo[d]);
      hi[d] = std::max(hi[d], other.hi[d]);
    }
  }
  void include_node(int d, int index) {
    lo[d] = std::min(lo[d], index);
    hi[d] = std::max(hi[d], index);
  }
  // margin more nodes on each side of every continuous dimension, within
  // the grid, and every value of each discrete one (memory dimensions are
  // few values, and readers such as p2's costate compare them).
  void widen(const dp_state_grid& g, int margin) {
    if (is_empty()) return;
    for (int d = 0; d < n_dims; ++d) {
      const bool continuous = g.kind[d] == DP_CONTINUOUS;
      lo[d] = continuous ? std::max(0, lo[d] - margin) : 0;
      hi[d] = continuous ? std::min(g.size[d] - 1, hi[d] + margin) : g.size[d] - 1;
    }
  }
  // The flat index of the i-th state of the box, the last dimension fastest.
  long long flat_state(const dp_state_grid& g, long long i) const {
    long long flat = 0;
    for (int d = n_dims - 1; d >= 0; --d) {
      const long long extent = hi[d] - lo[d] + 1;
      flat += (lo[d] + i % extent) * static_cast<long long>(g.stride[d]);
      i /= extent;
    }
    return flat;
  }
};

}  // namespace hevdp::dp
