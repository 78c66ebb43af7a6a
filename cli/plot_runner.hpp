// Figures and reports are drawn by plot/hevdp_plot.py (matplotlib); this runs
// it. The interpreter and script default to what CMake found at configure time
// and can be overridden with HEVDP_PYTHON and HEVDP_PLOT_SCRIPT.
#pragma once

#include <string>
#include <vector>

namespace hevdp::cli {

// Runs the script with `args` and returns its exit status (2: bad input).
// Throws InputError when the interpreter or the script cannot be started.
int run_plot_script(const std::vector<std::string>& args);

}  // namespace hevdp::cli
