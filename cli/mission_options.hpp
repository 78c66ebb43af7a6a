// The command-line options of every p2 run (solve, study, sweep, tune,
// controller run), bound to the fields of app::P2Request, and the options
// that only the CLI has (--out, -q). The checks of the values are the
// request's (app/p2_setup.cpp); these parse the text.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "app/requests.hpp"

namespace hevdp::cli {

// What the CLI adds to a request: where the result folder goes, and whether it talks.
struct Output {
  std::string out;
  bool quiet = false;
};

void add_mission_options(CLI::App* command, app::P2Request& request, Output& output);
// --vehicle NAME|FILE alone (also used by `hevdp vehicle export`).
void add_vehicle_option(CLI::App* command, std::string& vehicle);
// The --cycle and --mission options alone (`hevdp cycle` has no others).
void add_cycle_options(CLI::App* command, app::P2Request& request);
// A grid option LO:STEP:HI bound to `range` (its errors about `field`).
CLI::Option* add_grid_option(CLI::App* command, const std::string& name, dp::UniformRange& range,
                             const std::string& field, const std::string& help);
CLI::Option* add_grid_option(CLI::App* command, const std::string& name, std::optional<dp::UniformRange>& range,
                             const std::string& field, const std::string& help);
// --backend, --device, --work-group-size, --work-item-lanes, --opencl-cache.
void add_backend_options(CLI::App* command, dp::BackendChoice& backend);
// --out (required) and -q.
void add_output_options(CLI::App* command, Output& output);

}  // namespace hevdp::cli
