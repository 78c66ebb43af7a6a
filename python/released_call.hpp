// Runs a long C++ call off the Python thread: the GIL is released while it
// runs, its progress reaches a Python callback and Ctrl-C stops it.
//
// The work runs on a worker thread. The calling (Python) thread waits for it,
// calls the callback with each new progress and runs PyErr_CheckSignals, so
// that no Python code and no signal check ever runs inside the engine's OpenMP
// regions (where an exception could not propagate). On Ctrl-C, or when the
// callback raises, the work is told to stop: its progress hook throws at the
// next call outside a parallel region (every stage on the reference and
// OpenCL backends; each solve's start on cpu, whose backward pass is one
// parallel region), and the Python error is raised once the worker has ended.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <string>

namespace hevdp::python {

using ProgressHook = std::function<void(const std::string& solve, int stages_done, int stages_total)>;

// `work` gets the hook to hand to the solves; `callback` is None or a
// callable(solve, stages_done, stages_total).
void call_released(const std::function<void(const ProgressHook& hook)>& work, const pybind11::object& callback);

}  // namespace hevdp::python
