#include "cli/option_checks.hpp"

#include <cmath>
#include <cstdlib>

namespace hevdp::cli {

CLI::Validator finite_within(double lo, double hi, const std::string& range) {
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || x < lo || x > hi)
          return "'" + text + "' is not a number " + range;
        return {};
      },
      "NUMBER " + range);
}

CLI::Validator device_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return {};
        return "'" + text + "' is not a device number (0, 1, ...: see `hevdp devices`)";
      },
      "N");
}

}  // namespace hevdp::cli
