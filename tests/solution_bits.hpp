// Bit identity of two backward passes, for the tests of every backend.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "host/dp_solver.hpp"

namespace hevdp::testing {

// Every bit of two backward passes: cost-to-go and violation of each stage,
// and the policy.
inline ::testing::AssertionResult same_solution_bits(const dp::Solution& a, const dp::Solution& b) {
  if (a.cost_to_go.size() != b.cost_to_go.size() || a.violation.size() != b.violation.size())
    return ::testing::AssertionFailure() << "sizes differ";
  for (int k = 0; k <= a.n_stages; ++k) {
    if (std::memcmp(a.cost_to_go_at(k), b.cost_to_go_at(k), a.n_states * sizeof(dp_real)) != 0)
      return ::testing::AssertionFailure() << "cost-to-go differs at stage " << k;
    if (std::memcmp(a.violation_at(k), b.violation_at(k), a.n_states * sizeof(dp_real)) != 0)
      return ::testing::AssertionFailure() << "violation differs at stage " << k;
  }
  if (a.policy.bytes() != b.policy.bytes()) return ::testing::AssertionFailure() << "policy differs";
  return ::testing::AssertionSuccess();
}

}  // namespace hevdp::testing
