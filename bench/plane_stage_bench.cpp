// One Bellman stage of the plane form (kernels/dp_common.h) on the tests'
// two-state model (tests/plane_model.h) at the size of the series hybrid's
// two-state experiment: 801 x 301 states, 81 controls. Backends: the scalar
// full-grid reference, the cpu plane stage per instruction set, OpenCL on
// every device with fp64 with both lane widths. The next stage's violation
// is one value everywhere (most stages of a mission: "uniform") or the
// terminal window's ("varying"). pairs/s: state x control pairs per second
// of wall time.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "host/opencl_stage.hpp"
#include "plane_problem.hpp"
#include "run_registered.hpp"

namespace {

using namespace hevdp;

dp::Problem bench_problem() {
  dp::Problem p = dp::cell_problem(801, 301, {0.7});
  std::vector<double> power;
  for (int i = 0; i <= 80; ++i) power.push_back(-0.6 + 0.015 * i);
  p.controls = dp::ControlGrid();
  p.controls.add("power", power);
  return p;
}

void run_stage(benchmark::State& state, const dp::Problem& problem, dp::BellmanStage& stage, bool uniform) {
  const long long n = problem.states.n_states();
  std::vector<dp_real> next(problem.terminal_cost), out(n), violation(n);
  std::vector<dp_real> violation_next = uniform ? std::vector<dp_real>(n, 0.0) : problem.terminal_violation;
  std::vector<uint32_t> policy(n);
  for (auto _ : state) {
    stage.run(0, {next.data(), violation_next.data(), out.data(), violation.data(), policy.data()});
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(n * problem.controls.n_controls()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

int main(int argc, char** argv) {
  static const dp::CellModel model;
  static const dp::Problem problem = bench_problem();
  const dp::Problem* p = &problem;
  for (bool uniform : {true, false}) {
    const char* next = uniform ? "uniform" : "varying";
    benchmark::RegisterBenchmark(fmt::format("plane/{}/reference", next).c_str(), [p, uniform](benchmark::State& s) {
      auto stage = model.make_reference_stage(*p);
      run_stage(s, *p, *stage, uniform);
    })->Unit(benchmark::kMillisecond)->UseRealTime();
    for (auto [isa, label] : {std::pair{dp::line::Isa::kBaseline, "sse2"}, std::pair{dp::line::Isa::kAvx2, "avx2"},
                              std::pair{dp::line::Isa::kAvx512, "avx512"}}) {
      if (!dp::line::supported(isa)) continue;
      benchmark::RegisterBenchmark(fmt::format("plane/{}/cpu-{}", next, label).c_str(),
                                   [p, isa, uniform](benchmark::State& s) {
                                     dp::StructureAwareStage<dp::CellFunctions> stage(*p, isa);
                                     run_stage(s, *p, stage, uniform);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    for (const dp::OpenClDevice& d : dp::opencl_devices()) {
      if (!d.fp64) continue;
      for (int lanes : {1, 8}) {
        benchmark::RegisterBenchmark(fmt::format("plane/{}/opencl{}-lanes{}", next, d.index, lanes).c_str(),
                                     [p, d, lanes, uniform](benchmark::State& s) {
                                       dp::OpenClOptions options;
                                       options.lanes = lanes;
                                       dp::OpenClStage stage(*p, model, d, options);
                                       s.SetLabel(d.name);
                                       run_stage(s, *p, stage, uniform);
                                     })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  return hevdp::bench::run_registered(argc, argv);
}
