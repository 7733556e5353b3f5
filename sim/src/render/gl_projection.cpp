#include "render/gl_projection.hpp"

#include <glm/mat4x4.hpp>

namespace mvskel::sim::render {

glm::mat4 clip_from_camera(const core::PinholeCamera& c, double near_m, double far_m) {
  const double w = c.width_px, h = c.height_px;
  // x_ndc = 2 (u + 0.5) / w - 1 with u = fx X / Z + cx, i.e. x_clip = (2 fx / w) X + ((2 cx + 1) / w - 1) Z
  // and w_clip = Z; the same for y with fy, cy, h. GLM indexes m[column][row].
  glm::dmat4 m(0.0);
  m[0][0] = 2 * c.fx_px / w;
  m[2][0] = (2 * c.cx_px + 1) / w - 1;
  m[1][1] = 2 * c.fy_px / h;
  m[2][1] = (2 * c.cy_px + 1) / h - 1;
  m[2][2] = (far_m + near_m) / (far_m - near_m);
  m[3][2] = -2 * far_m * near_m / (far_m - near_m);
  m[2][3] = 1;
  return glm::mat4(m);
}

glm::mat4 camera_from_world(const core::Isometry3& T_world_camera) {
  const Eigen::Matrix4d T = T_world_camera.inverse().matrix();
  glm::dmat4 m(0.0);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m[col][row] = T(row, col);
  return glm::mat4(m);
}

glm::vec3 to_glm(const Eigen::Vector3d& v) { return glm::vec3(glm::dvec3(v.x(), v.y(), v.z())); }

}  // namespace mvskel::sim::render
