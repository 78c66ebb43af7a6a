// Solves of the p2 problem end to end: problem, backward pass, forward
// simulation, step-by-step description and summary.
#pragma once

#include <memory>
#include <string>

#include "host/backend.hpp"
#include "model/p2/p2_model.hpp"
#include "model/p2/p2_results.hpp"

namespace hevdp {

struct SolveSettings {
  std::size_t memory_limit_bytes = 0;  // 0: the memory available now
  bool stored_policy = false;          // forward pass with the stored policy instead of value-based
  // Whatever reads every stage's value rows (an export) needs the full store:
  // with it set, a solve whose full store does not fit the limit is refused
  // rather than checkpointed.
  bool full_store = false;
  dp::Progress progress;               // called as backward stages complete
  dp::BackendChoice backend;
  std::function<void(const std::string& message, bool warning)> notice;  // which backend runs, fallbacks
  const dp::StopFlag* stop = nullptr;  // once set, a backward pass throws dp::Stopped (host/dp_stop.hpp); null: never
  dp::CheckpointRecompute checkpoint_recompute = dp::CheckpointRecompute::automatic;  // when checkpointed
};

// Sees a solve's problem and whole solution (cost-to-go, violation and policy
// of every stage, with SolveSettings::full_store) before the solution is
// released, so that an export reads the solver's own arrays instead of a copy of them.
using SolutionSink = std::function<void(const dp::Problem& problem, const dp::Solution& solution, const P2Run& run)>;

// One vehicle, mission and grid solved for any number of penalty settings
// (a sweep, a tuning run, a study). What does not depend on the penalties is
// built once: the cycle's stage inputs, the parameter tables, the backend's
// stage with its prepared states (and, on OpenCL, the context, the built
// program and the device buffers). Each solve() gives the same bits as a fresh
// solver would (tests/p2_solve_test.cpp).
//
// Ownership: the solver keeps its own copy of the vehicle, the cycle and the
// options (taken by value; pass std::move to avoid the copy), and owns the
// problem, the model and the stage, which refers to those two. So
// `P2Solver s(load_vehicle_json(f), nedc(), options, settings)` is safe: no
// argument needs to outlive the constructor (tests/ownership_test.cpp). It
// can be neither copied nor moved, since the stage refers to its members.
class P2Solver {
 public:
  // Throws InputError when some stage cannot be driven at any soc, unless
  // options.clip_impossible_stages.
  P2Solver(Vehicle vehicle, Cycle cycle, P2Options options, SolveSettings settings);
  P2Solver(const P2Solver&) = delete;  // the stage refers to problem_ and model_
  P2Solver& operator=(const P2Solver&) = delete;

  // `progress`, when set, replaces the settings' progress for this solve;
  // `sink`, when set, is called with the solution once the run is described.
  P2Run solve(const Penalties& penalties, const std::string& name, const dp::Progress& progress = {},
              const SolutionSink& sink = {});
  double setup_seconds() const { return setup_seconds_; }
  // Made from the sizes and checked against the limit before the problem was
  // built; it names the memory mode the solves run in.
  const dp::MemoryEstimate& memory_estimate() const { return estimate_; }
  const P2Options& options() const { return options_; }
  const Vehicle& vehicle() const { return vehicle_; }
  const Cycle& cycle() const { return cycle_; }
  int n_stages() const { return problem_.n_stages; }

 private:
  Vehicle vehicle_;
  Cycle cycle_;
  P2Options options_;
  SolveSettings settings_;
  dp::Problem problem_;
  P2Model model_;
  dp::MemoryEstimate estimate_;
  std::size_t memory_limit_ = 0;  // bytes, as the settings give it or available at construction
  std::unique_ptr<dp::BellmanStage> stage_;
  double setup_seconds_ = 0;
  int clipped_stages_ = 0;
  double wheel_energy_missed_J_ = 0;
};

// The sizes build_p2_problem will give (tests/memory_estimate_test.cpp checks
// that they agree), for the estimate made before anything is allocated.
dp::ProblemShape p2_problem_shape(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options);

// The estimate of the full store for this vehicle, mission, grid and backend choice.
dp::MemoryEstimate p2_memory_estimate(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                                      const dp::BackendChoice& backend);
// What P2Solver checks against the memory limit before building anything:
// the full store's estimate where it fits, else the checkpointed one
// (dp::plan_memory), refused with an InputError when neither fits (or, with
// full_store, when the full store does not).
dp::MemoryEstimate p2_memory_plan(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options,
                                  const dp::BackendChoice& backend, std::size_t limit_bytes, bool full_store);

// One solve at options.penalties; its solve_seconds include the setup.
P2Run solve_p2(const Vehicle& vehicle, const Cycle& cycle, const P2Options& options, const SolveSettings& settings,
               const std::string& name);

}  // namespace hevdp
