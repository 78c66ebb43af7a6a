// The control table and, per stage, every control's state-independent
// intermediates (the model's prepare_control), as the CPU stages use them;
// the twin of kernels/prepared_controls.cl.
#pragma once

#include <vector>

#include "host/dp_grid.hpp"
#include "host/dp_solver.hpp"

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

  // Control c at state x (with its state intermediates): the pair's part
  // before the memory penalty (dp_evaluate_pair), its violation and its next
  // state; the loop body of the full-state stages (dp_pair_before_memory).
  dp_real evaluate(const dp_real* params, const dp_real* exo, int c, const dp_real* sinter, const dp_real* x,
                   const dp_state_grid& grid, const StageRows& rows, dp_real* x_next, dp_real* violation) const {
    const dp_real cost = Functions::transition(params, exo, inter(c), sinter, x, u(c), x_next);
    return dp_evaluate_pair(cost, &grid, rows.cost_to_go_next, rows.violation_next, x_next, violation);
  }

 private:
  int n_dims_;
  int size_;
  std::vector<dp_real> values_;
  std::vector<dp_real> inter_;
};

}  // namespace hevdp::dp
