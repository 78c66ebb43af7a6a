#include "released_call.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace py = pybind11;

namespace hevdp::python {
namespace {

// How often the Python thread looks for Ctrl-C while no progress arrives.
constexpr std::chrono::milliseconds kSignalPoll{50};

struct Progress {
  std::string solve;
  int done = 0;
  int total = 0;
};

struct SharedState {
  std::mutex mutex;
  std::condition_variable changed;
  bool finished = false;
  // Progress not yet handed to the callback: every solve's start and end, and
  // its latest stage in between (stages that arrive faster than the callback
  // runs are skipped).
  std::deque<Progress> fresh;
  std::exception_ptr error;
  dp::StopFlag stop{false};
};

class Stopped : public std::exception {
 public:
  const char* what() const noexcept override { return "stopped from Python"; }
};

}  // namespace

void call_released(const std::function<void(const ProgressHook& hook, const dp::StopFlag& stop)>& work,
                   const py::object& callback) {
  auto state = std::make_shared<SharedState>();
  const ProgressHook hook = [state](const std::string& solve, int done, int total) {
    {
      std::lock_guard<std::mutex> lock(state->mutex);
      std::deque<Progress>& q = state->fresh;
      if (!q.empty() && q.back().solve == solve && q.back().done > 0)
        q.back().done = done;
      else
        q.push_back(Progress{solve, done, total});
    }
    state->changed.notify_all();
    if (state->stop.load() && !omp_in_parallel()) throw Stopped();
  };
  std::thread worker([state, &work, &hook] {
    try {
      work(hook, state->stop);
    } catch (...) {
      state->error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(state->mutex);
      state->finished = true;
    }
    state->changed.notify_all();
  });

  std::optional<py::error_already_set> pending;  // raised once the worker has ended
  for (bool finished = false; !finished;) {
    std::deque<Progress> progress;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(state->mutex);
      state->changed.wait_for(lock, kSignalPoll, [&] { return state->finished || !state->fresh.empty(); });
      finished = state->finished;
      progress.swap(state->fresh);
    }
    if (pending) continue;  // stopping: wait for the worker, call nothing more
    if (PyErr_CheckSignals() != 0) {
      pending.emplace();  // takes the KeyboardInterrupt (or the signal handler's error)
    } else if (!callback.is_none()) {
      try {
        for (const Progress& p : progress) callback(p.solve, p.done, p.total);
      } catch (py::error_already_set& e) {
        pending.emplace(std::move(e));
      }
    }
    if (pending) state->stop.store(true);
  }
  worker.join();
  if (pending) throw *pending;
  if (state->error) std::rethrow_exception(state->error);
}

}  // namespace hevdp::python
