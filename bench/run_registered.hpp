// The end of every benchmark program's main: the benchmarks it registered,
// run with the command line's Google Benchmark options.
#pragma once

#include <benchmark/benchmark.h>

namespace hevdp::bench {

inline int run_registered(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace hevdp::bench
