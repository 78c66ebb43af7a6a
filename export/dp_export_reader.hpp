// Reads the value functions and the policy of a DP export file back into a
// dp::Solution for the problem it was solved for, so that the library's
// forward passes can run from the file (tests/dp_export_test.cpp re-simulates
// a solve's trajectory from it).
#pragma once

#include <string>

#include "host/dp_problem.hpp"
#include "host/dp_solver.hpp"

namespace hevdp::hdf5_export {

// Throws InputError naming the file and dataset when the file is no DP
// export or its arrays do not have the problem's shape.
dp::Solution read_dp_export(const std::string& path, const dp::Problem& problem);

}  // namespace hevdp::hdf5_export
