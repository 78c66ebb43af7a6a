// The generic DP engine (hevdp::engine): a problem as data (grids, stages,
// exogenous inputs, parameters, terminal cost), a model as four functions in a
// shared header (see kernels/dp_common.h and docs/api.md), the backends that
// run its Bellman stage (reference, cpu, opencl; bit-identical) and the
// backward and forward passes. It knows no vehicles.
#pragma once

#include "fallback/shared_header_model.hpp"  // dp::SharedHeaderModel: a shared header bound to the engine
#include "host/backend.hpp"                  // dp::BackendChoice, dp::make_bellman_stage
#include "host/dp_grid.hpp"                  // dp::StateGrid, dp::ControlGrid, dp::UniformRange
#include "host/dp_problem.hpp"               // dp::Problem
#include "host/dp_solver.hpp"                // dp::solve_backward, dp::forward_value_based, dp::forward_stored_policy
#include "host/dp_stop.hpp"                  // dp::StopFlag, dp::Stopped: stopping a backward pass from another thread
#include "host/input_error.hpp"              // InputError: what a user can fix
#include "host/opencl_device_info.hpp"       // dp::list_opencl_devices
