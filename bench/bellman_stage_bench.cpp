// One Bellman stage per workload (bench/workloads.hpp) and backend: the
// scalar full-grid reference, the structure-aware CPU stage, and OpenCL
// (structure-aware) on every device with fp64, with both lane widths. The counter pairs/s counts
// full-grid state x control pairs per second of wall time, so backends
// compare on the same work.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "host/opencl_stage.hpp"
#include "model/vehicles/parametric_vehicle.hpp"
#include "model/p2/p2_model.hpp"
#include "workloads.hpp"
#include "run_registered.hpp"

namespace {

using namespace hevdp;

void run_stage(benchmark::State& state, const dp::Problem& problem, dp::BellmanStage& stage) {
  const long long n = problem.states.n_states();
  std::vector<dp_real> next(problem.terminal_cost), out(n), violation(n);
  std::vector<dp_real> violation_next(problem.terminal_violation);
  violation_next.resize(n, 0.0);
  std::vector<uint32_t> policy(n);
  // The first stage from mid-mission on that accelerates at speed: every
  // control is evaluated in full there.
  int k = problem.n_stages / 2;
  while (k + 1 < problem.n_stages &&
         !(problem.exo_at(k)[P2_EXO_SPEED_MPS] > 5.0 && problem.exo_at(k)[P2_EXO_ACCEL_MPS2] > 0.2))
    ++k;
  for (auto _ : state) {
    stage.run(k, {next.data(), violation_next.data(), out.data(), violation.data(), policy.data()});
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(n * problem.controls.n_controls()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

int main(int argc, char** argv) {
  static const P2Model model;
  static std::vector<std::unique_ptr<dp::Problem>> problems;
  for (const char* name : {"tiny", "paper", "fine"}) {
    const bench::Workload w = bench::workload(name, HEVDP_SHARED_DATA);
    problems.push_back(std::make_unique<dp::Problem>(build_p2_problem(parametric_vehicle(), w.cycle, w.options)));
    const dp::Problem* p = problems.back().get();
    benchmark::RegisterBenchmark(fmt::format("stage/{}/reference", name).c_str(), [p](benchmark::State& s) {
      auto stage = model.make_reference_stage(*p);
      run_stage(s, *p, *stage);
    })->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark(fmt::format("stage/{}/cpu", name).c_str(), [p](benchmark::State& s) {
      auto stage = model.make_structure_aware_stage(*p);
      run_stage(s, *p, *stage);
    })->Unit(benchmark::kMillisecond)->UseRealTime();
    // The cpu stage's vector loops per instruction set (cpu above takes the widest).
    for (auto [isa, label] : {std::pair{dp::line::Isa::kBaseline, "sse2"}, std::pair{dp::line::Isa::kAvx2, "avx2"},
                              std::pair{dp::line::Isa::kAvx512, "avx512"}}) {
      if (!dp::line::supported(isa)) continue;
      benchmark::RegisterBenchmark(fmt::format("stage/{}/cpu-{}", name, label).c_str(), [p, isa](benchmark::State& s) {
        dp::StructureAwareStage<P2Functions> stage(*p, isa);
        run_stage(s, *p, stage);
      })->Unit(benchmark::kMillisecond)->UseRealTime();
    }
    // OpenCL with the device's default lanes, then with the other lane
    // width (1 or 8 soc states per work item) for comparison.
    for (const dp::OpenClDevice& d : dp::opencl_devices()) {
      if (!d.fp64) continue;
      for (const char* variant : {"", "-lanes1", "-lanes8"}) {
        const int lanes = variant[0] ? variant[6] - '0' : dp::OpenClOptions::kAuto;
        if (lanes == (d.is_gpu ? 1 : 8)) continue;  // the default, above
        benchmark::RegisterBenchmark(fmt::format("stage/{}/opencl{}{}", name, d.index, variant).c_str(),
                                     [p, d, lanes](benchmark::State& s) {
                                       dp::OpenClOptions options;
                                       options.lanes = lanes;
                                       dp::OpenClStage stage(*p, model, d, options);
                                       s.SetLabel(d.name);
                                       run_stage(s, *p, stage);
                                     })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  return hevdp::bench::run_registered(argc, argv);
}
