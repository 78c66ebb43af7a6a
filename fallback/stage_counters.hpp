// Work counters for a backward pass that runs in one parallel region: per
// stage, threads claim work items with an atomic counter and wait only for
// the items a stage depends on, never for each other at a barrier. A thread
// the OS preempts (two cores shared with a compiler) then delays the others
// by at most the item it holds, where a barrier per stage would delay every
// stage by its whole time slice.
#pragma once

#include <atomic>
#include <thread>

#include "host/dp_stop.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace hevdp::dp {

struct alignas(64) StageCounters {
  std::atomic<int> prepare_claimed{0};
  std::atomic<int> prepare_finished{0};
  std::atomic<int> ready{0};  // 1 once the stage's controls are selected
  std::atomic<int> blocks_claimed{0};
  std::atomic<int> blocks_finished{0};
  std::atomic<int> done{0};   // 1 once every block and the policy row are stored
};

// Spins briefly (the other thread usually finishes its item within
// microseconds), then yields the core to whoever holds the work. Returns
// false, without waiting longer, once `stop` is set: the thread that was to
// set the flag may have stopped before it.
inline bool wait_for_flag(const std::atomic<int>& flag, const StopFlag* stop) {
  for (int spin = 0; flag.load(std::memory_order_acquire) == 0; ++spin) {
    if (stop_requested(stop)) return false;
    if (spin < 4000) {
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
  return true;
}

}  // namespace hevdp::dp
