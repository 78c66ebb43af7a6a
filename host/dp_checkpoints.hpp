// Bounded memory for the backward pass's result: the value rows of every
// `spacing`-th stage only (the checkpoints), and the rows of one segment of
// stages between two checkpoints at a time. The backward pass runs segment by
// segment, last to first, keeping each segment's first row as a checkpoint.
// The forward pass reads stages in increasing order. The value-based one
// says which nodes it reads (rows_on): the rows of the segment it enters are
// then recomputed only where it can still read them, on the boxes of a
// ReachCone (host/dp_reach_cone.hpp) from there, which on short segments is
// a small part of the grid. Every other read (rows_at,
// policy_at), and a cone that would take longer than the segment, recomputes
// the whole segment from the checkpoint after it, by the same stage, so
// with the same bits (BellmanStage::run_backward gives run()'s bits whatever
// the range): one more backward pass, less the first segment, which the
// backward pass leaves in memory. Memory: (checkpoints + spacing) rows of
// each value function instead of n_stages + 1 (docs/dp_engine.md).
#pragma once

#include "host/dp_policy_store.hpp"
#include "host/dp_reach_cone.hpp"
#include "host/dp_solver.hpp"
#include "host/dp_value_array.hpp"

namespace hevdp::dp {

class Checkpoints {
 public:
  // The problem, model and stage must outlive this, the params unchanged.
  // spacing >= 1 (capped at n_stages).
  Checkpoints(const Problem& problem, const Model& model, BellmanStage& stage, int spacing);

  int spacing() const { return spacing_; }
  int count() const { return n_segments_; }  // checkpoint rows kept: stages spacing, 2 spacing, ..., n_stages

  // The backward pass from the terminal rows: every checkpoint, and the
  // first segment left in memory.
  void run_backward(const dp_real* terminal_cost, const dp_real* terminal_violation, const Progress& progress);

  Solution::ValueRows rows_at(int stage);
  uint32_t policy_at(int stage, long long state);
  // Solution::rows_on.
  Solution::ValueRows rows_on(int stage, const NodeBox& nodes);

  void set_recompute(CheckpointRecompute r) { recompute_ = r; }
  // The nodes of stage k whose rows are in memory now (whole for a
  // checkpoint or the segment in memory; a cone's box; else none).
  NodeBox nodes_in_memory(int k) const;
  // Whether rows_on recomputes only on the nodes asked for (else whole
  // segments, and the nodes need not be found).
  bool recomputes_on_nodes() const { return recompute_ != CheckpointRecompute::whole_segments; }
  // What the forward passes recomputed so far.
  RecomputeCounts recompute_counts() const {
    RecomputeCounts c = recomputed_;
    c.cones = cone_.builds();
    c.cone_state_stages = cone_.state_stages();
    return c;
  }

 private:
  int segment_first(int j) const { return j * spacing_; }
  int segment_last(int j) const;
  // The index of the checkpoint of stage k, or -1 when k is none.
  int checkpoint_of(int stage) const;
  const dp_real* checkpoint_row(const ValueArray& rows, int index) const;
  // The range of segment j into the segment arrays, from the checkpoint after it.
  StageRange segment_range(int j);
  void load(int j);  // recomputes segment j unless it is in memory
  bool build_cone(int stage, const NodeBox& nodes);
  // A cone that takes more than this share of its whole segment's time ends
  // the cones of an automatic solve.
  static constexpr double kConeShareWorthIt = 0.75;
  // How far a cone widens each box past the nodes its box before loads
  // (ReachCone::build). None: its first box, the forward pass's reads, is
  // already widened (Solution::kReadMarginNodes), and each box after holds
  // the loads of that whole neighbourhood; a margin at every stage as well
  // grows the boxes by two nodes per stage and dimension on top of the
  // state's own moves, and on the series hybrid built no fewer cones
  // (docs/dp_engine.md).
  static constexpr int kConeMarginNodes = 0;

  BellmanStage& stage_;
  dp_state_grid grid_;
  ReachCone cone_;  // valid while not empty; shares the segment's rows
  CheckpointRecompute recompute_ = CheckpointRecompute::automatic;
  double backward_seconds_per_stage_ = 0;  // measured by run_backward
  RecomputeCounts recomputed_;  // the whole segments' count and time, the cones' time
  int n_stages_;
  long long n_states_;
  int spacing_;
  int n_segments_;
  ValueArray checkpoint_cost_to_go_;  // n_segments_ rows: checkpoint i holds stage min((i + 1) spacing, n_stages)
  ValueArray checkpoint_violation_;
  ValueArray cost_to_go_;  // spacing_ rows: those of segment resident_
  ValueArray violation_;
  PolicyStore policy_;  // resident_'s
  int resident_ = -1;  // the whole segment in memory
};

}  // namespace hevdp::dp
