// Seconds of the cycle that no control can drive from any state of the grid:
// the e-machine asks the battery for more than it can deliver (or take, with
// the current limits) whatever share of its power the gen-set supplies. No
// grid solves such a cycle, so it is bad input, refused before the backward
// pass, and not a forward pass that finds no feasible control at its first
// step.
#pragma once

#include "host/dp_model.hpp"
#include "host/dp_problem.hpp"
#include "model/shev/shev_data.hpp"
#include "model/shev/shev_problem.hpp"

namespace hevdp::shev {

// InputError naming the cycle's file, the seconds (at most 8 of them and a
// count of the rest) and the grid options that bound the controls.
void refuse_impossible_stages(const dp::Problem& problem, const dp::Model& model, const ShevData& data,
                              const ShevOptions& options);

}  // namespace hevdp::shev
