// Detections straight from the truth (sim-node --detections-only): what is seen, how far off it
// is, and that the same capture gives the same detection.
#include <gtest/gtest.h>

#include <cmath>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/pipeline/nodes/truth_detections.hpp"

namespace mvskel::pipeline::nodes {
namespace {

core::RigCamera camera() {
  core::RigCamera c;
  c.name = "C0";
  c.calib = core::kinect_v2_preset();
  c.T_world_colour = core::look_at({0, -3, 1.2}, {0, 0, 1.2});
  return c;
}

// A standing person at the origin: joints from the ankles (0.1 m) to the head (1.7 m).
core::PersonPose person(int id, double x_m) {
  core::PersonPose p;
  p.person_id = id;
  for (std::size_t j = 0; j < core::kNumJoints; ++j)
    p.p_world_m[j] = Eigen::Vector3d(x_m + 0.3 * std::sin(static_cast<double>(j)), 0.1 * std::cos(static_cast<double>(j)),
                                     0.1 + 1.6 * static_cast<double>(j) / (core::kNumJoints - 1));
  return p;
}

TEST(TruthDetections, APersonInViewIsSeenNearTheTruthWithinTheModelsNoise) {
  const core::RigCamera cam = camera();
  const std::vector<core::PersonPose> people = {person(0, 0.0)};
  TruthDetectionModel model;
  double sum_m = 0.0;
  int n = 0;
  for (std::uint64_t frame = 0; frame < 200; ++frame) {
    const core::Detection d = truth_detection(cam, 0, frame, frame / 30.0, people, model, 7);
    ASSERT_EQ(d.skeletons.size(), 1u);
    EXPECT_EQ(d.frame_index, frame);
    EXPECT_EQ(d.camera_name, "C0");
    for (std::size_t j = 0; j < core::kNumJoints; ++j) {
      const core::DetectedJoint& dj = d.skeletons[0].joints[j];
      if (!dj.valid) continue;
      const Eigen::Vector3d truth = cam.T_world_colour.inverse() * people[0].p_world_m[j];
      sum_m += (dj.p_camera_m - truth).norm();
      ++n;
      EXPECT_GT(dj.confidence, 0.0f);
    }
  }
  // Most joints seen (misses are 2 %), a few centimetres off at 3 m (1 % of the person's image
  // size per pixel of jitter, millimetres of depth noise), never zero.
  EXPECT_GT(n, 200 * 15 * 9 / 10);
  EXPECT_GT(sum_m / n, 0.002);
  EXPECT_LT(sum_m / n, 0.05);
}

TEST(TruthDetections, OnlyJointsInFrontWithinRangeAndInTheImageAreSeen) {
  const core::RigCamera cam = camera();
  TruthDetectionModel model;
  // Behind the camera, beyond the depth range, far to the side: nobody.
  core::PersonPose behind = person(0, 0.0), far = person(1, 0.0), aside = person(2, 0.0);
  for (auto& p : behind.p_world_m) p.y() -= 4.0;
  for (auto& p : far.p_world_m) p.y() += 3.0;
  for (auto& p : aside.p_world_m) p.x() += 8.0;
  const std::vector<core::PersonPose> people = {behind, far, aside};
  EXPECT_TRUE(truth_detection(cam, 0, 0, 0.0, people, model, 1).skeletons.empty());
}

TEST(TruthDetections, TheSameCaptureGivesTheSameDetectionWhateverElseWasMade) {
  const core::RigCamera cam = camera();
  const std::vector<core::PersonPose> one = {person(3, 0.0)};
  const std::vector<core::PersonPose> two = {person(4, -0.8), person(3, 0.0)};
  TruthDetectionModel model;
  const core::Detection a = truth_detection(cam, 2, 17, 0.5, one, model, 9);
  truth_detection(cam, 2, 16, 0.4, two, model, 9);
  const core::Detection b = truth_detection(cam, 2, 17, 0.5, two, model, 9);
  ASSERT_EQ(a.skeletons.size(), 1u);
  ASSERT_EQ(b.skeletons.size(), 2u);
  // Person 3's joints do not depend on person 4 being there (draws are per person).
  for (std::size_t j = 0; j < core::kNumJoints; ++j) {
    EXPECT_EQ(a.skeletons[0].joints[j].valid, b.skeletons[1].joints[j].valid);
    EXPECT_EQ(a.skeletons[0].joints[j].p_camera_m, b.skeletons[1].joints[j].p_camera_m);
  }
  const core::Detection other_seed = truth_detection(cam, 2, 17, 0.5, one, model, 10);
  EXPECT_NE(other_seed.skeletons[0].joints[0].p_camera_m, a.skeletons[0].joints[0].p_camera_m);
}

}  // namespace
}  // namespace mvskel::pipeline::nodes
