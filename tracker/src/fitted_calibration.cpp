#include "fitted_calibration.hpp"

#include <stdexcept>
#include <string>

namespace mvskel::tracker {

std::string_view calibration_for_backend(std::string_view backend, std::string_view simulated_preset) {
  if (backend != "simulated" && !backend.starts_with("simulated_")) return "movenet";
  // The simulated backend's preset's own calibration, or a calibration name as given.
  const std::string name = backend == "simulated" && !simulated_preset.empty()
                               ? "simulated_" + std::string(simulated_preset)
                               : std::string(backend);
  for (const auto& [n, text] : fitted_calibration_texts())
    if (n == name) return n;
  return "simulated";  // openpose_like, or a preset without a fit of its own
}

std::string_view fitted_calibration_text(std::string_view backend) {
  const std::string_view name = calibration_for_backend(backend);
  for (const auto& [b, text] : fitted_calibration_texts())
    if (b == name) return text;
  throw std::logic_error("no compiled-in calibration for backend '" + std::string(name) + "'");
}

}  // namespace mvskel::tracker
