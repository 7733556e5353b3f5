// Detections to the world frame: the ray-aligned, depth-dependent measurement covariance and the
// skeleton centroid used for association.
#include <cmath>

#include <gtest/gtest.h>

#include "fusion/measurement.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

TEST(JointNoise, IsAlignedWithTheViewingRayAndGrowsWithDepth) {
  JointNoise n;
  n.sigma_lateral_m = 0.01;
  n.sigma_depth_m = 0.02;
  n.lateral_per_m = 0.005;
  n.depth_per_m2 = 0.003;
  const core::Isometry3 T = core::look_at({0, 0, 1}, {3, 1, 1});  // a camera looking along the world's (3, 1, 0)
  const Eigen::Vector3d p_camera(0.4, -0.2, 3.0);
  const Eigen::Matrix3d R = joint_noise_world(n, T, p_camera);
  const Eigen::Vector3d ray_world = T.linear() * p_camera.normalized();
  const double z = 3.0, lat = 0.01 + 0.005 * z, dep = 0.02 + 0.003 * z * z;
  EXPECT_NEAR(ray_world.dot(R * ray_world), dep * dep, 1e-15);
  const Eigen::Vector3d across = ray_world.cross(Eigen::Vector3d::UnitZ()).normalized();
  EXPECT_NEAR(across.dot(R * across), lat * lat, 1e-15);
  EXPECT_NEAR(across.dot(R * ray_world), 0.0, 1e-15);
  EXPECT_LT((R - R.transpose()).cwiseAbs().maxCoeff(), 1e-18);
}

core::DetectedSkeleton standing_at(const Eigen::Vector3d& base) {
  core::DetectedSkeleton s;
  s.confidence = 0.9f;
  for (int i = 0; i < core::kNumJoints; ++i) {
    s.joints[i].valid = true;
    s.joints[i].p_camera_m = base + test::synthetic::body_offset(static_cast<core::Joint>(i));  // identity camera pose
  }
  return s;
}

core::RigCamera identity_camera() {
  core::RigCamera cam;
  cam.calib = core::kinect_v2_preset();
  return cam;
}

TEST(Centroid, IsTheChestWhenValidElseTheWeightedNeighboursElseTheMeanOfValidJoints) {
  const MeasurementNoise n;
  const core::RigCamera cam = identity_camera();
  WorldSkeleton w;
  core::DetectedSkeleton s = standing_at({1.0, 2.0, 0.0});
  s.joints[core::index(core::Joint::Chest)].p_camera_m += Eigen::Vector3d(0.05, 0.0, 0.0);
  to_world(s, cam, n, 0.1, w);
  ASSERT_TRUE(w.has_centroid);
  EXPECT_LT((w.centroid_xy_m - Eigen::Vector2d(1.05, 2.0)).norm(), 1e-12);
  const JointNoise& chest = n.joint[core::index(core::Joint::Chest)];
  EXPECT_NEAR(w.centroid_R_m2(0, 0), std::pow(chest.lateral_m(w.joints[14].p_world_m.z()), 2) + 0.01, 1e-3);

  s.joints[core::index(core::Joint::Chest)].valid = false;
  s.joints[core::index(core::Joint::LHip)].valid = false;  // r_hip 0.4, shoulders 0.1 + 0.1, neck 0.1 remain
  to_world(s, cam, n, 0.1, w);
  const auto at = [&](core::Joint j) { return s.joints[core::index(j)].p_camera_m.head<2>(); };
  const Eigen::Vector2d want = (0.4 * at(core::Joint::RHip) + 0.1 * at(core::Joint::RShoulder) +
                                0.1 * at(core::Joint::LShoulder) + 0.1 * at(core::Joint::Neck)) /
                               0.7;
  EXPECT_LT((w.centroid_xy_m - want).norm(), 1e-12);
  EXPECT_EQ(w.valid_joints, 13);

  for (core::Joint j : {core::Joint::RHip, core::Joint::RShoulder, core::Joint::LShoulder, core::Joint::Neck})
    s.joints[core::index(j)].valid = false;
  to_world(s, cam, n, 0.1, w);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int k = 0;
  for (const auto& j : s.joints)
    if (j.valid) mean += j.p_camera_m.head<2>(), ++k;
  EXPECT_LT((w.centroid_xy_m - mean / k).norm(), 1e-12);

  for (auto& j : s.joints) j.valid = false;
  to_world(s, cam, n, 0.1, w);
  EXPECT_FALSE(w.has_centroid);
}

TEST(Bearing, IsTheLiftedPointsDirectionOrTheUndistortedKeypointWhenTheLifterCouldNotPlaceIt) {
  MeasurementNoise n;
  n.kind = MeasurementKind::Bearing;
  const core::RigCamera cam = identity_camera();
  core::DetectedSkeleton s = standing_at({0.3, -0.2, 3.0});
  // Left wrist: no depth, but a confident keypoint; right wrist: no depth and not confident.
  auto& lw = s.joints[core::index(core::Joint::LWrist)];
  lw.valid = false;
  lw.confidence = 0.8f;
  lw.uv_px = core::project(cam.calib.colour, Eigen::Vector3d(0.5, 0.1, 2.0));
  auto& rw = s.joints[core::index(core::Joint::RWrist)];
  rw.valid = false;
  rw.confidence = 0.3f;
  WorldSkeleton w;
  to_world(s, cam, n, 0.1, w);
  const WorldJoint& head = w.joints[core::index(core::Joint::Head)];
  const Eigen::Vector3d p = s.joints[core::index(core::Joint::Head)].p_camera_m;
  ASSERT_TRUE(head.has_bearing);
  EXPECT_LT((head.bearing - p.head<2>() / p.z()).norm(), 1e-12);
  EXPECT_NEAR(head.range_m, p.norm(), 1e-12);
  EXPECT_NEAR(head.sigma_range_m, n.joint[core::index(core::Joint::Head)].depth_m(p.z()), 1e-15);
  const WorldJoint& l = w.joints[core::index(core::Joint::LWrist)];
  EXPECT_TRUE(l.has_bearing);
  EXPECT_FALSE(l.valid);
  EXPECT_LT((l.bearing - Eigen::Vector2d(0.25, 0.05)).norm(), 1e-6);  // distortion undone
  EXPECT_FALSE(w.joints[core::index(core::Joint::RWrist)].has_bearing);
  EXPECT_EQ(w.bearings_only, 1);
  // The paper's model has no bearing alone.
  n.kind = MeasurementKind::Position;
  to_world(s, cam, n, 0.1, w);
  EXPECT_FALSE(w.joints[core::index(core::Joint::LWrist)].has_bearing);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
