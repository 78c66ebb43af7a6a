// FNV-1a, 64 bits: the one hash of the program, for names and checks that need
// no cryptographic strength (the OpenCL program cache's entries, a vehicle's
// fingerprint in rules.json). `h` continues a hash over several pieces.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hevdp::dp {

constexpr std::uint64_t kFnv1aOffsetBasis = 1469598103934665603ull;

inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnv1aOffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace hevdp::dp
