// A request from outside to stop a solve (Ctrl-C in a front end that cannot
// just let the signal end the process, as the Python module). The engine
// checks it between stages and inside its long parallel regions, and throws
// Stopped; what the pass had computed is dropped with the Solution, so no
// partial result leaves the engine. It knows nothing of who sets the flag.
#pragma once

#include <atomic>
#include <stdexcept>

namespace hevdp::dp {

using StopFlag = std::atomic<bool>;

class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("the solve was stopped before it finished") {}
};

// Relaxed: the flag carries no data, and a stage later is soon enough.
inline bool stop_requested(const StopFlag* flag) { return flag && flag->load(std::memory_order_relaxed); }

inline void throw_if_stopped(const StopFlag* flag) {
  if (stop_requested(flag)) throw Stopped();
}

}  // namespace hevdp::dp
