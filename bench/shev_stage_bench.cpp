// Where the series hybrid's stage time goes: one Bellman stage of the base
// (line form) and two-state (plane form) experiments at the published grids
// on the cpu stage, side by side with the model's next-state arithmetic
// alone over the same pairs (shev_line_next / shev_plane_next: one square
// root and one division per pair, vectorized over neighbouring states as the
// stage does, on the same threads). That arithmetic is the model's, so no
// restructuring of the stage's loops can go below it: its pairs/s bounds the
// solve's (docs/shev.md, "Speed and memory").
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "fallback/line_lanes.hpp"
#include "fallback/prepared_controls.hpp"
#include "fallback/structure_aware_stage.hpp"
#include "model/shev/shev_data.hpp"
#include "model/shev/shev_model.hpp"
#include "model/shev/shev_problem.hpp"
#include "run_registered.hpp"

namespace {

using namespace hevdp;
using shev::ShevFunctions;

constexpr int kLanes = dp::line::kLanes;

// A stage that draws power at speed (every control evaluated in full).
int busy_stage(const dp::Problem& p) {
  int k = p.n_stages / 2;
  while (k + 1 < p.n_stages && !(p.exo_at(k)[SHEV_EXO_MOTOR_POWER_W] > 10e3)) ++k;
  return k;
}

// The stage's inputs laid out as its lanes read them: per block of kLanes
// neighbouring socs (at one temperature), each state intermediate kLanes
// apart.
struct LaneInputs {
  int n_blocks = 0;
  std::vector<dp_real> soc, temperature, sinter;  // per padded state; sinter [block][i][lane]
  dp::PreparedControls<ShevFunctions> controls;
  explicit LaneInputs(const dp::Problem& p) : controls(p.controls) {
    const dp::StateGrid& g = p.states;
    const bool plane = g.n_dims() == 2;
    const int n_soc = g.dims()[0].size;
    const int n_t = plane ? g.dims()[1].size : 1;
    const int per_row = (n_soc + kLanes - 1) / kLanes;
    n_blocks = per_row * n_t;
    const dp_state_grid shared = g.to_shared();
    sinter.resize(static_cast<std::size_t>(n_blocks) * SHEV_N_STATE_INTERMEDIATE * kLanes);
    for (int b = 0; b < n_blocks; ++b)
      for (int l = 0; l < kLanes; ++l) {
        const int i = std::min((b % per_row) * kLanes + l, n_soc - 1);
        dp_real x[2] = {dp_state_value(&shared, 0, i), plane ? dp_state_value(&shared, 1, b / per_row) : 0.0};
        soc.push_back(x[0]);
        temperature.push_back(x[1]);
        dp_real s[SHEV_N_STATE_INTERMEDIATE];
        ShevFunctions::prepare_state(p.params.data(), x, s);
        for (int k = 0; k < SHEV_N_STATE_INTERMEDIATE; ++k)
          sinter[(static_cast<std::size_t>(b) * SHEV_N_STATE_INTERMEDIATE + k) * kLanes + l] = s[k];
      }
    controls.prepare(p.params.data(), p.exo_at(busy_stage(p)));
  }
};

// The next state of every pair, kept as a sum so that none is dropped; one
// build per instruction set, as the stage's loops (line::blocks_for_isa),
// each with its own parallel loop (GCC outlines a parallel region with the
// target of the function it is written in).
template <bool kPlane>
__attribute__((always_inline)) inline dp_real block_next_states(const dp::Problem& p, const LaneInputs& in, int b) {
  const dp_real* sinter = &in.sinter[static_cast<std::size_t>(b) * SHEV_N_STATE_INTERMEDIATE * kLanes];
  const dp_real* soc = &in.soc[static_cast<std::size_t>(b) * kLanes];
  const dp_real* temperature = &in.temperature[static_cast<std::size_t>(b) * kLanes];
  dp_real sum[kLanes] = {};
  for (int c = 0; c < in.controls.size(); ++c) {
    const dp_real* inter = in.controls.inter(c);
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      dp_real t_next = 0;
      const dp_real s_next = kPlane ? ShevFunctions::plane_next(p.params.data(), inter, sinter + l, kLanes, soc[l],
                                                                temperature[l], &t_next)
                                    : ShevFunctions::line_next(p.params.data(), inter, sinter + l, kLanes, soc[l]);
      sum[l] += s_next + t_next;
    }
  }
  dp_real total = 0;
  for (int l = 0; l < kLanes; ++l) total += sum[l];
  return total;
}
template <bool kPlane>
dp_real next_states_baseline(const dp::Problem& p, const LaneInputs& in) {
  dp_real total = 0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int b = 0; b < in.n_blocks; ++b) total += block_next_states<kPlane>(p, in, b);
  return total;
}
#ifdef HEVDP_LINE_WIDE_BUILDS
template <bool kPlane>
__attribute__((target("avx2"))) dp_real next_states_avx2(const dp::Problem& p, const LaneInputs& in) {
  dp_real total = 0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int b = 0; b < in.n_blocks; ++b) total += block_next_states<kPlane>(p, in, b);
  return total;
}
template <bool kPlane>
__attribute__((target("avx512f,prefer-vector-width=512"))) dp_real next_states_avx512(const dp::Problem& p,
                                                                                        const LaneInputs& in) {
  dp_real total = 0;
#pragma omp parallel for reduction(+ : total) schedule(static)
  for (int b = 0; b < in.n_blocks; ++b) total += block_next_states<kPlane>(p, in, b);
  return total;
}
#endif

template <bool kPlane>
dp_real next_states(dp::line::Isa isa, const dp::Problem& p, const LaneInputs& in) {
  switch (isa) {
#ifdef HEVDP_LINE_WIDE_BUILDS
    case dp::line::Isa::kAvx512: return next_states_avx512<kPlane>(p, in);
    case dp::line::Isa::kAvx2: return next_states_avx2<kPlane>(p, in);
#endif
    default: return next_states_baseline<kPlane>(p, in);
  }
}

void set_rate(benchmark::State& state, const dp::Problem& p) {
  state.counters["pairs/s"] =
      benchmark::Counter(static_cast<double>(p.states.n_states() * p.controls.n_controls()),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

void run_stage(benchmark::State& state, const dp::Problem& p, dp::line::Isa isa) {
  dp::StructureAwareStage<ShevFunctions> stage(p, isa);
  const std::size_t n = static_cast<std::size_t>(p.states.n_states());
  std::vector<dp_real> next(p.terminal_cost), violation_next(p.terminal_violation), out(n), violation(n);
  std::vector<uint32_t> policy(n);
  const int k = busy_stage(p);
  for (auto _ : state) {
    stage.run(k, {next.data(), violation_next.data(), out.data(), violation.data(), policy.data()});
    benchmark::DoNotOptimize(out.data());
  }
  set_rate(state, p);
}

template <bool kPlane>
void run_next_states(benchmark::State& state, const dp::Problem& p, dp::line::Isa isa) {
  const LaneInputs in(p);
  for (auto _ : state) benchmark::DoNotOptimize(next_states<kPlane>(isa, p, in));
  set_rate(state, p);
}

}  // namespace

int main(int argc, char** argv) {
  static dp::Problem problems[2];
  shev::ShevOptions o;
  problems[0] = shev::build_shev_problem(shev::builtin_shev_data(), o);
  o.experiment = shev::Experiment::two_state;
  problems[1] = shev::build_shev_problem(shev::builtin_shev_data(), o);
  for (int plane : {0, 1}) {
    const dp::Problem* p = &problems[plane];
    const char* name = plane ? "two-state" : "base";
    for (auto [isa, label] : {std::pair{dp::line::Isa::kBaseline, "sse2"}, std::pair{dp::line::Isa::kAvx2, "avx2"},
                              std::pair{dp::line::Isa::kAvx512, "avx512"}}) {
      if (!dp::line::supported(isa)) continue;
      benchmark::RegisterBenchmark(fmt::format("shev/{}/stage-{}", name, label).c_str(),
                                   [p, isa](benchmark::State& s) { run_stage(s, *p, isa); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
      benchmark::RegisterBenchmark(fmt::format("shev/{}/next-states-only-{}", name, label).c_str(),
                                   [p, isa, plane](benchmark::State& s) {
                                     if (plane)
                                       run_next_states<true>(s, *p, isa);
                                     else
                                       run_next_states<false>(s, *p, isa);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  return hevdp::bench::run_registered(argc, argv);
}
