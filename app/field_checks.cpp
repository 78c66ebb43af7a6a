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

void check_backend_choice(const dp::BackendChoice& choice) {
  const int local = choice.opencl.local_size;
  if (local != dp::OpenClOptions::kAuto && local < 0)
    throw InputError(about_field("work_group_size"), fmt::format("{{work_group_size}} {}: not a size (0: the runtime's choice)", local));
  const int lanes = choice.opencl.lanes;
  if (lanes != dp::OpenClOptions::kAuto && lanes != 1 && lanes != 8)
    throw InputError(about_field("work_item_lanes"), fmt::format("{{work_item_lanes}} {}: expected 1 or 8", lanes));
}

}  // namespace hevdp::app
