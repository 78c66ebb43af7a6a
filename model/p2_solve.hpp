// One solve of the p2 problem end to end: problem, backward pass, forward
// simulation, step-by-step description and summary.
#pragma once

#include <string>

#include "host/backend.hpp"
#include "p2_results.hpp"

namespace hevdp {

struct SolveSettings {
  std::size_t memory_limit_bytes = 0;  // 0: the memory available now
  bool stored_policy = false;          // forward pass with the stored policy instead of value-based
  dp::Progress progress;               // called as backward stages complete
  dp::BackendChoice backend;
  std::function<void(const std::string& message, bool warning)> notice;  // which backend runs, fallbacks
};

P2Run solve_p2(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const SolveSettings& settings,
               const std::string& name);

}  // namespace hevdp
