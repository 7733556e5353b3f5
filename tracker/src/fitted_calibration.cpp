#include "fitted_calibration.hpp"

#include <stdexcept>
#include <string>

namespace mvskel::tracker {

std::string_view calibration_for_backend(std::string_view backend) {
  return backend == "simulated" ? "simulated" : "movenet";
}

std::string_view fitted_calibration_text(std::string_view backend) {
  const std::string_view name = calibration_for_backend(backend);
  for (const auto& [b, text] : fitted_calibration_texts())
    if (b == name) return text;
  throw std::logic_error("no compiled-in calibration for backend '" + std::string(name) + "'");
}

}  // namespace mvskel::tracker
