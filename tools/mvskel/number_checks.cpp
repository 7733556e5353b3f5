// Numeric option checks (number_checks.hpp).
#include "number_checks.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::cli {
namespace {

// The parsed value, or nothing when `text` is not a finite number (CLI11 then reports the type).
bool parse_finite(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size() && std::isfinite(value);
  } catch (const std::exception&) {
    return false;
  }
}

// A finite number above 0 (strict) or at least 0, and at most `max`.
CLI::Validator bound(bool strict, double max, std::string why, const char* description) {
  return CLI::Validator(
      [strict, max, why](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_finite(text, v)) return "expected a finite number, got '" + text + "'";
        if (!(strict ? v > 0.0 : v >= 0.0)) return std::string(strict ? "must be > 0" : "must be >= 0") + ", got " + text;
        if (v > max) return fmt::format("must be <= {:g} ({}), got {}", max, why, text);
        return {};
      },
      description);
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

}  // namespace

CLI::Validator positive_number() { return bound(true, kUnbounded, "", "POSITIVE"); }
CLI::Validator non_negative_number() { return bound(false, kUnbounded, "", "NONNEGATIVE"); }
CLI::Validator positive_at_most(double max, const char* why) { return bound(true, max, why, "POSITIVE"); }
CLI::Validator non_negative_at_most(double max, const char* why) { return bound(false, max, why, "NONNEGATIVE"); }

CLI::Validator scene_duration() {
  return positive_at_most(sim::scene::kMaxSceneDuration_s, "a scene's duration_s limit, docs/scene-format.md");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        return parse_finite(text, v) ? std::string() : "expected a finite number, got '" + text + "'";
      },
      "NUMBER");
}

}  // namespace mvskel::cli
