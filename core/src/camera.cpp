#include "mvskel/core/camera.hpp"

#include <Eigen/LU>

namespace mvskel::core {

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  return k;
}

bool PinholeCamera::contains(const Eigen::Vector2d& uv) const {
  return uv.x() >= 0 && uv.y() >= 0 && uv.x() < width_px && uv.y() < height_px;
}

Eigen::Vector2d distort_normalized(const BrownDistortion& d, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}

namespace {
// Jacobian of distort_normalized with respect to (x, y).
Eigen::Matrix2d distortion_jacobian(const BrownDistortion& d, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  const double dradial_dr2 = d.k1 + r2 * (2 * d.k2 + 3 * d.k3 * r2);
  Eigen::Matrix2d J;
  J(0, 0) = radial + x * dradial_dr2 * 2 * x + 2 * d.p1 * y + d.p2 * 6 * x;
  J(0, 1) = x * dradial_dr2 * 2 * y + 2 * d.p1 * x + d.p2 * 2 * y;
  J(1, 0) = y * dradial_dr2 * 2 * x + d.p1 * 2 * x + 2 * d.p2 * y;
  J(1, 1) = radial + y * dradial_dr2 * 2 * y + d.p1 * 6 * y + 2 * d.p2 * x;
  return J;
}
}  // namespace

Eigen::Vector2d undistort_normalized(const BrownDistortion& d, const Eigen::Vector2d& xy_distorted) {
  if (d.is_zero()) return xy_distorted;
  // Newton's method from the distorted point; OpenCV's fixed-point iteration stops at ~1e-4 px on
  // strong lenses, Newton reaches machine precision in a handful of steps.
  Eigen::Vector2d xy = xy_distorted;
  for (int it = 0; it < 20; ++it) {
    const Eigen::Vector2d residual = distort_normalized(d, xy) - xy_distorted;
    if (residual.squaredNorm() < 1e-28) break;
    xy -= distortion_jacobian(d, xy).lu().solve(residual);
  }
  return xy;
}

Eigen::Vector2d project(const PinholeCamera& cam, const Eigen::Vector3d& p) {
  const Eigen::Vector2d xy = distort_normalized(cam.distortion, p.head<2>() / p.z());
  return {cam.fx_px * xy.x() + cam.cx_px, cam.fy_px * xy.y() + cam.cy_px};
}

Eigen::Vector3d unproject(const PinholeCamera& cam, const Eigen::Vector2d& uv, double z_m) {
  const Eigen::Vector2d xy_d((uv.x() - cam.cx_px) / cam.fx_px, (uv.y() - cam.cy_px) / cam.fy_px);
  const Eigen::Vector2d xy = undistort_normalized(cam.distortion, xy_d);
  return {xy.x() * z_m, xy.y() * z_m, z_m};
}

Eigen::Vector2d undistort_pixel(const PinholeCamera& cam, const Eigen::Vector2d& uv) {
  const Eigen::Vector2d xy_d((uv.x() - cam.cx_px) / cam.fx_px, (uv.y() - cam.cy_px) / cam.fy_px);
  const Eigen::Vector2d xy = undistort_normalized(cam.distortion, xy_d);
  return {cam.fx_px * xy.x() + cam.cx_px, cam.fy_px * xy.y() + cam.cy_px};
}

Eigen::Vector2d distort_pixel(const PinholeCamera& cam, const Eigen::Vector2d& uv_ideal) {
  const Eigen::Vector2d xy((uv_ideal.x() - cam.cx_px) / cam.fx_px, (uv_ideal.y() - cam.cy_px) / cam.fy_px);
  const Eigen::Vector2d xy_d = distort_normalized(cam.distortion, xy);
  return {cam.fx_px * xy_d.x() + cam.cx_px, cam.fy_px * xy_d.y() + cam.cy_px};
}

}  // namespace mvskel::core
