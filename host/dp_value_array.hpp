// Storage of a solution's value functions: (n_stages + 1) x n_states values
// each, 100 MB per function on the paper workload. A std::vector<dp_real>
// would zero them on resize, a serial pass over all of it before the
// backward pass (with the page faults it takes, 16 % of a whole paper solve
// on two cores). Every value is written by the backward pass (or is the
// terminal row) before anything reads it, so this allocator leaves new
// values uninitialized: the pages fault in where the backward pass first
// writes them, on the threads that write them. (Transparent huge pages,
// asked for with madvise, made it slower on the development machine: the
// kernel then spent 30 % of a solve clearing them.)
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include "dp_common.h"

namespace hevdp::dp {

template <class T>
struct ValueAllocator {
  using value_type = T;

  ValueAllocator() = default;
  template <class U>
  ValueAllocator(const ValueAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p); }
  // resize() without arguments default-initializes: no zeroing.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }

  template <class U>
  bool operator==(const ValueAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const ValueAllocator<U>&) const noexcept {
    return false;
  }
};

// One value function of every stage; resize() leaves new values unset.
using ValueArray = std::vector<dp_real, ValueAllocator<dp_real>>;

// Whether n values (n > 0) are all one value, not NaN, and which: a stage
// whose next violation is one value blends none (dp_line_value_uniform).
inline bool one_value(const dp_real* values, long long n, dp_real* value) {
  for (long long i = 1; i < n; ++i)
    if (!(values[i] == values[0])) return false;
  *value = values[0];
  return n > 0 && values[0] == values[0];
}

}  // namespace hevdp::dp
