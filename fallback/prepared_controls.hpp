// The control table and, per stage, every control's state-independent
// intermediates (the model's prepare_control), as both CPU stages use them.
#pragma once

#include <vector>

#include "host/dp_grid.hpp"

namespace hevdp::dp {

template <class Functions>
class PreparedControls {
 public:
  explicit PreparedControls(const ControlGrid& grid)
      : n_dims_(grid.n_dims()),
        size_(static_cast<int>(grid.n_controls())),
        values_(grid.flat_values()),
        inter_(static_cast<std::size_t>(size_) * Functions::kIntermediate) {}

  void prepare(const dp_real* params, const dp_real* exo) { prepare(params, exo, 0, size_); }
  // Controls [begin, end) only.
  void prepare(const dp_real* params, const dp_real* exo, int begin, int end) {
    for (int c = begin; c < end; ++c)
      Functions::prepare_control(params, exo, u(c), &inter_[static_cast<std::size_t>(c) * Functions::kIntermediate]);
  }
  int size() const { return size_; }
  const dp_real* u(int c) const { return &values_[static_cast<std::size_t>(c) * n_dims_]; }
  const dp_real* inter(int c) const { return &inter_[static_cast<std::size_t>(c) * Functions::kIntermediate]; }

 private:
  int n_dims_;
  int size_;
  std::vector<dp_real> values_;
  std::vector<dp_real> inter_;
};

}  // namespace hevdp::dp
