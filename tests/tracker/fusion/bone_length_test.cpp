// The bone-length prior (joint_filter.bone_length_sigma_m, beyond the paper): each track learns
// its limb bones' lengths from its own fused joints and pulls a limb end that strays from its
// parent back towards that length; before it has bone_length_min_samples lengths it does nothing.
#include <gtest/gtest.h>

#include "mvskel/tracker/fusion/fusion.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

constexpr core::Joint kWrist = core::Joint::RWrist;
constexpr core::Joint kElbow = core::Joint::RElbow;

// The 3D measurement with neither outlier gate nor depth check, so that a wild wrist goes into
// the filter and only the prior can hold it.
FusionSettings ungated(double bone_sigma_m, int min_samples = 15) {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  s.joint_filter.outlier_gate_probability = 0.0;
  s.joint_filter.bone_length_sigma_m = bone_sigma_m;
  s.joint_filter.bone_length_min_samples = min_samples;
  return s;
}

struct Outcome {
  Eigen::Vector3d wrist_m, elbow_m;
  FusionStats stats;
};

// The only track's wrist and elbow at t, after the detections up to t.
Outcome run(const FusionSettings& s, const std::vector<core::Detection>& detections, double t) {
  Fusion fusion(test::synthetic::ring_rig(2), s);
  for (const core::Detection& d : detections)
    if (d.stamp_s <= t + 1e-9) fusion.push(d);
  fusion.flush();
  const auto tracks = fusion.tracks_at(t);
  EXPECT_EQ(tracks.size(), 1u);
  Outcome r{Eigen::Vector3d::Constant(1e9), Eigen::Vector3d::Constant(1e9), fusion.stats()};
  if (tracks.empty()) return r;
  r.wrist_m = tracks[0].joints[core::index(kWrist)].p_world_m;
  r.elbow_m = tracks[0].joints[core::index(kElbow)].p_world_m;
  return r;
}

TEST(BoneLength, AWristLiftedOntoTheWallBehindIsPulledBackTowardsItsForearm) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  // Camera 0 lifts the wrist 1 m too far in 3 frames from t = 2 s (after 2 s of clean frames).
  const auto detections = test::synthetic::standing_with_far_joint(rig, kWrist, 2.0, 3, 0.01);
  const double t = 2.0 + 2.5 / 30.0;  // just after the third wild frame
  const test::synthetic::Walker truth = test::synthetic::standing_person();
  const Eigen::Vector3d wrist_true = truth.joint_world(kWrist, t);
  const double forearm_m = (wrist_true - truth.joint_world(kElbow, t)).norm();

  const Outcome off = run(ungated(0.0), detections, t);
  const Outcome on = run(ungated(0.01), detections, t);
  EXPECT_EQ(off.stats.bone_length_updates, 0u);
  EXPECT_GT(on.stats.bone_length_updates, 0u);
  const double err_off = (off.wrist_m - wrist_true).norm(), err_on = (on.wrist_m - wrist_true).norm();
  EXPECT_GT(err_off, 0.05) << "without the prior the wild frames pull the wrist away";
  EXPECT_LT(err_on, 0.8 * err_off);
  // The forearm it holds is the learned one, not the stretched one (the prior moves the wrist
  // towards the elbow, not back along the ray it was pushed along: the error left is across).
  const double stretch_off = std::abs((off.wrist_m - off.elbow_m).norm() - forearm_m);
  const double stretch_on = std::abs((on.wrist_m - on.elbow_m).norm() - forearm_m);
  EXPECT_GT(stretch_off, 0.05);
  EXPECT_LT(stretch_on, 0.3 * stretch_off);
}

TEST(BoneLength, DoesNothingBeforeItHasItsMinimumOfLengths) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  const auto detections = test::synthetic::standing_with_far_joint(rig, kWrist, 2.0, 3, 0.01);
  const double t = 2.0 + 2.5 / 30.0;
  const Outcome off = run(ungated(0.0), detections, t);
  const Outcome waiting = run(ungated(0.01, 1000000), detections, t);
  EXPECT_EQ(waiting.stats.bone_length_updates, 0u);
  EXPECT_EQ(waiting.wrist_m, off.wrist_m) << "the samples alone change nothing";
}

TEST(BoneLength, LeavesACleanPersonWhereTheMeasurementsPutIt) {
  // Exact bones, noise 1 cm: the prior agrees with the measurements and moves little.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  const auto detections = test::synthetic::standing_with_far_joint(rig, kWrist, 2.0, 0, 0.01);
  const double t = 2.5;
  const test::synthetic::Walker truth = test::synthetic::standing_person();
  const Outcome off = run(ungated(0.0), detections, t);
  const Outcome on = run(ungated(0.01), detections, t);
  EXPECT_GT(on.stats.bone_length_updates, 0u);
  EXPECT_LT((on.wrist_m - truth.joint_world(kWrist, t)).norm(), (off.wrist_m - truth.joint_world(kWrist, t)).norm() + 0.005);
  EXPECT_LT((on.wrist_m - off.wrist_m).norm(), 0.01);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
