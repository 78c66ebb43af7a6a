// What every p2 run (solve, study, sweep, tune) shares: its request checked
// and its vehicle and mission loaded (Setup), the solver's settings, and one
// solve with the checks a user should hear about.
#pragma once

#include <string>

#include "app/mission_cycles.hpp"
#include "app/output_dir.hpp"
#include "app/process_group.hpp"
#include "app/requests.hpp"
#include "app/run_listener.hpp"
#include "model/p2/p2_solve.hpp"

namespace hevdp::app {

// Checks the request's fields (ranges, grids, backend options): InputError
// naming the field by id. load_setup calls it; a front end may call it early.
void check_p2_request(const P2Request& request);

// Penalty factors: each finite, from 0 to 1e12 g; their fields' ids are
// prefix + gear_penalty, start_penalty and reserve_penalty.
void check_penalties(const Penalties& penalties, const std::string& prefix);

// The vehicle: the object given, a built-in's name or a file, or the default built-in.
Vehicle load_vehicle(const P2Request& request);
// The mission: the cycles given (objects, or names and files back to back),
// the named mission, or by default the paper's (kPaperMission; load_cycles).
Cycle load_mission(const P2Request& request, RunListener& listener);

// Vehicle, mission and options, loaded and checked.
struct Setup {
  Vehicle vehicle;
  Cycle cycle;
  P2Options options;
};
Setup load_setup(const P2Request& request, RunListener& listener, const ProcessGroup& group);
// The same for a request already checked (check_p2_request) whose vehicle is
// loaded (load_vehicle), so that a caller who needs the vehicle first loads it once.
Setup load_setup(const P2Request& request, Vehicle vehicle, RunListener& listener, const ProcessGroup& group);

// A result folder's first file, the vehicle.json it was solved for, so that it
// can be re-run and plotted (engine map) on its own.
ResultFiles setup_files(const Setup& setup);

// A solver's settings for the request; its notices go to the listener.
SolveSettings solve_settings(const P2Request& request, RunListener& listener);

// One solve; throws when no strategy is feasible, warns when the final soc
// misses its window. `sink` sees the solution before it is released (the
// export_dp file).
P2Run run_one(P2Solver& solver, const Penalties& penalties, RunListener& listener, const std::string& name,
              const SolutionSink& sink = {});

}  // namespace hevdp::app
