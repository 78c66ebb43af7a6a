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

}  // namespace hevdp::cli
