// Estimation of per-joint inward offsets from lifted joints and ground truth.
#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/detector/joint_offsets.hpp"
#include "raycast_scene.hpp"

namespace mvskel::tracker::detector {
namespace {

TEST(JointOffsets, RecoversTheAlongRayOffsetDespiteLateralNoiseAndRejectsOutliers) {
  core::Rng rng(21);
  std::vector<JointOffsetSample> samples;
  for (int i = 0; i < 20000; ++i) {
    const core::Joint j = static_cast<core::Joint>(rng.below(core::kNumJoints));
    const Eigen::Vector3d lifted(rng.uniform(-1.5, 1.5), rng.uniform(-1, 1), rng.uniform(1.0, 4.5));
    const Eigen::Vector3d ray = lifted.normalized();
    // A lateral error (perpendicular to the ray) must not bias the estimate.
    Eigen::Vector3d lateral = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 0.03;
    lateral -= lateral.dot(ray) * ray;
    const double d = 0.01 * (core::index(j) + 1) + rng.normal(0, 0.02);
    samples.push_back({j, lifted, lifted + d * ray + lateral});
  }
  for (int i = 0; i < 300; ++i)  // joints lifted onto the wall behind: far outliers
    samples.push_back({core::Joint::Head, {0, 0, 2}, {0, 0, 3.5}});
  const JointOffsetEstimate e = estimate_joint_offsets(samples, 0.3);
  for (int j = 0; j < core::kNumJoints; ++j) {
    ASSERT_GT(e.samples[j], 1000);
    EXPECT_NEAR(e.offset_m[j], 0.01 * (j + 1), 0.002) << core::joint_name(static_cast<core::Joint>(j));
    EXPECT_NEAR(e.std_m[j], 0.02, 0.002);
  }
  EXPECT_EQ(e.rejected[core::index(core::Joint::Head)], 300);
  EXPECT_EQ(e.rejected[core::index(core::Joint::Neck)], 0);
}

TEST(JointOffsets, EstimatedOffsetsBringLiftedJointsCloserToTheTrueJoints) {
  // The perfect detector lifts onto the ray-cast body surface; the true joints are on the body
  // axes. Estimating offsets on some frames and switching them on must cut the 3D error.
  test::RaycastScene scene;
  scene.camera = test::qhd_camera(false);
  scene.add_person(0, -0.6, 2.6);
  scene.add_person(1, 0.7, 3.0);
  core::RgbdFrame frame;
  core::FrameTruth truth;
  frame.camera_index = 0;
  frame.colour_stamp_s = 0.5;
  scene.render(frame, truth);
  DetectorSettings s;
  s.simulated = *simulated_backend_preset("perfect");
  s.lifting.inward_offsets = false;  // the surface: the fitted default offsets are on
  TruthSlot surface_truth;
  Detector surface = make_simulated_detector(s, scene.camera, 1, surface_truth.source());
  JointOffsetAccumulator acc;
  const core::Detection det = test::detect(surface, surface_truth, frame, truth);
  EXPECT_EQ(acc.add(det, truth), 2);
  const JointOffsetEstimate e = acc.estimate();
  // Torso joints lie 0.15 m (the torso's radius) behind the surface, arms about 0.05 m.
  EXPECT_NEAR(e.offset_m[core::index(core::Joint::Chest)], 0.15, 0.01);
  EXPECT_NEAR(e.offset_m[core::index(core::Joint::RElbow)], 0.05, 0.01);
  s.lifting.inward_offsets = true;
  s.lifting.inward_offset_m = e.offset_m;
  s.inward_offsets_given = true;  // these offsets, not the preset's fitted ones
  TruthSlot inside_truth;
  Detector inside = make_simulated_detector(s, scene.camera, 1, inside_truth.source());
  const core::Detection moved = test::detect(inside, inside_truth, frame, truth);
  double before = 0, after = 0;
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j < core::kNumJoints; ++j) {
      before += (det.skeletons[p].joints[j].p_camera_m - truth.people[p].p_colour_m[j]).norm();
      after += (moved.skeletons[p].joints[j].p_camera_m - truth.people[p].p_colour_m[j]).norm();
    }
  EXPECT_LT(after, 0.25 * before);
}

TEST(JointOffsets, SkipsUnmatchedSkeletonsAndRefusesMismatchedFrames) {
  core::FrameTruth truth;
  truth.camera_index = 0;
  truth.frame_index = 4;
  core::PersonView person;
  for (int j = 0; j < core::kNumJoints; ++j) {
    person.uv_colour_px[j] = {100.0 + j, 200.0};
    person.p_colour_m[j] = {0, 0, 3.1};
  }
  truth.people = {person};
  core::Detection det;
  det.camera_index = 0;
  det.frame_index = 4;
  core::DetectedSkeleton far_away;  // a false positive 500 px off
  for (int j = 0; j < core::kNumJoints; ++j) {
    far_away.joints[j].valid = true;
    far_away.joints[j].uv_px = {600.0 + j, 200.0};
    far_away.joints[j].p_camera_m = {0, 0, 3.0};
  }
  core::DetectedSkeleton matching = far_away;
  for (int j = 0; j < core::kNumJoints; ++j) matching.joints[j].uv_px = {101.0 + j, 201.0};
  det.skeletons = {far_away, matching};
  JointOffsetAccumulator acc;
  EXPECT_EQ(acc.add(det, truth), 1);
  EXPECT_EQ(acc.estimate().samples[0], 1);
  EXPECT_NEAR(acc.estimate().offset_m[0], 0.1, 1e-12);
  det.frame_index = 5;
  EXPECT_THROW(acc.add(det, truth), core::InputError);
}

}  // namespace
}  // namespace mvskel::tracker::detector
