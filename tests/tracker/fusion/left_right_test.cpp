// The left/right check of limb chains (joint_filter.left_right_gate_probability, beyond the paper):
// a detection whose arm or leg chain is labelled the wrong way round is relabelled before the
// update; a track that started from such a detection is relabelled after left_right_track_flip_after
// disagreeing detections; a single wild joint is not mistaken for a mirror. Off by default (0).
#include <gtest/gtest.h>

#include <utility>

#include "fusion/left_right.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

using test::synthetic::Walker;

constexpr int kArms = 0, kLegs = 1;

Walker standing() {
  Walker p;
  p.start_xy_m = {0.3, -0.2};
  return p;
}

std::vector<core::Detection> standing_for(const core::CameraRig& rig, double duration_s) {
  test::synthetic::Options o;
  o.duration_s = duration_s;
  o.noise_sigma_m = 0.01;
  return test::synthetic::generate(rig, {standing()}, o);
}

// Exchanges chain `c` of the (one) skeleton of `d` left <-> right, as a 2D detector's mistake
// carried through the lifting would.
void mirror_detection(core::Detection& d, int c) {
  core::DetectedSkeleton& s = d.skeletons.at(0);
  for (std::size_t k = 0; k < 3; ++k)
    std::swap(s.joints[core::index(kLimbChains[c].right[k])], s.joints[core::index(kLimbChains[c].left[k])]);
}

// The check on the paper's measurement model (3D positions, isotropic noise), where it was tested.
FusionSettings checked() {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  s.joint_filter.noise.joint = MeasurementNoise::isotropic_paper_noise();
  EXPECT_EQ(s.joint_filter.left_right_gate_probability, 0.0) << "off by default (docs/fusion.md section 4, left/right check)";
  s.joint_filter.left_right_gate_probability = 0.999;
  return s;
}

double worst_error_m(const core::TrackEstimate& e, const Walker& truth, double t) {
  double worst = 0.0;
  for (int i = 0; i < core::kNumJoints; ++i)
    if (e.joints[i].present)
      worst = std::max(worst, (e.joints[i].p_world_m - truth.joint_world(static_cast<core::Joint>(i), t)).norm());
  return worst;
}

TEST(LeftRight, ChainFitComparesEachObservedJointWithItsOwnAndItsMirrorsPrediction) {
  core::JointArray<fusion::JointPrediction> track{};
  fusion::WorldSkeleton w;
  for (int i = 0; i < core::kNumJoints; ++i) {
    const core::Joint j = static_cast<core::Joint>(i);
    track[i].usable = true;
    track[i].p_world_m = test::synthetic::body_offset(j);
    track[i].P_m2 = 0.5 * Eigen::Matrix3d::Identity();
    w.joints[i].valid = true;
    w.joints[i].p_world_m = test::synthetic::body_offset(j);
    w.joints[i].R_world_m2 = 0.5 * Eigen::Matrix3d::Identity();  // P + R = I: d^2 is the squared distance
  }
  fusion::ChainFit fit = fusion::fit_chain(track, w, kLimbChains[kArms]);
  EXPECT_EQ(fit.joints, 6);
  EXPECT_NEAR(fit.as_labelled_d2, 0.0, 1e-12);
  // Shoulders 0.36 m apart, elbows 0.44 m, wrists 0.48 m; each side counted once.
  EXPECT_NEAR(fit.mirrored_d2, 2 * (0.36 * 0.36 + 0.44 * 0.44 + 0.48 * 0.48), 1e-9);
  fusion::mirror_chain(w, kLimbChains[kArms]);
  fit = fusion::fit_chain(track, w, kLimbChains[kArms]);
  EXPECT_NEAR(fit.as_labelled_d2, 2 * (0.36 * 0.36 + 0.44 * 0.44 + 0.48 * 0.48), 1e-9);
  EXPECT_NEAR(fit.mirrored_d2, 0.0, 1e-12);
  // A joint whose mirror filter is not running cannot be compared.
  track[core::index(core::Joint::LWrist)].usable = false;
  w.joints[core::index(core::Joint::LElbow)].valid = false;
  EXPECT_EQ(fusion::fit_chain(track, w, kLimbChains[kArms]).joints, 3);
}

// One camera; from 1 s on, every 10th frame has its legs mirrored for 3 frames in a row.
std::vector<core::Detection> legs_mirrored_in_bursts(const core::CameraRig& rig, int* mirrored) {
  auto detections = standing_for(rig, 3.0);
  *mirrored = 0;
  for (core::Detection& d : detections)
    if (d.stamp_s >= 1.0 && d.frame_index % 10 < 3) mirror_detection(d, kLegs), ++*mirrored;
  return detections;
}

TEST(LeftRight, MirroredLegsOfADetectionAreRelabelledAndUsed) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  int mirrored = 0;
  const auto detections = legs_mirrored_in_bursts(rig, &mirrored);
  Fusion fusion(rig, checked());
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().chains_mirrored, static_cast<std::uint64_t>(mirrored));
  EXPECT_EQ(fusion.stats().track_chains_flipped, 0u);
  EXPECT_EQ(fusion.stats().joints_gated_out, 0u) << "relabelled, no joint needs refusing";
  const auto tracks = fusion.tracks_at(3.0);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(worst_error_m(tracks[0], standing(), 3.0), 0.03);
}

TEST(LeftRight, OffLeavesMirroredLegsToTheOutlierGate) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  int mirrored = 0;
  const auto detections = legs_mirrored_in_bursts(rig, &mirrored);
  Fusion fusion(rig, FusionSettings{});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().chains_mirrored, 0u);
  // Hips 0.2 m apart fit either way within the gate; knees and ankles are refused.
  EXPECT_GE(fusion.stats().joints_gated_out, static_cast<std::uint64_t>(4 * mirrored));
}

TEST(LeftRight, ATrackStartedFromAMirroredViewIsRelabelledByTheViewsThatDisagree) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  auto detections = standing_for(rig, 2.0);
  // The first detection, which starts the track, has arms and legs the wrong way round.
  mirror_detection(detections.front(), kArms);
  mirror_detection(detections.front(), kLegs);
  const FusionSettings s = checked();
  Fusion fusion(rig, s);
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().track_chains_flipped, 2u);
  EXPECT_EQ(fusion.stats().chains_mirrored, static_cast<std::uint64_t>(2 * (s.joint_filter.left_right_track_flip_after - 1)));
  const auto tracks = fusion.tracks_at(2.0);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(worst_error_m(tracks[0], standing(), 2.0), 0.03);
}

TEST(LeftRight, ASingleWildJointIsNotTakenForAMirror) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  auto detections = standing_for(rig, 2.0);
  for (core::Detection& d : detections)
    if (d.stamp_s > 1.0 && d.stamp_s < 1.1)
      d.skeletons.at(0).joints[core::index(core::Joint::RWrist)].p_camera_m.z() += 1.0;
  Fusion fusion(rig, checked());
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().chains_mirrored, 0u);
  EXPECT_EQ(fusion.stats().track_chains_flipped, 0u);
  EXPECT_GT(fusion.stats().joints_gated_out, 0u);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
