#include "export/dp_export_layout.hpp"

#include <algorithm>

namespace hevdp::hdf5_export::dp_export {

std::vector<unsigned long long> array_shape(const dp::StateGrid& states, long long rows) {
  std::vector<unsigned long long> shape{static_cast<unsigned long long>(rows)};
  for (const dp::StateDim& d : states.dims()) shape.push_back(static_cast<unsigned long long>(d.size));
  return shape;
}

std::vector<unsigned long long> chunk_shape(const std::vector<unsigned long long>& shape, std::size_t element_bytes) {
  std::vector<unsigned long long> chunk(shape);
  const unsigned long long target = std::max<unsigned long long>(1, kChunkBytes / element_bytes);  // elements
  auto elements = [&chunk] {
    unsigned long long n = 1;
    for (std::size_t d = 1; d < chunk.size(); ++d) n *= chunk[d];
    return n;
  };
  // Cut the leading state dimensions until one stage's part fits.
  for (std::size_t d = 1; d < chunk.size() && elements() > target; ++d) {
    const unsigned long long rest = elements() / chunk[d];
    chunk[d] = std::max<unsigned long long>(1, target / std::max<unsigned long long>(1, rest));
  }
  chunk[0] = std::clamp<unsigned long long>(target / std::max<unsigned long long>(1, elements()), 1,
                                            std::max<unsigned long long>(1, shape[0]));
  for (auto& c : chunk) c = std::max<unsigned long long>(1, c);
  return chunk;
}

}  // namespace hevdp::hdf5_export::dp_export
