// The calling thread's share of n items in an OpenMP parallel region: a
// contiguous range, in thread order, of nearly equal size. The cpu stages
// split their blocks so (blocks are independent, so the thread count changes
// no bit).
#pragma once

#include <omp.h>

namespace hevdp::dp {

struct ThreadShare {
  int begin;
  int end;
};

inline ThreadShare thread_share(int n) {
  const long long n_threads = omp_get_num_threads();
  const long long t = omp_get_thread_num();
  return {static_cast<int>(n * t / n_threads), static_cast<int>(n * (t + 1) / n_threads)};
}

}  // namespace hevdp::dp
