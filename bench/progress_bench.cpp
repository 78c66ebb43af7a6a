// What progress reporting costs a solve: the whole backward pass of the
// `paper` workload on the cpu backend (one parallel region, ProgressRelay)
// without a progress callback, as `-q` runs it, and with the hevdp program's
// own progress display (cli::ProgressBar, as a run with stderr in a log file
// draws it). Run with --benchmark_repetitions and random interleaving, so that
// the two share the machine's drift:
//   build/bench/progress_bench --benchmark_repetitions=8 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include "cli/progress.hpp"
#include "host/dp_solver.hpp"
#include "model/default_vehicle.hpp"
#include "model/p2_model.hpp"
#include "workloads.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  const bench::Workload w = bench::workload("paper", HEVDP_SHARED_DATA);
  static const dp::Problem problem = build_p2_problem(default_vehicle(), w.cycle, w.options);
  benchmark::RegisterBenchmark("backward/paper/cpu/quiet", [](benchmark::State& s) { backward(s, problem, false); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("backward/paper/cpu/progress", [](benchmark::State& s) { backward(s, problem, true); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
