#include "render/gl_projection.hpp"

namespace mvskel::sim::render {

Eigen::Matrix4f clip_from_camera(const core::PinholeCamera& c, double near_m, double far_m) {
  const double w = c.width_px, h = c.height_px;
  // x_ndc = 2 (u + 0.5) / w - 1 with u = fx X / Z + cx, i.e. x_clip = (2 fx / w) X + ((2 cx + 1) / w - 1) Z
  // and w_clip = Z; the same for y with fy, cy, h.
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 * c.fx_px / w;
  m(0, 2) = (2 * c.cx_px + 1) / w - 1;
  m(1, 1) = 2 * c.fy_px / h;
  m(1, 2) = (2 * c.cy_px + 1) / h - 1;
  m(2, 2) = (far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2 * far_m * near_m / (far_m - near_m);
  m(3, 2) = 1;
  return m.cast<float>();
}

Eigen::Matrix4f camera_from_world(const core::Isometry3& T_world_camera) {
  return T_world_camera.inverse().matrix().cast<float>();
}

}  // namespace mvskel::sim::render
