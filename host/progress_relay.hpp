// Reports the progress of a backward pass that runs inside one OpenMP
// parallel region without running the Progress callback there: the region
// only publishes the number of stages done (an atomic store, which cannot
// throw), and a thread of the relay's own, outside any parallel region, calls
// the callback with it. An exception from the callback cannot cross an OpenMP
// region; the relay keeps it and finish() rethrows it on the calling thread
// once the region is over.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "host/dp_solver.hpp"

namespace hevdp::dp {

class ProgressRelay {
 public:
  // Without a callback no thread starts and publish() is a relaxed store.
  ProgressRelay(const Progress& progress, int total) : progress_(progress), total_(total) {
    if (progress_) thread_ = std::thread([this] { relay(); });
  }
  ~ProgressRelay() { stop(); }
  ProgressRelay(const ProgressRelay&) = delete;
  ProgressRelay& operator=(const ProgressRelay&) = delete;

  void publish(int done) noexcept { done_.store(done, std::memory_order_relaxed); }

  // After the parallel region: stops the thread, reports the final count on
  // the calling thread (unless the relay's last call said it already: the
  // counts a callback sees rise strictly) and rethrows what the callback
  // threw, if anything.
  void finish() {
    stop();
    if (failure_) std::rethrow_exception(failure_);
    const int done = done_.load(std::memory_order_relaxed);
    if (progress_ && (done != reported_ || done == 0)) progress_(done, total_);
  }

 private:
  // Often enough for a display that redraws ten times a second.
  static constexpr std::chrono::milliseconds kInterval{100};

  void relay() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!cv_.wait_for(lock, kInterval, [this] { return stopping_; })) {
      const int done = done_.load(std::memory_order_relaxed);
      if (done == reported_) continue;
      reported_ = done;
      lock.unlock();  // stop() must not wait for a slow callback to take the lock
      try {
        progress_(done, total_);
      } catch (...) {
        failure_ = std::current_exception();
        return;
      }
      lock.lock();
    }
  }

  void stop() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_one();
    thread_.join();
  }

  const Progress& progress_;
  const int total_;
  std::atomic<int> done_{0};
  int reported_ = 0;  // the relay thread's last count; finish() reads it after the join
  std::exception_ptr failure_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace hevdp::dp
