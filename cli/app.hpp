// The hevdp command line: solve, study, vehicle, cycle.
#pragma once

namespace hevdp::cli {

// Exit codes: 0 success, 2 bad input or usage, 1 anything else.
int run(int argc, char** argv);

}  // namespace hevdp::cli
