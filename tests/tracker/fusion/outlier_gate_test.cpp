// The per-joint outlier gate (joint_filter.outlier_gate_probability, beyond the paper): a single
// wild joint (a lifted point that hit the background) is refused, a persistent displacement is
// re-acquired after outlier_reset_after observations, and with the gate off every joint is applied.
// On by default; 0 switches it off.
#include <gtest/gtest.h>

#include "mvskel/tracker/fusion/chi_square.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

using test::synthetic::Walker;

constexpr int kWrist = static_cast<int>(core::Joint::RWrist);

// The person of test::synthetic::standing_with_far_joint, its right wrist 1 m too far in `frames`
// frames of camera 0 from `from_s` on.
Walker standing() { return test::synthetic::standing_person(); }

std::vector<core::Detection> standing_with_wild_wrist(const core::CameraRig& rig, double from_s, int frames) {
  return test::synthetic::standing_with_far_joint(rig, core::Joint::RWrist, from_s, frames, 0.01);
}

// The wrist of the only track just after the detections up to stamp t were applied (later ones
// are not fed: the node never predicts backwards).
// `baseline` -1: the UKF's estimate; b >= 0: that MAF baseline's.
Eigen::Vector3d wrist_after(Fusion& fusion, const std::vector<core::Detection>& detections, double t,
                            int baseline = -1) {
  for (const core::Detection& d : detections)
    if (d.stamp_s <= t + 1e-9) fusion.push(d);
  fusion.flush();
  const auto tracks = fusion.tracks_at(t);
  EXPECT_EQ(tracks.size(), 1u);
  if (tracks.empty() || !tracks[0].joints[kWrist].present) return Eigen::Vector3d::Constant(1e9);
  if (baseline >= 0) return tracks[0].baselines.at(static_cast<std::size_t>(baseline)).joints[kWrist].p_world_m;
  return tracks[0].joints[kWrist].p_world_m;
}

// The paper's 3D position measurement, with the gate on (its default). The bearing model's own
// checks are bearing_test.cpp's.
FusionSettings gated() {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  return s;
}

TEST(OutlierGate, OffAppliesEveryJointAsThePaperDoes) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  FusionSettings s = gated();
  EXPECT_EQ(s.joint_filter.outlier_gate_probability, 0.999);  // on by default (docs/fusion.md)
  s.joint_filter.outlier_gate_probability = 0.0;
  Fusion fusion(rig, s);
  const auto detections = standing_with_wild_wrist(rig, 2.0, 1);
  const Walker truth = standing();
  const Eigen::Vector3d wrist = wrist_after(fusion, detections, 2.0);
  EXPECT_EQ(fusion.stats().joints_gated_out, 0u);
  // The wild observation went into the filter: the wrist is pulled off by several centimetres.
  EXPECT_GT((wrist - truth.joint_world(core::Joint::RWrist, 2.0)).norm(), 0.05);
}

TEST(OutlierGate, RefusesASingleWildJointAndLeavesTheEstimateAsWithoutIt) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  const auto wild = standing_with_wild_wrist(rig, 2.0, 1);
  const auto clean = standing_with_wild_wrist(rig, 2.0, 0);
  Fusion with_outlier(rig, gated()), without(rig, gated());
  const double t = 2.0;  // the wild frame (camera 0's frames are at k / 30 s)
  const Eigen::Vector3d a = wrist_after(with_outlier, wild, t);
  // The refused observation leaves the wrist as it would be had camera 0 not seen it at all: close
  // to the truth and to the clean run (which also had that observation, a good one).
  const Walker truth = standing();
  EXPECT_LT((a - truth.joint_world(core::Joint::RWrist, t)).norm(), 0.03);
  const Eigen::Vector3d b = wrist_after(without, clean, t);
  EXPECT_LT((a - b).norm(), 0.03);
  EXPECT_EQ(with_outlier.stats().joints_gated_out, 1u);
  EXPECT_EQ(with_outlier.stats().joints_reset_by_gate, 0u);
  EXPECT_EQ(without.stats().joints_gated_out, 0u) << "a clean run must not lose observations to the gate";
}

TEST(OutlierGate, TheMovingAverageBaselineDoesNotGetTheRefusedObservationEither) {
  // 1 m in a window of 30 would move the MAF_30 mean by 3.3 cm; refused, it moves it not at all.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Fusion with_outlier(rig, gated()), without(rig, gated());
  const Eigen::Vector3d a = wrist_after(with_outlier, standing_with_wild_wrist(rig, 2.0, 1), 2.0, 0);
  const Eigen::Vector3d b = wrist_after(without, standing_with_wild_wrist(rig, 2.0, 0), 2.0, 0);
  ASSERT_EQ(with_outlier.settings().maf_windows.at(0), 30);
  EXPECT_LT((a - b).norm(), 0.005);
  FusionSettings off = gated();
  off.joint_filter.outlier_gate_probability = 0.0;
  Fusion ungated(rig, off);
  const Eigen::Vector3d c = wrist_after(ungated, standing_with_wild_wrist(rig, 2.0, 1), 2.0, 0);
  EXPECT_GT((c - b).norm(), 0.02);
}

TEST(OutlierGate, AStandingDisplacementIsReacquiredAfterOutlierResetAfterObservations) {
  // Only camera 0 sees the person here, so its displaced wrist is the only evidence.
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  FusionSettings s = gated();
  s.joint_filter.outlier_reset_after = 4;
  Fusion fusion(rig, s);
  const auto detections = standing_with_wild_wrist(rig, 1.0, 1000);
  const Eigen::Vector3d wrist = wrist_after(fusion, detections, 3.0);
  EXPECT_EQ(fusion.stats().joints_reset_by_gate, 1u);
  EXPECT_EQ(fusion.stats().joints_gated_out, 4u);  // the 4th refusal triggers the restart
  // Now at the displaced position (what the only camera reports), not at the old one.
  const core::Isometry3 T = rig.cameras[0].T_world_colour;
  const Walker truth = standing();
  const Eigen::Vector3d p_cam = T.inverse() * truth.joint_world(core::Joint::RWrist, 3.0);
  const Eigen::Vector3d displaced = T * (p_cam + p_cam.normalized());
  EXPECT_LT((wrist - displaced).norm(), 0.03);
}

TEST(OutlierGate, IsAChiSquareQuantileInThreeDimensions) {
  // The gate is on d^2 of a 3D innovation: 16.27 for 0.999 (not the probability itself, the
  // original's bug for the association gate).
  EXPECT_NEAR(chi_square_quantile(0.999, 3), 16.2662, 1e-3);
}

TEST(JointUkfUpdate, AboveTheGateLeavesTheStateUntouchedAndReturnsTheDistance) {
  JointUkf f;
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 1e-4;  // sigma 1 cm
  f.initialise(0.0, Eigen::Vector3d(1, 2, 1), R, 1.0);
  f.predict(0.1, 1.0);
  const JointUkf::State x = f.x();
  const JointUkf::Covariance P = f.P();
  const double d2 = f.update(Eigen::Vector3d(2, 2, 1), R, 16.27);
  EXPECT_GT(d2, 16.27);
  EXPECT_EQ(f.x(), x);
  EXPECT_EQ(f.P(), P);
  const double d2_near = f.update(Eigen::Vector3d(1.01, 2, 1), R, 16.27);
  EXPECT_LT(d2_near, 16.27);
  EXPECT_NE(f.x(), x);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
