#include "fitted_calibration.hpp"

#include <stdexcept>
#include <string>

namespace mvskel::tracker {

std::string_view calibration_for_backend(std::string_view backend, std::string_view variant) {
  const auto known = [](std::string_view name) -> std::string_view {
    for (const auto& [n, text] : fitted_calibration_texts())
      if (n == name) return n;
    return {};
  };
  if (backend == "cnn" || backend == "movenet" || backend == "posenet" || backend == "openpose")
    // One image per inference gives MoveNet's full-frame error (Tiles2x1's halves are nearly as
    // coarse); PersonCrops, the default, about half of it (docs/cnn-backend.md).
    return variant == "full_frame" || variant == "tiles_2x1" ? "movenet_full_frame" : "movenet";
  if (backend == "simulated") {
    const std::string_view own = variant.empty() ? std::string_view() : known("simulated_" + std::string(variant));
    return own.empty() ? "simulated" : own;  // openpose_like, or a preset without a fit of its own
  }
  const std::string_view as_named = known(backend);  // a calibration name maps to itself
  return as_named.empty() ? "simulated" : as_named;
}

std::string_view fitted_calibration_text(std::string_view backend) {
  const std::string_view name = calibration_for_backend(backend);
  for (const auto& [b, text] : fitted_calibration_texts())
    if (b == name) return text;
  throw std::logic_error("no compiled-in calibration for backend '" + std::string(name) + "'");
}

}  // namespace mvskel::tracker
