#include "host/dp_policy_store.hpp"

#include <cstring>

namespace hevdp::dp {

int PolicyStore::bytes_per_entry(long long n_controls) {
  if (n_controls <= 0x100) return 1;
  if (n_controls <= 0x10000) return 2;
  return 4;
}

PolicyStore::PolicyStore(int n_stages, long long n_states, long long n_controls)
    : n_states_(n_states), width_(bytes_per_entry(n_controls)),
      bytes_(static_cast<std::size_t>(n_stages) * n_states * width_) {}

// Little-endian truncation of each index to width_ bytes (indices fit by construction).
void PolicyStore::set_stage(int stage, const uint32_t* controls) {
  uint8_t* row = bytes_.data() + static_cast<std::size_t>(stage) * n_states_ * width_;
  for (long long s = 0; s < n_states_; ++s) {
    uint32_t c = controls[s];
    for (int b = 0; b < width_; ++b) row[s * width_ + b] = static_cast<uint8_t>(c >> (8 * b));
  }
}

uint32_t PolicyStore::get(int stage, long long state) const {
  const uint8_t* e = bytes_.data() + (static_cast<std::size_t>(stage) * n_states_ + state) * width_;
  uint32_t c = 0;
  for (int b = 0; b < width_; ++b) c |= static_cast<uint32_t>(e[b]) << (8 * b);
  return c;
}

}  // namespace hevdp::dp
