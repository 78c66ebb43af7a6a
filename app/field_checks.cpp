#include "app/field_checks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "host/input_error.hpp"

namespace hevdp::app {

void check_number(double value, double lo, double hi, const std::string& field, const std::string& range) {
  if (!std::isfinite(value) || value < lo || value > hi)
    throw InputError(about_field(field), fmt::format("{{{}}}: '{}' is not a number {}", field, value, range));
}

void check_grid(const dp::UniformRange& range, const std::string& field) {
  try {
    dp::check_range(range, "{" + field + "}");
  } catch (const InputError& e) {
    throw InputError(about_field(field), e.text());
  }
}

void check_memory_limit(const std::optional<double>& mib) {
  if (mib) check_number(*mib, 1, 1099511627776.0, "memory_limit_mib", "from 1 to 2^40 MiB");
}

std::size_t memory_limit_bytes(const std::optional<double>& mib) {
  return mib ? static_cast<std::size_t>(*mib * 1048576.0) : 0;
}

void check_backend_choice(const dp::BackendChoice& choice) {
  const int local = choice.opencl.local_size;
  if (local != dp::OpenClOptions::kAuto && local < 0)
    throw InputError(about_field("work_group_size"), fmt::format("{{work_group_size}} {}: not a size (0: the runtime's choice)", local));
  const int lanes = choice.opencl.lanes;
  if (lanes != dp::OpenClOptions::kAuto && lanes != 1 && lanes != 8)
    throw InputError(about_field("work_item_lanes"), fmt::format("{{work_item_lanes}} {}: expected 1 or 8", lanes));
}

}  // namespace hevdp::app
