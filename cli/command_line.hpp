// The command line's definition: every subcommand, with its options bound to
// the fields below and their defaults, help and checks. The program parses
// argv with it (cli/app.cpp); the Python module parses its keyword arguments
// with it too, so that both take the same options with the same defaults.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace hevdp::cli {

struct CommandLine {
  CommandLine();
  CommandLine(const CommandLine&) = delete;  // the options refer to the fields
  CommandLine& operator=(const CommandLine&) = delete;

  CLI::App app{"hevdp: dynamic programming for hybrid-vehicle energy management under driveability constraints"};

  MissionOptions solve_options;
  Penalties penalties;
  std::string name = "solve";
  std::string model = "p2";  // solve --model: p2 (the paper's) or shev (docs/shev.md)
  ShevRequest shev_request;
  CLI::App* solve = nullptr;

  MissionOptions study_options;
  StudyRequest study_request;  // `given` is filled once the study's options are parsed
  CLI::App* study = nullptr;

  MissionOptions sweep_options;
  std::vector<double> sweep_gear, sweep_start, sweep_reserve;
  CLI::App* sweep = nullptr;

  MissionOptions tune_options;
  std::vector<std::string> targets;
  CLI::App* tune = nullptr;

  std::vector<std::string> plot_from;
  std::string plot_out;
  CLI::App* plot = nullptr;

  std::vector<std::string> controller_from;
  std::string controller_out;
  bool controller_quiet = false;
  CLI::App* controller_fit = nullptr;
  MissionOptions controller_options;
  ControllerRequest controller_request;
  CLI::App* controller_run = nullptr;

  CLI::App* vehicle_list = nullptr;
  std::string vehicle_choice, vehicle_out;  // a built-in's name or a file; empty: the default built-in
  CLI::App* vehicle_export = nullptr;

  MissionOptions cycle_options;  // only its --cycle and --mission
  CLI::App* cycle = nullptr;
  CLI::App* cycle_list = nullptr;

  CLI::App* devices = nullptr;
};

}  // namespace hevdp::cli
