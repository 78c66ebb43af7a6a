// The rows a value-based forward pass can still read in one segment of a
// checkpointed solve (host/dp_checkpoints.hpp), from where it is: at the
// next stage the nodes it will read there (the loads of the state it has
// reached, include_loads), at each stage after that the nodes every state
// of the stage before's box loads, each box widened by a margin. Computed in
// two sweeps, the boxes forward and then the Bellman values on them
// backward, from the checkpoint after the segment. Each box holds every node
// its predecessor box's states load, so each value is the full store's to
// the bit (bellman_at_state, the reference's arithmetic), while the boxes of
// a short segment hold a small part of the grid: the state moves a few
// nodes per stage. covers() says whether a later read still lies inside;
// where it does not, the caller builds the boxes again from there.
#pragma once

#include <vector>

#include "host/dp_node_box.hpp"
#include "host/dp_state_bellman.hpp"

namespace hevdp::dp {

class ReachCone {
 public:
  ReachCone(const Problem& problem, const Model& model);
  ReachCone(const Problem&& problem, const Model& model) = delete;
  ReachCone(const Problem& problem, const Model&& model) = delete;

  // The rows of stages first_stage .. last_stage from the rows of
  // last_stage + 1 (next_cost, next_violation), on first_box at first_stage
  // (what the caller will read there) and, at each stage after it, on the
  // nodes every state of the box before loads, widened by margin (NodeBox::
  // widen); stage s's rows go to row s - first_row of cost_to_go and
  // violation (n_states each), on its box only. Gives up (false, no rows)
  // once it has taken longer than budget_seconds.
  bool build(int first_stage, const NodeBox& first_box, int last_stage, int margin, const dp_real* next_cost,
             const dp_real* next_violation, dp_real* cost_to_go, dp_real* violation, int first_row,
             double budget_seconds);
  // Whether stage k's rows are in memory on every node of `nodes`.
  bool covers(int k, const NodeBox& nodes) const { return holds(k) && box_at(k).contains(nodes); }
  void clear() { boxes_.clear(); }
  bool empty() const { return boxes_.empty(); }
  bool holds(int k) const { return k >= first_stage_ && k < first_stage_ + static_cast<int>(boxes_.size()); }
  // Stage k's box (holds(k)).
  const NodeBox& box_at(int k) const { return boxes_[static_cast<std::size_t>(k - first_stage_)]; }
  // States computed by every build so far (each counted once per stage).
  long long state_stages() const { return state_stages_; }
  int builds() const { return builds_; }

 private:
  StagePairs pairs_at(int k, std::vector<dp_real>& inter) const;
  void state_at(long long flat, dp_real* x, dp_real* sinter) const;

  const Problem& problem_;
  const Model& model_;
  dp_state_grid grid_;
  std::vector<dp_real> u_;
  int first_stage_ = 0;
  std::vector<NodeBox> boxes_;  // stages first_stage_ ...
  long long state_stages_ = 0;
  int builds_ = 0;
};

}  // namespace hevdp::dp
