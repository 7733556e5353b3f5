#pragma once
// A rig camera's views from any renderer (Renderer, RendererProcess): the depth view at the depth
// camera's intrinsics and pose, the colour view at the colour camera's, and errors that name the
// camera first, whichever renderer drew it.
#include <span>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/rendered_view.hpp"
#include "mvskel/sim/render/renderer.hpp"

namespace mvskel::sim::render {

// Runs draw(); an InputError it throws comes out with "camera '<name>': " in front (its source
// mark kept).
template <class Draw>
void naming_camera(const std::string& name, Draw&& draw) {
  try {
    draw();
  } catch (const core::InputError& e) {
    const std::string message = "camera '" + name + "': " + e.message();
    throw e.where().file.empty() ? core::InputError(message) : core::InputError(e.where(), message);
  }
}

template <class AnyRenderer>
DepthView rig_depth_view(AnyRenderer& renderer, const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  DepthView out;
  naming_camera(camera.name, [&] { renderer.render_depth(camera.calib.depth, camera.T_world_depth(), people, out); });
  return out;
}

template <class AnyRenderer>
ColourView rig_colour_view(AnyRenderer& renderer, const core::RigCamera& camera, std::span<const PersonMeshRef> people) {
  ColourView out;
  naming_camera(camera.name, [&] { renderer.render_colour(camera.calib.colour, camera.T_world_colour, people, out); });
  return out;
}

}  // namespace mvskel::sim::render
