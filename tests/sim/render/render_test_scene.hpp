#pragma once
// A small scene that the renderer tests draw from several renderers: a Kinect v2 in a corner of
// a furnished room, people as boxes, the text of an error (and sim/image_bytes.hpp's byte-for-byte comparison).
#include <functional>
#include <string>

#include <opencv2/core.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/scene/scene.hpp"
#include "sim/image_bytes.hpp"
#include "test_meshes.hpp"

namespace mvskel::sim::render::test {

using sim::test::same_bytes;

inline core::RigCamera corner_camera() {
  core::RigCamera cam;
  cam.name = "kinect_a";
  cam.calib = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  cam.T_world_colour = core::look_at({2.6, 2.6, 2.2}, {-0.3, -0.3, 0.0});
  return cam;
}

inline scene::Room furnished_room() {
  scene::Room room;
  room.furniture.push_back({{-1.5, 1.0}, {0.8, 0.5, 0.75}, 20.0, {120, 100, 80}});
  return room;
}

inline TriangleMesh person_box(const Eigen::Vector3d& centre, Rgb8 colour, core::BodyPart part) {
  TriangleMesh mesh;
  TestBox box;
  box.centre_m = centre;
  box.half_m = {0.2, 0.15, 0.85};
  box.colour = colour;
  box.part = part;
  add_box(mesh, box);
  return mesh;
}

// What f() throws as an InputError, or "no InputError".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace mvskel::sim::render::test
