#include "fitted_calibration.hpp"

#include <stdexcept>
#include <string>

namespace mvskel::tracker {

std::string_view calibration_for_backend(std::string_view backend, std::string_view simulated_preset) {
  const auto compiled = [](std::string_view name) -> std::string_view {
    for (const auto& [n, text] : fitted_calibration_texts())
      if (n == name) return n;
    return {};
  };
  if (backend == "simulated") {
    if (simulated_preset.empty()) return "simulated";
    const std::string per_preset = "simulated_" + std::string(simulated_preset);
    const std::string_view name = compiled(per_preset);
    return name.empty() ? std::string_view("simulated") : name;
  }
  if (backend.starts_with("simulated_")) {
    const std::string_view name = compiled(backend);
    return name.empty() ? std::string_view("simulated") : name;
  }
  return "movenet";
}

std::string_view fitted_calibration_text(std::string_view backend) {
  const std::string_view name = calibration_for_backend(backend);
  for (const auto& [b, text] : fitted_calibration_texts())
    if (b == name) return text;
  throw std::logic_error("no compiled-in calibration for backend '" + std::string(name) + "'");
}

}  // namespace mvskel::tracker
