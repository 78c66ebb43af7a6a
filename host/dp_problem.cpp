#include "host/dp_problem.hpp"

#include <fmt/format.h>

#include "host/input_error.hpp"

namespace hevdp::dp {

void Problem::check() const {
  if (n_stages < 1) throw InputError("DP problem: the horizon has no stages (a cycle needs at least 2 samples)");
  if (states.n_dims() < 1) throw InputError("DP problem: empty state grid");
  if (controls.n_dims() < 1) throw InputError("DP problem: empty control grid");
  if (n_exo > DP_MAX_EXO) throw InputError(fmt::format("DP problem: at most {} exogenous inputs", DP_MAX_EXO));
  if (exo.size() != static_cast<size_t>(n_stages) * n_exo)
    throw InputError(fmt::format("DP problem: {} exogenous values for {} stages x {} inputs", exo.size(), n_stages, n_exo));
  if (terminal_cost.size() != static_cast<size_t>(states.n_states()))
    throw InputError(fmt::format("DP problem: terminal cost has {} values for {} states", terminal_cost.size(), states.n_states()));
  if (!terminal_violation.empty() && terminal_violation.size() != static_cast<size_t>(states.n_states()))
    throw InputError(fmt::format("DP problem: terminal violation has {} values for {} states", terminal_violation.size(),
                                 states.n_states()));
}

}  // namespace hevdp::dp
