#include "host/dp_grid.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "host/input_error.hpp"

namespace hevdp::dp {

int UniformRange::count() const { return static_cast<int>(std::floor((hi - lo) / step + kNodeTolerance_steps)) + 1; }

std::vector<double> UniformRange::values() const {
  std::vector<double> v(count());
  for (int i = 0; i < count(); ++i) v[i] = lo + i * step;  // the same formula as dp_state_value
  return v;
}

bool UniformRange::has_node_in(double a, double b) const {
  const double tolerance = node_tolerance();
  for (const double v : values())
    if (v >= a - tolerance && v <= b + tolerance) return true;
  return false;
}

std::string UniformRange::to_string() const { return fmt::format("{}:{}:{}", lo, step, hi); }

UniformRange parse_range(const std::string& text, const std::string& what) {
  UniformRange r;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> r.lo >> c1 >> r.step >> c2 >> r.hi) || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw InputError(fmt::format("{}: expected LO:STEP:HI (for example 0.4:0.001:0.8), got '{}'", what, text));
  check_range(r, what, text);
  return r;
}

void check_range(const UniformRange& r, const std::string& what) { check_range(r, what, r.to_string()); }

void check_range(const UniformRange& r, const std::string& what, const std::string& text) {
  if (!std::isfinite(r.lo) || !std::isfinite(r.step) || !std::isfinite(r.hi))
    throw InputError(fmt::format("{}: values must be finite, got '{}'", what, text));
  if (!(r.step > 0)) throw InputError(fmt::format("{}: STEP must be positive, got '{}'", what, text));
  if (!(r.hi > r.lo)) throw InputError(fmt::format("{}: HI must exceed LO (an empty grid), got '{}'", what, text));
  if ((r.hi - r.lo) / r.step > 1e8) throw InputError(fmt::format("{}: more than 1e8 points in '{}'", what, text));
}

void StateGrid::add_continuous(const std::string& name, const UniformRange& range, double edge_weight) {
  if (range.count() < 2) throw InputError(fmt::format("state '{}': a continuous grid needs at least 2 points", name));
  if (dims_.size() >= DP_MAX_DIMS) throw InputError(fmt::format("at most {} state dimensions", DP_MAX_DIMS));
  if (!(edge_weight > 0 && std::isfinite(edge_weight)))
    throw InputError(fmt::format("state '{}': edge weight {} is not a positive number", name, edge_weight));
  dims_.push_back({name, DP_CONTINUOUS, range.count(), range.lo, range.step, false, edge_weight});
}

void StateGrid::add_discrete(const std::string& name, int size, bool memory) {
  if (size < 1) throw InputError(fmt::format("state '{}': a discrete dimension needs at least 1 value", name));
  if (dims_.size() >= DP_MAX_DIMS) throw InputError(fmt::format("at most {} state dimensions", DP_MAX_DIMS));
  dims_.push_back({name, DP_DISCRETE, size, 0, 0, memory});
}

long long StateGrid::n_states() const {
  long long n = 1;
  for (const auto& d : dims_) n *= d.size;
  return n;
}

dp_state_grid StateGrid::to_shared() const {
  dp_state_grid g{};
  g.n_dims = n_dims();
  g.n_states = static_cast<int>(n_states());
  int stride = 1;
  for (int d = n_dims() - 1; d >= 0; --d) {
    g.kind[d] = dims_[d].kind;
    g.size[d] = dims_[d].size;
    g.stride[d] = stride;
    g.lo[d] = dims_[d].lo;
    g.step[d] = dims_[d].step;
    g.inv_step[d] = dims_[d].kind == DP_CONTINUOUS ? 1.0 / dims_[d].step : 0.0;
    g.violation_per_step[d] = dims_[d].step * dims_[d].edge_weight;
    stride *= dims_[d].size;
  }
  return g;
}

void ControlGrid::add(const std::string& name, std::vector<double> values) {
  if (values.empty()) throw InputError(fmt::format("control '{}': empty value set", name));
  if (dims_.size() >= DP_MAX_CONTROL_DIMS) throw InputError(fmt::format("at most {} control dimensions", DP_MAX_CONTROL_DIMS));
  dims_.push_back({name, std::move(values)});
}

long long ControlGrid::n_controls() const {
  long long n = 1;
  for (const auto& d : dims_) n *= static_cast<long long>(d.values.size());
  return n;
}

std::vector<dp_real> ControlGrid::flat_values() const {
  const long long n = n_controls();
  std::vector<dp_real> out(static_cast<size_t>(n * n_dims()));
  for (long long c = 0; c < n; ++c) {
    long long rest = c;
    for (int d = n_dims() - 1; d >= 0; --d) {
      const auto& vals = dims_[d].values;
      out[c * n_dims() + d] = vals[rest % vals.size()];
      rest /= static_cast<long long>(vals.size());
    }
  }
  return out;
}

}  // namespace hevdp::dp
