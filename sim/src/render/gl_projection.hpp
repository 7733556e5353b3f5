#pragma once
// The GL side of a view: the matrices and vectors the shaders take as uniforms, in GLM's types
// (column-major, what glUniformMatrix4fv reads). They are computed in double and rounded to float
// once; the geometry they come from (poses, intrinsics) stays Eigen, as everywhere else.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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
glm::mat4 clip_from_camera(const core::PinholeCamera& camera, double near_m, double far_m);

// The world -> camera matrix, T_world_camera.inverse(), computed in double and rounded once.
glm::mat4 camera_from_world(const core::Isometry3& T_world_camera);

// A direction or point as the shaders' vec3, rounded once.
glm::vec3 to_glm(const Eigen::Vector3d& v);

}  // namespace mvskel::sim::render
