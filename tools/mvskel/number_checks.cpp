// Numeric option checks (number_checks.hpp).
#include "number_checks.hpp"

#include <cmath>
#include <string>

namespace mvskel::cli {
namespace {

// The parsed value, or nothing when `text` is not a finite number (CLI11 then reports the type).
bool finite_number(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

CLI::Validator bound(bool strict, const char* description) {
  return CLI::Validator(
      [strict](std::string& text) -> std::string {
        double v = 0.0;
        if (!finite_number(text, v)) return "expected a finite number, got '" + text + "'";
        if (strict ? v > 0.0 : v >= 0.0) return {};
        return std::string(strict ? "must be > 0" : "must be >= 0") + ", got " + text;
      },
      description);
}

}  // namespace

CLI::Validator positive_number() { return bound(true, "POSITIVE"); }
CLI::Validator non_negative_number() { return bound(false, "NONNEGATIVE"); }

}  // namespace mvskel::cli
