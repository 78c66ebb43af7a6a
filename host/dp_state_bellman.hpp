// The Bellman minimum at one state, on the grid or off it, through the
// Model's functions: every control in flat order, each pair as the reference
// stage evaluates it (dp_evaluate_pair, dp_offer_candidate, dp_least), so
// that at a grid state it gives the reference's bits, which every backend
// reproduces. The value-based forward pass chooses its controls with it, and
// a checkpointed forward pass recomputes the states it can reach with it
// (host/dp_reach_cone.hpp).
#pragma once

#include "host/dp_model.hpp"
#include "host/dp_node_box.hpp"
#include "host/dp_problem.hpp"

namespace hevdp::dp {

// One stage's controls, prepared.
struct StagePairs {
  const Problem& problem;
  const Model& model;
  const dp_state_grid& grid;
  int stage;
  const dp_real* u;      // the flat control values, n_controls x n_dims (ControlGrid::flat_values)
  const dp_real* inter;  // each control's prepare_control at this stage
};

struct StateBest {
  dp_candidate best;        // best.total INFINITY: no control has a finite total
  dp_real least_violation;  // over every pair (the state's level-set value)
};

StateBest bellman_at_state(const StagePairs& pairs, const dp_real* x, const dp_real* sinter,
                           const dp_real* cost_to_go_next, const dp_real* violation_next);

// Extends box by every node of the next stage that a pair of state x loads
// (the corners dp_blend reads: a pair with an infinite stage cost or an
// invalid next state loads none).
void include_loads(const StagePairs& pairs, const dp_real* x, const dp_real* sinter, NodeBox& box);

}  // namespace hevdp::dp
