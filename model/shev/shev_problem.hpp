// The series-hybrid benchmark's three experiments as DP problems
// (docs/shev.md): grids, parameters, the e-machine power per stage, the
// final soc window as a level-set constraint.
#pragma once

#include <string>
#include <vector>

#include "host/dp_grid.hpp"
#include "host/dp_memory_estimate.hpp"
#include "host/dp_problem.hpp"
#include "model/shev/shev_data.hpp"

namespace hevdp::shev {

enum class Experiment { base, small_battery, two_state };
// "base", "small-battery", "two-state"; InputError about the field id `field` otherwise.
Experiment parse_experiment(const std::string& name, const std::string& field);
std::string experiment_name(Experiment e);

struct ShevOptions {
  Experiment experiment = Experiment::base;
  // The published grids (DynaProg's, shev_dynaprog.m).
  dp::UniformRange soc_grid{0.4, 0.0005, 0.8};
  dp::UniformRange temperature_grid{-10, 0.1, 20};  // two-state only
  dp::UniformRange u_grid{0, 0.0125, 1};            // linspace(0, 1, 81)
  // The data's +-108 A, which the published set-up does not enforce.
  bool current_limits = false;
  // The published one-state code's backward pass evaluates the open-circuit
  // voltage at the soc grid's first node for every state (docs/shev.md).
  bool published_ocv_quirk = false;
};

bool has_temperature_state(const ShevOptions& o);

// The sizes build_shev_problem will give, for the memory estimate.
dp::ProblemShape shev_problem_shape(const ShevData& data, const ShevOptions& options);
// InputError about soc_grid, temperature_grid or u_grid for grids the problem cannot use.
void check_shev_options(const ShevData& data, const ShevOptions& options);
std::vector<dp_real> pack_shev_params(const ShevData& data, const ShevOptions& options);
dp::Problem build_shev_problem(const ShevData& data, const ShevOptions& options);
std::vector<dp_real> shev_initial_state(const ShevData& data, const ShevOptions& options);

}  // namespace hevdp::shev
