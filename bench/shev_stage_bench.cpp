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
#include "fallback/thread_share.hpp"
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

// The next states of block b's pairs, added into *w (so that none is
// dropped); run per instruction set by the stages' own dispatcher,
// line::blocks_for_isa, like the stages' blocks.
template <bool kPlane>
struct NextStateBlocks {
  struct Inputs {
    const dp::Problem* problem;
    const LaneInputs* lanes;
  };
  __attribute__((always_inline)) static void run(const Inputs& s, int b, dp_real* const& total) {
    const dp_real* params = s.problem->params.data();
    const LaneInputs& in = *s.lanes;
    const dp_real* sinter = &in.sinter[static_cast<std::size_t>(b) * SHEV_N_STATE_INTERMEDIATE * kLanes];
    const dp_real* soc = &in.soc[static_cast<std::size_t>(b) * kLanes];
    const dp_real* temperature = &in.temperature[static_cast<std::size_t>(b) * kLanes];
    dp_real sum[kLanes] = {};
    for (int c = 0; c < in.controls.size(); ++c) {
      const dp_real* inter = in.controls.inter(c);
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        dp_real t_next = 0;
        const dp_real s_next =
            kPlane ? ShevFunctions::plane_next(params, inter, sinter + l, kLanes, soc[l], temperature[l], &t_next)
                   : ShevFunctions::line_next(params, inter, sinter + l, kLanes, soc[l]);
        sum[l] += s_next + t_next;
      }
    }
    for (int l = 0; l < kLanes; ++l) *total += sum[l];
  }
};

// Every block, shared between the threads as the stages share theirs.
template <bool kPlane>
dp_real next_states(dp::line::Isa isa, const dp::Problem& p, const LaneInputs& in) {
  const typename NextStateBlocks<kPlane>::Inputs inputs{&p, &in};
  dp_real total = 0;
#pragma omp parallel reduction(+ : total)
  {
    const dp::ThreadShare share = dp::thread_share(in.n_blocks);
    dp_real thread_total = 0;
    dp_real* const sum = &thread_total;
    dp::line::blocks_for_isa<NextStateBlocks<kPlane>>(isa, inputs, share.begin, share.end, sum);
    total += thread_total;
  }
  return total;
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
