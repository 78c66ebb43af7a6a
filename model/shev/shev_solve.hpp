// Solves of the series-hybrid benchmark end to end: problem, backward pass,
// forward simulation from the exact state, the step-by-step description, the
// summary and the published set-up's own evaluation of the result.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "host/backend.hpp"
#include "host/dp_solver.hpp"
#include "model/shev/shev_data.hpp"
#include "model/shev/shev_model.hpp"
#include "model/shev/shev_problem.hpp"

namespace hevdp::shev {

struct ShevSettings {
  std::size_t memory_limit_bytes = 0;  // 0: the memory available now
  dp::Progress progress;
  dp::BackendChoice backend;
  std::function<void(const std::string& message, bool warning)> notice;
  const dp::StopFlag* stop = nullptr;  // once set, a backward pass throws dp::Stopped (host/dp_stop.hpp)
  bool full_store = false;  // keep every stage's value rows (an export reads them); else checkpointed where they do not fit
  dp::CheckpointRecompute checkpoint_recompute = dp::CheckpointRecompute::automatic;  // when checkpointed
};

// One DP step: the state at its start, the control and what it did.
struct ShevStep {
  double time_s = 0;
  double speed_mps = 0;
  double motor_power_W = 0;
  double u = 0;
  double gen_power_W = 0;
  double battery_power_W = 0;
  double battery_current_A = 0;
  double soc = 0;
  double temperature_C = 0;  // the fixed 20 C of the one-state experiments
  double fuel_g = 0;
};

// How the thesis evaluated its DynaProg numbers (shev_dynaprog.m ->
// sys_fwd.m, totalCost.m; docs/shev.md): the control sequence re-simulated
// with Kutta's 3/8 rule on the power interpolated in time (logistic soc
// factors in the one-state experiments), fuel by the trapezoidal rule over
// the time nodes with u = 0 appended.
struct PublishedEvaluation {
  double fuel_g = 0;
  double soc_final = 0;
  double temperature_final_C = 0;
};

struct ShevSummary {
  std::string name;
  Experiment experiment = Experiment::base;
  std::string data_source;
  std::string cycle_name;  // ShevData::cycle_name
  double fuel_g = 0;  // the DP's objective: the sum of the stages' fuel
  double soc_initial = 0, soc_final = 0;
  bool soc_final_in_window = true;
  std::array<double, 2> soc_final_window{};  // the data's, or the request's in its place
  // The one-state battery's fixed temperature, or two-state's heat exchange's.
  double ambient_temperature_C = 0;
  double temperature_initial_C = 0, temperature_final_C = 0, temperature_max_C = 0;
  PublishedEvaluation published_evaluation;
  bool current_limits = false;
  double current_limit_A = 0;
  double battery_current_max_A = 0, battery_current_min_A = 0;
  int steps_above_current_limit = 0;
  bool feasible = true;
  int first_infeasible_step = -1;
  double initial_violation = 0;
  dp::UniformRange soc_grid, temperature_grid, u_grid;
  long long n_states = 0, n_controls = 0;
  int n_stages = 0;
  double solve_seconds = 0;
  std::string backend, device;
  int checkpoint_spacing = 0, checkpoints = 0;  // 0: the full store (host/dp_checkpoints.hpp)
  dp::RecomputeCounts recomputed;                // checkpointed: what the forward pass recomputed
};

struct ShevRun {
  ShevSummary summary;
  std::vector<ShevStep> steps;
  double soc_end = 0, temperature_end_C = 0;  // the state after the last step
};

// Sees the problem and whole solution before the solution is released (the --export-dp file).
using ShevSolutionSink = std::function<void(const dp::Problem& problem, const dp::Solution& solution, const ShevRun& run)>;

class ShevSolver {
 public:
  ShevSolver(ShevData data, ShevOptions options, ShevSettings settings);
  ShevSolver(const ShevSolver&) = delete;  // the stage refers to problem_ and model_
  ShevSolver& operator=(const ShevSolver&) = delete;
  ShevRun solve(const std::string& name, const ShevSolutionSink& sink = {});
  const dp::MemoryEstimate& memory_estimate() const { return estimate_; }
  const dp::Problem& problem() const { return problem_; }
  const ShevOptions& options() const { return options_; }
  const ShevData& data() const { return data_; }

 private:
  ShevData data_;
  ShevOptions options_;
  ShevSettings settings_;
  dp::Problem problem_;
  ShevModel model_;
  dp::MemoryEstimate estimate_;
  std::size_t memory_limit_ = 0;
  std::unique_ptr<dp::BellmanStage> stage_;
  double setup_seconds_ = 0;
};

dp::MemoryEstimate shev_memory_estimate(const ShevData& data, const ShevOptions& options,
                                        const dp::BackendChoice& backend);

// The forward result described step by step, with the summary's fields but
// timing and backend.
ShevRun describe_shev_run(const ShevData& data, const ShevOptions& options, const dp::Problem& problem,
                          const dp::ForwardResult& forward);

PublishedEvaluation published_evaluation(const ShevData& data, const ShevOptions& options,
                                         const std::vector<double>& u);

}  // namespace hevdp::shev
