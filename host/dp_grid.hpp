// State and control grids of a DP problem (generic: no vehicle knowledge).
#pragma once

#include <string>
#include <vector>

#include "dp_common.h"

namespace hevdp::dp {

// A uniform range LO:STEP:HI as given on the command line.
struct UniformRange {
  double lo = 0;
  double step = 0;
  double hi = 0;
  // A value within this many steps of a node counts as on it: the last node
  // (count), and a final window's edge (the models' terminal level sets).
  static constexpr double kNodeTolerance_steps = 1e-9;
  double node_tolerance() const { return kNodeTolerance_steps * step; }
  int count() const;  // number of nodes lo, lo+step, ..., <= hi (within the tolerance)
  std::vector<double> values() const;
  // Whether a node lies in [a, b], within the tolerance.
  bool has_node_in(double a, double b) const;
  std::string to_string() const;
};
// Parses "LO:STEP:HI"; throws InputError naming `what` (a field as {soc_grid}, or a JSON path).
UniformRange parse_range(const std::string& text, const std::string& what);
// The checks parse_range makes, for a range given as numbers: finite, STEP > 0,
// HI > LO, at most 1e8 points; `text` is how the message shows the range.
void check_range(const UniformRange& range, const std::string& what);
void check_range(const UniformRange& range, const std::string& what, const std::string& text);

struct StateDim {
  std::string name;
  int kind = DP_CONTINUOUS;  // DP_CONTINUOUS (uniform, interpolated) or DP_DISCRETE (exact index)
  int size = 0;
  double lo = 0;    // continuous only
  double step = 0;  // continuous only
  // Discrete only: a memory dimension remembers the last control and enters
  // the stage cost only through the model's memory penalty (dp_common.h).
  bool memory = false;
  // Continuous only: how much one unit past an edge counts in the level-set
  // value (docs/dp_engine.md, "Constraints: the level-set method"); 1 measures it
  // in the dimension's own units.
  double edge_weight = 1;
};

class StateGrid {
 public:
  void add_continuous(const std::string& name, const UniformRange& range, double edge_weight = 1);
  void add_discrete(const std::string& name, int size, bool memory = false);

  const std::vector<StateDim>& dims() const { return dims_; }
  int n_dims() const { return static_cast<int>(dims_.size()); }
  long long n_states() const;
  // The plain-struct view the shared arithmetic (kernels/dp_common.h) works on.
  dp_state_grid to_shared() const;

 private:
  std::vector<StateDim> dims_;
};

struct ControlDim {
  std::string name;
  std::vector<double> values;
};

// Product of finite value sets; flat index with the last dimension fastest.
class ControlGrid {
 public:
  void add(const std::string& name, std::vector<double> values);

  const std::vector<ControlDim>& dims() const { return dims_; }
  int n_dims() const { return static_cast<int>(dims_.size()); }
  long long n_controls() const;
  // Row-major n_controls x n_dims table of control values.
  std::vector<dp_real> flat_values() const;

 private:
  std::vector<ControlDim> dims_;
};

}  // namespace hevdp::dp
