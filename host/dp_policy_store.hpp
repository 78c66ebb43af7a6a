// Optimal control per (stage, state) in the smallest unsigned type that holds
// every flat control index.
#pragma once

#include <cstdint>
#include <vector>

namespace hevdp::dp {

class PolicyStore {
 public:
  PolicyStore() = default;
  PolicyStore(int n_stages, long long n_states, long long n_controls);

  static int bytes_per_entry(long long n_controls);
  int bytes_per_entry() const { return width_; }
  std::size_t size_bytes() const { return bytes_.size(); }

  void set_stage(int stage, const uint32_t* controls);
  uint32_t get(int stage, long long state) const;
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  long long n_states_ = 0;
  int width_ = 1;
  std::vector<uint8_t> bytes_;
};

}  // namespace hevdp::dp
