// The bearing model (joint_filter.measurement: bearing, the default; docs/fusion.md section 4): the
// 2D keypoint is a projective measurement of the joint, the lifted depth a second one applied only
// when it agrees with the track. A depth on the wall behind a wrist is refused and counted while
// its bearing still updates the filter; bearings from several cameras triangulate the joint.
#include <gtest/gtest.h>

#include "mvskel/core/camera.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

using test::synthetic::Walker;

constexpr int kWrist = static_cast<int>(core::Joint::RWrist);

Walker standing() { return test::synthetic::standing_person(); }

// The standing person for 3 s; from `from_s` on, camera 0's right-wrist depth is 1 m too far along
// the viewing ray (the window hit the wall behind), for `frames` of its frames.
std::vector<core::Detection> with_far_wrist(const core::CameraRig& rig, double from_s, int frames) {
  return test::synthetic::standing_with_far_joint(rig, core::Joint::RWrist, from_s, frames, 0.005);
}

// The standing person for `duration_s`; from t = 1 s on, camera 0's right-wrist depth is 0.5 m
// nearer along the viewing ray than the wrist (what a filter that slid away along the ray sees).
// With `only_camera_0`, the other cameras never see the wrist (no keypoint at all).
std::vector<core::Detection> with_near_wrist(const core::CameraRig& rig, double duration_s, bool only_camera_0) {
  test::synthetic::Options o;
  o.duration_s = duration_s;
  o.noise_sigma_m = 0.005;
  auto detections = test::synthetic::generate(rig, {standing()}, o);
  for (core::Detection& d : detections) {
    core::DetectedJoint& j = d.skeletons.at(0).joints[kWrist];
    if (d.camera_index == 0 && d.stamp_s >= 1.0 && j.valid) j.p_camera_m -= 0.5 * j.p_camera_m.normalized();
    if (d.camera_index != 0 && only_camera_0) j = core::DetectedJoint{};
  }
  return detections;
}

Eigen::Vector3d wrist_at(Fusion& fusion, const std::vector<core::Detection>& detections, double t) {
  for (const core::Detection& d : detections)
    if (d.stamp_s <= t + 1e-9) fusion.push(d);
  fusion.flush();
  const auto tracks = fusion.tracks_at(t);
  EXPECT_EQ(tracks.size(), 1u);
  if (tracks.empty() || !tracks[0].joints[kWrist].present) return Eigen::Vector3d::Constant(1e9);
  return tracks[0].joints[kWrist].p_world_m;
}

TEST(BearingModel, IsTheDefault) {
  EXPECT_EQ(FusionSettings{}.joint_filter.noise.kind, MeasurementKind::Bearing);
}

TEST(BearingModel, RefusesADepthBehindTheLimbAndKeepsItsBearing) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Fusion fusion(rig, FusionSettings{});
  const Eigen::Vector3d wrist = wrist_at(fusion, with_far_wrist(rig, 2.0, 3), 2.1);
  EXPECT_EQ(fusion.stats().depths_rejected, 3u);
  EXPECT_EQ(fusion.stats().joints_gated_out, 0u) << "the bearing of a far depth is still the limb's";
  EXPECT_GT(fusion.stats().depths_applied, 100u);
  EXPECT_LT((wrist - standing().joint_world(core::Joint::RWrist, 2.1)).norm(), 0.02);
}

TEST(BearingModel, AppliesEveryDepthWhenItsCheckIsOffAndIsPulledByTheFarOne) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  FusionSettings s;
  s.joint_filter.noise.depth_gate_probability = 0.0;
  Fusion fusion(rig, s);
  const Eigen::Vector3d wrist = wrist_at(fusion, with_far_wrist(rig, 2.0, 3), 2.1);
  EXPECT_EQ(fusion.stats().depths_rejected, 0u);
  EXPECT_GT((wrist - standing().joint_world(core::Joint::RWrist, 2.1)).norm(), 0.02);
}

TEST(BearingModel, AJointWithoutDepthIsUpdatedByItsBearingAlone) {
  // Camera 0 never has a depth for the right wrist but sees it (confident keypoint): with two
  // cameras its bearing still counts, and the wrist stays on the truth.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  test::synthetic::Options o;
  o.duration_s = 2.0;
  o.noise_sigma_m = 0.005;
  auto detections = test::synthetic::generate(rig, {standing()}, o);
  for (core::Detection& d : detections)
    if (d.camera_index == 0) d.skeletons.at(0).joints[kWrist].valid = false;  // uv and confidence kept
  Fusion fusion(rig, FusionSettings{});
  const Eigen::Vector3d wrist = wrist_at(fusion, detections, 2.0);
  EXPECT_GT(fusion.stats().bearings_alone, 50u);
  EXPECT_LT((wrist - standing().joint_world(core::Joint::RWrist, 2.0)).norm(), 0.02);
}

TEST(BearingModel, APersistentDepthFromTheOnlyCameraIsTakenOnceTheCheckOpens) {
  // With one camera nothing contradicts the depth: refused at first, it is taken as the filter's
  // along-ray spread grows, so the track follows what its only camera reports.
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  Fusion fusion(rig, FusionSettings{});
  const Eigen::Vector3d wrist = wrist_at(fusion, with_far_wrist(rig, 1.0, 1000), 3.0);
  EXPECT_GT(fusion.stats().depths_rejected, 0u);
  EXPECT_EQ(fusion.stats().joints_reset_by_depth, 0u) << "with one camera a restart onto the wall would stay";
  const core::Isometry3 T = rig.cameras[0].T_world_colour;
  const Eigen::Vector3d p_cam = T.inverse() * standing().joint_world(core::Joint::RWrist, 3.0);
  EXPECT_LT((wrist - T * (p_cam + p_cam.normalized())).norm(), 0.05);
}

TEST(BearingModel, TheBoneLengthPriorWaitsForASecondCamera) {
  // With one camera the prior would be a refused limb end's only along-ray information (a wrong
  // elbow would carry the wrist along): it does not act, and the run is the one without it.
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  FusionSettings off;
  off.joint_filter.bone_length_sigma_m = 0.0;
  Fusion with_default(rig, FusionSettings{}), without(rig, off);
  const auto detections = with_far_wrist(rig, 1.0, 1000);
  EXPECT_EQ(wrist_at(with_default, detections, 3.0), wrist_at(without, detections, 3.0));
  EXPECT_EQ(with_default.stats().bone_length_updates, 0u);
  EXPECT_EQ(with_default.stats().depths_applied, without.stats().depths_applied);
}

TEST(BearingModel, AFilterThatEveryDepthContradictsRestartsAtTheLiftedPoint) {
  // Two cameras, the wrist seen by camera 0 alone; from t = 1 s on its depth is 0.5 m nearer
  // along the ray (what a filter that has slid away along the ray sees): the bearing agrees,
  // every depth is refused, and the fifth (outlier_reset_after) restarts the filter there.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  FusionSettings s;
  ASSERT_EQ(s.joint_filter.outlier_reset_after, 5);
  Fusion fusion(rig, s);
  const Eigen::Vector3d wrist = wrist_at(fusion, with_near_wrist(rig, 2.0, true), 1.3);
  EXPECT_EQ(fusion.stats().joints_reset_by_depth, 1u);
  EXPECT_EQ(fusion.stats().depths_rejected, 5u) << "the fifth refused depth restarts the filter";
  const core::Isometry3 T = rig.cameras[0].T_world_colour;
  const Eigen::Vector3d p_cam = T.inverse() * standing().joint_world(core::Joint::RWrist, 1.3);
  EXPECT_LT((wrist - T * (p_cam - 0.5 * p_cam.normalized())).norm(), 0.05);
}

TEST(BearingModel, AnotherCamerasAgreeingDepthsKeepAFilterFromRestarting) {
  // Camera 0's wrist depth is 0.5 m in front of the wrist from t = 1 s on (an occluding hand);
  // camera 1's depths, in between, agree with the filter, so no run of refusals reaches
  // outlier_reset_after and the wrist stays put.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Fusion fusion(rig, FusionSettings{});
  const Eigen::Vector3d wrist = wrist_at(fusion, with_near_wrist(rig, 3.0, false), 3.0);
  EXPECT_GT(fusion.stats().depths_rejected, 50u);
  EXPECT_EQ(fusion.stats().joints_reset_by_depth, 0u);
  EXPECT_LT((wrist - standing().joint_world(core::Joint::RWrist, 3.0)).norm(), 0.02);
}

TEST(JointUkfBearing, BearingsFromThreeCamerasTriangulateAStaticPoint) {
  const core::CameraRig rig = test::synthetic::ring_rig(3);
  const Eigen::Vector3d truth(0.2, -0.3, 1.1);
  JointUkf f;
  // Started 0.4 m off along camera 0's ray, with that spread along it.
  const core::Isometry3 T0 = rig.cameras[0].T_world_colour;
  const Eigen::Vector3d ray0 = (truth - T0.translation()).normalized();
  Eigen::Matrix3d P0 = 1e-4 * Eigen::Matrix3d::Identity() + 0.16 * ray0 * ray0.transpose();
  f.initialise(0.0, truth + 0.4 * ray0, P0, 1e-4);
  for (int k = 1; k <= 30; ++k) {
    const core::RigCamera& cam = rig.cameras[static_cast<std::size_t>(k % 3)];
    const core::Isometry3 T_cw = cam.T_world_colour.inverse();
    const Eigen::Vector3d q = T_cw * truth;
    f.predict(k / 90.0, 1e-3);
    const double d2 = f.update_bearing(T_cw, q.head<2>() / q.z(), 1e-3);
    EXPECT_TRUE(std::isfinite(d2));
  }
  EXPECT_LT((f.x().head<3>() - truth).norm(), 0.005);
}

TEST(JointUkfBearing, RangeUpdateTightensTheRayAndItsCheckDoesNotChangeTheState) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  const core::Isometry3 T_cw = rig.cameras[0].T_world_colour.inverse();
  const Eigen::Vector3d p(0.0, 0.0, 1.0);
  JointUkf f;
  f.initialise(0.0, p, 0.04 * Eigen::Matrix3d::Identity(), 1.0);
  const JointUkf::State x = f.x();
  const double r = (T_cw * p).norm();
  const double check = f.range_mahalanobis_sq(T_cw, r + 0.3, 0.02);
  EXPECT_EQ(f.x(), x);
  // The linearised value 0.09 / (0.04 + 0.0004); the unscented transform of the range |p| over a
  // 0.2 m spread at 1 m carries its curvature too, a few per cent.
  EXPECT_NEAR(check, 0.09 / (0.04 + 0.0004), 0.2);
  const double d2 = f.update_range(T_cw, r + 0.3, 0.02);
  EXPECT_NEAR(d2, check, 1e-12);
  const Eigen::Vector3d ray = (p - rig.cameras[0].T_world_colour.translation()).normalized();
  EXPECT_NEAR((f.x().head<3>() - p).dot(ray), 0.3 * 0.04 / 0.0404, 0.02);
  EXPECT_LT(ray.dot(f.P().topLeftCorner<3, 3>() * ray), 0.001);
  // Gated: a range past the bound leaves the state alone.
  const JointUkf::State y = f.x();
  EXPECT_GT(f.update_range(T_cw, r + 2.0, 0.02, 10.0), 10.0);
  EXPECT_EQ(f.x(), y);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
