// Runs a long C++ call off the Python thread: the GIL is released while it
// runs, its progress reaches a Python callback and Ctrl-C stops it.
//
// The work runs on a worker thread. The calling (Python) thread waits for it,
// calls the callback with each new progress and runs PyErr_CheckSignals, so
// that no Python code and no signal check ever runs inside the engine's OpenMP
// regions (where an exception could not propagate). On Ctrl-C, or when the
// callback raises, the work is told to stop: the stop flag it hands to the
// engine is set, which ends the backward pass under way within a stage or so
// on every backend (dp::Stopped, host/dp_stop.hpp), and its progress hook
// throws at the next call outside a parallel region; the Python error is
// raised once the worker has ended, and the work's result is dropped.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <string>

#include "host/dp_stop.hpp"

namespace hevdp::python {

using ProgressHook = std::function<void(const std::string& solve, int stages_done, int stages_total)>;

// `work` gets the hook and the stop flag to hand to the solves; `callback` is
// None or a callable(solve, stages_done, stages_total).
void call_released(const std::function<void(const ProgressHook& hook, const dp::StopFlag& stop)>& work,
                   const pybind11::object& callback);

}  // namespace hevdp::python
