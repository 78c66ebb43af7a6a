// Bounded memory for the backward pass's result: the value rows of every
// `spacing`-th stage only (the checkpoints), and the rows of one segment of
// stages between two checkpoints at a time. The backward pass runs segment by
// segment, last to first, keeping each segment's first row as a checkpoint;
// the forward pass reads stages in increasing order, and each segment it
// enters is recomputed from the checkpoint after it, by the same stage, so
// with the same bits (BellmanStage::run_backward gives run()'s bits whatever
// the range). Time: one more backward pass, less the first segment, which the
// backward pass leaves in memory. Memory: (checkpoints + spacing) rows of
// each value function instead of n_stages + 1 (docs/dp_engine.md).
#pragma once

#include "host/dp_policy_store.hpp"
#include "host/dp_solver.hpp"
#include "host/dp_value_array.hpp"

namespace hevdp::dp {

class Checkpoints {
 public:
  // The stage must outlive this, its params unchanged. spacing >= 1 (capped at n_stages).
  Checkpoints(BellmanStage& stage, int n_stages, long long n_states, long long n_controls, int spacing);

  int spacing() const { return spacing_; }
  int count() const { return n_segments_; }  // checkpoint rows kept: stages spacing, 2 spacing, ..., n_stages

  // The backward pass from the terminal rows: every checkpoint, and the
  // first segment left in memory.
  void run_backward(const dp_real* terminal_cost, const dp_real* terminal_violation, const Progress& progress);

  Solution::ValueRows rows_at(int stage);
  uint32_t policy_at(int stage, long long state);

 private:
  int segment_first(int j) const { return j * spacing_; }
  int segment_last(int j) const;
  // The index of the checkpoint of stage k, or -1 when k is none.
  int checkpoint_of(int stage) const;
  const dp_real* checkpoint_row(const ValueArray& rows, int index) const;
  // The range of segment j into the segment arrays, from the checkpoint after it.
  StageRange segment_range(int j);
  void load(int j);  // recomputes segment j unless it is in memory

  BellmanStage& stage_;
  int n_stages_;
  long long n_states_;
  int spacing_;
  int n_segments_;
  ValueArray checkpoint_cost_to_go_;  // n_segments_ rows: checkpoint i holds stage min((i + 1) spacing, n_stages)
  ValueArray checkpoint_violation_;
  ValueArray cost_to_go_;  // spacing_ rows: those of segment resident_
  ValueArray violation_;
  PolicyStore policy_;  // resident_'s
  int resident_ = -1;
};

}  // namespace hevdp::dp
