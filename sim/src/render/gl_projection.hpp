#pragma once
// The GL matrices for a pinhole camera in OpenCV's convention.
#include <Eigen/Core>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/transform.hpp"

namespace mvskel::sim::render {

// Clip coordinates from camera coordinates (x right, y down, z forward) for an ideal pinhole with
// K = camera.K() (distortion ignored), drawing into a camera.width_px x camera.height_px target.
// OpenCV puts pixel (u, v)'s centre at integer coordinates while GL puts window pixel i's centre at
// i + 0.5, so u maps to window x = u + 0.5. Window y = v + 0.5 too: GL's window origin is the
// bottom-left, but glReadPixels also returns the bottom row first, so the image comes back in
// OpenCV row order without a flip. The mirror turns front faces clockwise (glFrontFace(GL_CW)).
// Depth: the standard perspective mapping of [near_m, far_m] onto [-1, 1]; metric z is not read
// from the depth buffer (see the plane output of the shaders), so its precision only orders hits.
Eigen::Matrix4f clip_from_camera(const core::PinholeCamera& camera, double near_m, double far_m);

// The world -> camera matrix, T_world_camera.inverse(), computed in double and rounded once.
Eigen::Matrix4f camera_from_world(const core::Isometry3& T_world_camera);

}  // namespace mvskel::sim::render
