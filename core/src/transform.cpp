#include "mvskel/core/transform.hpp"

#include <cmath>

#include "mvskel/core/error.hpp"

namespace mvskel::core {

Isometry3 look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = target - position;
  if (forward.norm() < 1e-9) throw InputError("look_at: target equals the camera position");
  const Eigen::Vector3d z = forward.normalized();           // camera z: forward
  const Eigen::Vector3d x_raw = z.cross(up);                // camera x: right (z forward, y down)
  if (x_raw.norm() < 1e-9) throw InputError("look_at: 'up' is parallel to the viewing direction");
  const Eigen::Vector3d x = x_raw.normalized();
  const Eigen::Vector3d y = z.cross(x);                     // camera y: down
  Isometry3 T = Isometry3::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

Isometry3 isometry_from_matrix(const Eigen::Matrix4d& m, double tolerance) {
  // Checked first: a NaN compares false with every tolerance below and would pass them.
  if (!m.allFinite()) throw InputError("4x4 pose: holds a number that is not finite (nan or inf)");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > tolerance ||
      std::abs(R.determinant() - 1.0) > tolerance)
    throw InputError("4x4 pose: rotation part is not a proper rotation (R^T R != I or det != 1)");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance)
    throw InputError("4x4 pose: last row must be 0 0 0 1");
  Isometry3 T = Isometry3::Identity();
  T.linear() = R;
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

double rotation_angle_between(const Isometry3& a, const Isometry3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double translation_between(const Isometry3& a, const Isometry3& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace mvskel::core
