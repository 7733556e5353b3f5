#include "fusion/measurement.hpp"

#include <cmath>

namespace mvskel::tracker::fusion {

Eigen::Matrix3d joint_noise_world(const JointNoise& noise, const core::Isometry3& T, const Eigen::Vector3d& p) {
  const double z = std::max(p.z(), 0.0);
  const double lat = noise.lateral_m(z);
  const double dep = noise.depth_m(z);
  // Ray-aligned covariance lat^2 I + (dep^2 - lat^2) d d^T, d the unit ray to the point, in the
  // camera frame; then R_world = R_wc C R_wc^T.
  const double norm = p.norm();
  const Eigen::Vector3d d = norm > 1e-9 ? Eigen::Vector3d(p / norm) : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d C = lat * lat * Eigen::Matrix3d::Identity() + (dep * dep - lat * lat) * d * d.transpose();
  const Eigen::Matrix3d Rwc = T.linear();
  return Rwc * C * Rwc.transpose();
}

void to_world(const core::DetectedSkeleton& s, const core::RigCamera& camera, const MeasurementNoise& noise,
              double centroid_sigma_m, WorldSkeleton& out) {
  const core::Isometry3& T = camera.T_world_colour;
  out.T_world_camera = &T;
  out.T_camera_world = T.inverse();
  out.confidence = s.confidence;
  out.valid_joints = 0;
  out.bearings_only = 0;
  for (int i = 0; i < core::kNumJoints; ++i) {
    const core::DetectedJoint& j = s.joints[i];
    WorldJoint& w = out.joints[i];
    w.has_bearing = false;
    w.valid = j.valid && j.p_camera_m.allFinite() && j.p_camera_m.z() > 0.0;
    if (!w.valid) continue;
    const JointNoise& n = noise.joint[i];
    w.p_world_m = T * j.p_camera_m;
    w.R_world_m2 = joint_noise_world(n, T, j.p_camera_m);
    w.has_bearing = true;
    w.bearing = j.p_camera_m.head<2>() / j.p_camera_m.z();
    w.range_m = j.p_camera_m.norm();
    w.sigma_range_m = n.depth_m(j.p_camera_m.z());
    ++out.valid_joints;
  }
  // Bearings alone: confident keypoints the lifter could not place (no depth in the window, or
  // one far from the rest of the skeleton).
  if (noise.kind == MeasurementKind::Bearing && out.valid_joints > 0) {
    for (int i = 0; i < core::kNumJoints; ++i) {
      const core::DetectedJoint& j = s.joints[i];
      WorldJoint& w = out.joints[i];
      if (w.valid || !(j.confidence >= noise.bearing_min_confidence) || !j.uv_px.allFinite()) continue;
      const Eigen::Vector3d ray = core::unproject(camera.calib.colour, j.uv_px, 1.0);
      if (!ray.allFinite()) continue;
      w.has_bearing = true;
      w.bearing = ray.head<2>();
      ++out.bearings_only;
    }
  }

  out.has_centroid = false;
  const Eigen::Matrix2d extra = centroid_sigma_m * centroid_sigma_m * Eigen::Matrix2d::Identity();
  const WorldJoint& chest = out.joints[core::index(core::Joint::Chest)];
  if (chest.valid) {
    out.has_centroid = true;
    out.centroid_xy_m = chest.p_world_m.head<2>();
    out.centroid_R_m2 = chest.R_world_m2.topLeftCorner<2, 2>() + extra;
    return;
  }
  // Weighted mean: covariance sum w_i^2 R_i for independent joint errors.
  double wsum = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
  for (const auto& [joint, w] : kCentroidNeighbours) {
    const WorldJoint& j = out.joints[core::index(joint)];
    if (!j.valid) continue;
    wsum += w;
    c += w * j.p_world_m.head<2>();
    R += w * w * j.R_world_m2.topLeftCorner<2, 2>();
  }
  if (wsum == 0.0) {
    for (const WorldJoint& j : out.joints) {
      if (!j.valid) continue;
      wsum += 1.0;
      c += j.p_world_m.head<2>();
      R += j.R_world_m2.topLeftCorner<2, 2>();
    }
  }
  if (wsum == 0.0) return;
  out.has_centroid = true;
  out.centroid_xy_m = c / wsum;
  out.centroid_R_m2 = R / (wsum * wsum) + extra;
}

}  // namespace mvskel::tracker::fusion
