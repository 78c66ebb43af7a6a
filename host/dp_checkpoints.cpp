#include "host/dp_checkpoints.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace hevdp::dp {

Checkpoints::Checkpoints(const Problem& problem, const Model& model, BellmanStage& stage, int spacing)
    : stage_(stage),
      grid_(problem.states.to_shared()),
      cone_(problem, model),
      n_stages_(problem.n_stages),
      n_states_(problem.states.n_states()),
      spacing_(std::max(1, std::min(spacing, problem.n_stages))),
      n_segments_((n_stages_ + spacing_ - 1) / spacing_) {
  const long long n_controls = problem.controls.n_controls();
  const auto rows = [&](long long n) { return static_cast<std::size_t>(n) * static_cast<std::size_t>(n_states_); };
  checkpoint_cost_to_go_.resize(rows(n_segments_));
  checkpoint_violation_.resize(rows(n_segments_));
  cost_to_go_.resize(rows(spacing_));
  violation_.resize(rows(spacing_));
  policy_ = PolicyStore(spacing_, n_states_, n_controls);
}

int Checkpoints::segment_last(int j) const { return std::min((j + 1) * spacing_, n_stages_) - 1; }

int Checkpoints::checkpoint_of(int k) const {
  if (k == n_stages_) return n_segments_ - 1;
  return k > 0 && k % spacing_ == 0 ? k / spacing_ - 1 : -1;
}

const dp_real* Checkpoints::checkpoint_row(const ValueArray& rows, int index) const {
  return rows.data() + static_cast<std::ptrdiff_t>(index) * n_states_;
}

StageRange Checkpoints::segment_range(int j) {
  StageRange r;
  r.first = segment_first(j);
  r.last = segment_last(j);
  r.n_states = n_states_;
  r.cost_to_go_next = checkpoint_row(checkpoint_cost_to_go_, j);
  r.violation_next = checkpoint_row(checkpoint_violation_, j);
  r.cost_to_go = cost_to_go_.data();
  r.violation = violation_.data();
  const int first = r.first;
  r.policy = [this, first](int k, const uint32_t* controls) { policy_.set_stage(k - first, controls); };
  return r;
}

void Checkpoints::run_backward(const dp_real* terminal_cost, const dp_real* terminal_violation,
                               const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t row_bytes = sizeof(dp_real) * static_cast<std::size_t>(n_states_);
  std::memcpy(checkpoint_cost_to_go_.data() + (n_segments_ - 1) * n_states_, terminal_cost, row_bytes);
  std::memcpy(checkpoint_violation_.data() + (n_segments_ - 1) * n_states_, terminal_violation, row_bytes);
  for (int j = n_segments_ - 1; j >= 0; --j) {
    const StageRange range = segment_range(j);
    const int done_before = n_stages_ - 1 - range.last;
    Progress segment_progress;
    if (progress)
      segment_progress = [&, done_before](int done, int) { progress(done_before + done, n_stages_); };
    stage_.run_backward(range, segment_progress);
    if (j > 0) {  // its first stage is checkpoint j - 1
      std::memcpy(checkpoint_cost_to_go_.data() + (j - 1) * n_states_, cost_to_go_.data(), row_bytes);
      std::memcpy(checkpoint_violation_.data() + (j - 1) * n_states_, violation_.data(), row_bytes);
    }
  }
  resident_ = 0;
  backward_seconds_per_stage_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / std::max(1, n_stages_);
}

void Checkpoints::load(int j) {
  if (j == resident_) return;
  resident_ = -1;  // an exception below leaves no segment in memory
  cone_.clear();   // its rows are the segment's
  const auto start = std::chrono::steady_clock::now();
  stage_.run_backward(segment_range(j), {});
  ++recomputed_.whole_segments;
  recomputed_.whole_segment_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  resident_ = j;
}

bool Checkpoints::build_cone(int stage, const NodeBox& nodes) {
  const int j = stage / spacing_;
  const int last = segment_last(j);
  // The whole segment's time, as the backward pass took it. A cone that
  // takes longer gives up, and one that takes most of it is not worth the
  // next: the cones of one problem on one stage cost alike, so automatic
  // then recomputes the rest whole (at most one segment's time lost).
  const double whole_seconds = backward_seconds_per_stage_ * (last - segment_first(j) + 1);
  const bool automatic = recompute_ == CheckpointRecompute::automatic;
  resident_ = -1;  // the cone writes into the segment's rows
  const auto start = std::chrono::steady_clock::now();
  const bool built = cone_.build(stage, nodes, last, kConeMarginNodes,
                                 checkpoint_row(checkpoint_cost_to_go_, j), checkpoint_row(checkpoint_violation_, j),
                                 cost_to_go_.data(), violation_.data(), segment_first(j),
                                 automatic ? whole_seconds : INFINITY);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  recomputed_.cone_seconds += seconds;
  if (automatic && !(seconds < kConeShareWorthIt * whole_seconds)) recompute_ = CheckpointRecompute::whole_segments;
  return built;
}

Solution::ValueRows Checkpoints::rows_at(int k) {
  const int index = checkpoint_of(k);
  if (index >= 0) return {checkpoint_row(checkpoint_cost_to_go_, index), checkpoint_row(checkpoint_violation_, index)};
  const int j = k / spacing_;
  load(j);
  const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(k - segment_first(j)) * n_states_;
  return {cost_to_go_.data() + at, violation_.data() + at};
}

NodeBox Checkpoints::nodes_in_memory(int k) const {
  if (checkpoint_of(k) >= 0 || k / spacing_ == resident_) return NodeBox::whole(grid_);
  if (cone_.holds(k)) return cone_.box_at(k);
  return NodeBox::empty(grid_.n_dims);
}

Solution::ValueRows Checkpoints::rows_on(int stage, const NodeBox& nodes) {
  const int j = stage / spacing_;
  // Once cones are off, readers no longer find their nodes (rows_on_reads_nodes).
  const bool from_cone = recomputes_on_nodes() && checkpoint_of(stage) < 0 && j != resident_ &&
                         (cone_.covers(stage, nodes) || build_cone(stage, nodes));
  if (!from_cone) return rows_at(stage);
  const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(stage - segment_first(j)) * n_states_;
  return {cost_to_go_.data() + at, violation_.data() + at};
}

uint32_t Checkpoints::policy_at(int k, long long state) {
  const int j = k / spacing_;
  load(j);
  return policy_.get(k - segment_first(j), state);
}

}  // namespace hevdp::dp
