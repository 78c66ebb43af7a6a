// What progress reporting costs a solve: the whole backward pass of the
// `paper` workload on the cpu backend (one parallel region, ProgressRelay)
// without a progress callback, as `-q` runs it, and with the hevdp program's
// own progress display (cli::ProgressBar, as a run with stderr in a log file
// draws it). Run with --benchmark_repetitions and random interleaving, so that
// the two share the machine's drift; on a machine too busy to resolve their
// difference, the parts bound it: one relay per solve (a thread started and
// joined) and one display update per 100 ms of solve.
//   build/bench/progress_bench --benchmark_repetitions=8 --benchmark_enable_random_interleaving=true 2> /dev/null
#include <benchmark/benchmark.h>

#include "cli/progress.hpp"
#include "host/dp_solver.hpp"
#include "host/progress_relay.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "model/p2/p2_model.hpp"
#include "workloads.hpp"
#include "run_registered.hpp"

namespace {

using namespace hevdp;

void backward(benchmark::State& state, const dp::Problem& problem, bool with_progress) {
  static const P2Model model;
  auto stage = model.make_structure_aware_stage(problem);
  for (auto _ : state) {
    cli::ProgressBar bar("paper", with_progress);
    dp::Progress progress;
    if (with_progress) progress = [&bar](int done, int total) { bar.update(done, total); };
    const dp::Solution solution = dp::solve_backward(problem, model, *stage, dp::available_memory_bytes(), progress);
    benchmark::DoNotOptimize(solution.cost_to_go.data());
  }
}

// A relay's whole life in a solve: its thread started, a count published, joined.
void relay(benchmark::State& state) {
  const dp::Progress progress = [](int done, int) { benchmark::DoNotOptimize(done); };
  for (auto _ : state) {
    dp::ProgressRelay r(progress, 3143);
    r.publish(3143);
    r.finish();
  }
}

// One call of the display (stderr not a terminal: the pacing check, and rarely a line).
void display_update(benchmark::State& state) {
  cli::ProgressBar bar("paper", true);
  int done = 0;
  for (auto _ : state) bar.update(1 + (done++ % 3142), 3143);
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Workload w = bench::workload("paper", HEVDP_SHARED_DATA);
  static const dp::Problem problem = build_p2_problem(parametric_vehicle(), w.cycle, w.options);
  for (const bool with_progress : {false, true})
    benchmark::RegisterBenchmark(with_progress ? "backward/paper/cpu/progress" : "backward/paper/cpu/quiet",
                                 [with_progress](benchmark::State& s) { backward(s, problem, with_progress); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("progress/relay_per_solve", relay)->Unit(benchmark::kMicrosecond)->UseRealTime();
  benchmark::RegisterBenchmark("progress/display_update", display_update);
  return hevdp::bench::run_registered(argc, argv);
}
