// A finite-horizon deterministic DP problem, as data: grids, per-stage
// exogenous inputs, the model's flat parameter array and the terminal cost.
// The model's arithmetic itself lives in a shared header (see dp_model.hpp).
#pragma once

#include <vector>

#include "host/dp_grid.hpp"

namespace hevdp::dp {

struct Problem {
  StateGrid states;
  ControlGrid controls;
  int n_stages = 0;
  int n_exo = 0;
  std::vector<dp_real> exo;            // n_stages x n_exo, row-major
  std::vector<dp_real> params;         // the model's parameter array
  std::vector<dp_real> terminal_cost;  // one per state
  // One per state, or empty for none: the terminal constraint as a level-set
  // function (<= 0 where it holds, > 0 outside, best a signed distance in the
  // units of the continuous state dimensions, as the grid edges count;
  // docs/dp_engine.md).
  std::vector<dp_real> terminal_violation;

  const dp_real* exo_at(int stage) const { return exo.data() + static_cast<size_t>(stage) * n_exo; }
  // Throws InputError when sizes disagree.
  void check() const;
};

}  // namespace hevdp::dp
