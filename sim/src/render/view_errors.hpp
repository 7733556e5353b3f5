#pragma once
// The renderer's errors for a rig camera name the camera first, whichever renderer drew it.
#include <string>

#include "mvskel/core/error.hpp"

namespace mvskel::sim::render {

// The same error with "camera '<name>': " in front (its source mark kept).
inline core::InputError with_camera_name(const core::InputError& e, const std::string& name) {
  const std::string message = "camera '" + name + "': " + e.message();
  return e.where().file.empty() ? core::InputError(message) : core::InputError(e.where(), message);
}

// Runs draw(); an InputError it throws comes out with the rig camera's name in front.
template <class Draw>
void naming_camera(const std::string& name, Draw&& draw) {
  try {
    draw();
  } catch (const core::InputError& e) {
    throw with_camera_name(e, name);
  }
}

}  // namespace mvskel::sim::render
