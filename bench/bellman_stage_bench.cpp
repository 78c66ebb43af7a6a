// One Bellman stage of the scalar reference on the paper's grid (soc step
// 0.001 x 5 gears x 2 engine states; alpha step 0.05 x 5 gears), at a
// stage of the Artemis mission with traction.
#include <benchmark/benchmark.h>

#include "model/default_vehicle.hpp"
#include "model/p2_model.hpp"
#include "model/p2_problem.hpp"

namespace {

void BM_ReferenceStagePaperGrid(benchmark::State& state) {
  using namespace hevdp;
  const Cycle mission = load_cycle_csv(std::string(HEVDP_SHARED_DATA) + "/cycles/artemis_rural_road.csv");
  const dp::Problem problem = build_p2_problem(default_vehicle(), mission, P2Options{});
  const P2Model model;
  auto stage = model.make_reference_stage(problem);
  const long long n = problem.states.n_states();
  std::vector<dp_real> next(problem.terminal_cost), out(n);
  std::vector<uint32_t> policy(n);
  const int k = 300;  // mid-cycle, driving
  for (auto _ : state) {
    stage->run(k, next.data(), out.data(), policy.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["state_controls/s"] = benchmark::Counter(
      static_cast<double>(n * problem.controls.n_controls()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferenceStagePaperGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
