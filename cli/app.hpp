// The hevdp command line: solve, study, sweep, tune, plot, vehicle, cycle, devices.
#pragma once

#include "app/process_group.hpp"

namespace hevdp::cli {

// Exit codes: 0 success, 2 bad input or usage, 1 anything else. With several
// ranks, a failure ends all of them (ProcessGroup::abort).
int run(int argc, char** argv, app::ProcessGroup& group);
int run(int argc, char** argv);  // this process only

}  // namespace hevdp::cli
