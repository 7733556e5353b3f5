// Lifting (eq. 4-6) on analytic ray-cast depth, the median window, and the validity rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/tracker/detector/lifter.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"
#include "raycast_scene.hpp"

namespace mvskel::tracker::detector {
namespace {

using test::World;

World make_world(bool distorted, const std::vector<Eigen::Vector2d>& people_xz) {
  core::RgbdFrame frame;
  frame.camera_index = 0;
  frame.frame_index = 3;
  return test::rendered(test::people_at(distorted, people_xz), frame);
}

std::vector<Skeleton2D> perfect_2d(const World& w) {
  TruthSlot backend_truth;
  SimulatedBackend backend(*simulated_backend_preset("perfect"), 1, backend_truth.source());
  return test::detect(backend, backend_truth, w.frame, w.truth);
}

TEST(Lifter, PerfectDetectorOnIdealDepthLiesOnTheRayCastSurfaceWithin1cm) {
  // Three people, one near the corner of a strongly distorted lens.
  const World w = make_world(true, {{-0.6, 2.6}, {0.5, 3.2}, {1.6, 2.4}});
  const Lifter lifter(w.scene.camera, LifterSettings{});
  const auto skeletons = perfect_2d(w);
  ASSERT_EQ(skeletons.size(), 3u);
  int checked = 0;
  for (const Skeleton2D& s : skeletons) {
    core::DetectedSkeleton out;
    ASSERT_TRUE(lifter.lift(s, w.frame.registered_depth_m, out));
    for (int j = 0; j < core::kNumJoints; ++j) {
      if (s.confidence[j] <= 0) continue;
      ASSERT_TRUE(out.joints[j].valid) << core::joint_name(static_cast<core::Joint>(j));
      const auto surface = w.scene.surface_point(s.uv_px[j]);
      ASSERT_TRUE(surface);
      EXPECT_LT((out.joints[j].p_camera_m - *surface).norm(), 0.01) << core::joint_name(static_cast<core::Joint>(j));
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);
}

TEST(Lifter, UndistortsThePixelBeforeBackProjecting) {
  // A person near the image's corner: ignoring the lens puts joints centimetres off the surface.
  const World w = make_world(true, {{1.6, 2.4}});
  core::PinholeCamera no_lens = w.scene.camera;
  no_lens.distortion = {};
  const Lifter right(w.scene.camera, LifterSettings{}), wrong(no_lens, LifterSettings{});
  const auto skeletons = perfect_2d(w);
  ASSERT_EQ(skeletons.size(), 1u);
  core::DetectedSkeleton a, b;
  ASSERT_TRUE(right.lift(skeletons[0], w.frame.registered_depth_m, a));
  wrong.lift(skeletons[0], w.frame.registered_depth_m, b);
  double worst_right = 0, worst_wrong = 0;
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (!a.joints[j].valid) continue;
    const auto surface = w.scene.surface_point(skeletons[0].uv_px[j]);
    worst_right = std::max(worst_right, (a.joints[j].p_camera_m - *surface).norm());
    worst_wrong = std::max(worst_wrong, (b.joints[j].p_camera_m - *surface).norm());
  }
  EXPECT_LT(worst_right, 0.01);
  EXPECT_GT(worst_wrong, 0.05);
}

// Brute force of eq. (5)-(6): every pixel of the image tested against the window's definition,
// sorted, lower median.
float brute_force_median(const cv::Mat& depth, const Eigen::Vector2d& uv, double eps, DepthWindow shape) {
  const long cu = std::lround(uv.x()), cv_ = std::lround(uv.y());
  std::vector<float> v;
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) {
      const double dx = x - cu, dy = y - cv_;
      const bool in = shape == DepthWindow::Disc ? dx * dx + dy * dy < eps * eps
                                                 : std::max(std::abs(dx), std::abs(dy)) <= eps;
      const float z = depth.at<float>(y, x);
      if (in && std::isfinite(z) && z > 0) v.push_back(z);
    }
  if (v.empty()) return 0.0f;
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];
}

TEST(Lifter, WindowMedianMatchesBruteForceOnRandomDepthWithInvalidPixels) {
  core::Rng rng(11);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (int trial = 0; trial < 60; ++trial) {
    // Heights of 200-400 px scale epsilon (given at 1080p) to 0.1-18 px.
    core::PinholeCamera cam{
        40 + static_cast<int>(rng.below(40)), 200 + static_cast<int>(rng.below(200)), 50, 50, 20, 100, {}};
    LifterSettings s;
    s.epsilon_px_at_1080p = rng.uniform(0.5, 50.0);
    s.window = rng.bernoulli(0.5) ? DepthWindow::Disc : DepthWindow::Square;
    const Lifter lifter(cam, s);
    cv::Mat depth(cam.height_px, cam.width_px, CV_32FC1);
    for (int y = 0; y < depth.rows; ++y)
      for (int x = 0; x < depth.cols; ++x) {
        const double u = rng.uniform();
        // Few distinct values, so ties are common.
        depth.at<float>(y, x) = u < 0.1 ? 0.0f : u < 0.15 ? nan : u < 0.18 ? inf : u < 0.2 ? -1.0f
                                        : static_cast<float>(0.5 + 0.25 * rng.below(12));
      }
    for (int k = 0; k < 20; ++k) {
      // Joints inside, on the border of and outside the image.
      const Eigen::Vector2d uv(rng.uniform(-8, cam.width_px + 8), rng.uniform(-8, cam.height_px + 8));
      ASSERT_EQ(lifter.window_depth_m(depth, uv), brute_force_median(depth, uv, lifter.epsilon_px(), s.window))
          << "trial " << trial << " uv " << uv.transpose() << " eps " << lifter.epsilon_px();
    }
  }
}

TEST(Lifter, EpsilonIsGivenAt1080pAndScalesWithResolution) {
  LifterSettings square;
  square.window = DepthWindow::Square;
  core::PinholeCamera full{1920, 1080, 1081.37, 1081.37, 959.5, 539.5, {}};
  const Lifter at_1080(full, square);
  EXPECT_DOUBLE_EQ(at_1080.epsilon_px(), 7.0);
  EXPECT_EQ(at_1080.window_pixels(), 15 * 15);  // the original's +-7 window
  const Lifter at_540(test::qhd_camera(false), LifterSettings{});
  EXPECT_DOUBLE_EQ(at_540.epsilon_px(), 3.5);
  EXPECT_EQ(at_540.window_pixels(), 37);  // integer offsets with dx^2 + dy^2 < 3.5^2
}

TEST(Lifter, NanZeroInfiniteNegativeOrMissingDepthNeverYieldsAValidJoint) {
  const World w = make_world(false, {{0.0, 2.6}});
  const auto skeletons = perfect_2d(w);
  ASSERT_EQ(skeletons.size(), 1u);
  LifterSettings keep_all;
  keep_all.min_valid_joints = 0;  // look at joints, not at skeleton dropping
  const Lifter lifter(w.scene.camera, keep_all);
  const float bad[] = {0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), -2.0f};
  for (float b : bad) {
    cv::Mat depth(w.frame.registered_depth_m.size(), CV_32FC1, cv::Scalar(b));
    core::DetectedSkeleton out;
    lifter.lift(skeletons[0], depth, out);
    EXPECT_EQ(out.valid_joints(), 0) << "depth value " << b;
    for (const auto& j : out.joints) EXPECT_TRUE(j.p_camera_m.allFinite());
  }
  // An empty depth image (no pixels at all) is just as invalid.
  core::DetectedSkeleton out;
  lifter.lift(skeletons[0], cv::Mat(0, 0, CV_32FC1), out);
  EXPECT_EQ(out.valid_joints(), 0);
  // A hole around one joint invalidates that joint only (and the default rules drop nothing else).
  cv::Mat holed = w.frame.registered_depth_m.clone();
  const Eigen::Vector2d head = skeletons[0].uv_px[core::index(core::Joint::Head)];
  cv::circle(holed, cv::Point(int(std::lround(head.x())), int(std::lround(head.y()))), 6,
             cv::Scalar(std::numeric_limits<float>::quiet_NaN()), -1);
  const Lifter defaults(w.scene.camera, LifterSettings{});
  ASSERT_TRUE(defaults.lift(skeletons[0], holed, out));
  EXPECT_FALSE(out.joints[core::index(core::Joint::Head)].valid);
  EXPECT_TRUE(out.joints[core::index(core::Joint::Neck)].valid);
}

TEST(Lifter, JointsBelowTheConfidenceThresholdAreInvalid) {
  const World w = make_world(false, {{0.0, 2.6}});
  auto s = perfect_2d(w).at(0);
  s.confidence[core::index(core::Joint::RKnee)] = 0.49f;
  s.confidence[core::index(core::Joint::LKnee)] = 0.5f;
  const Lifter lifter(w.scene.camera, LifterSettings{});
  core::DetectedSkeleton out;
  ASSERT_TRUE(lifter.lift(s, w.frame.registered_depth_m, out));
  EXPECT_FALSE(out.joints[core::index(core::Joint::RKnee)].valid);
  EXPECT_FLOAT_EQ(out.joints[core::index(core::Joint::RKnee)].confidence, 0.49f);  // 2D data kept
  EXPECT_TRUE(out.joints[core::index(core::Joint::LKnee)].valid);
}

TEST(Lifter, JointsFarFromTheSkeletonsMedianDepthAreInvalid) {
  const World w = make_world(false, {{0.0, 2.6}});
  auto s = perfect_2d(w).at(0);
  // Move the right wrist's 2D point off the body onto the wall (1.4 m behind: an outlier), and
  // the left wrist onto a patch 0.5 m behind the body axis (about 0.6 m behind the surface the
  // other joints are on: kept under 0.8 m, dropped under 0.4 m).
  cv::Mat depth = w.frame.registered_depth_m.clone();
  s.uv_px[core::index(core::Joint::RWrist)] = {40, 40};
  s.uv_px[core::index(core::Joint::LWrist)] = {900, 40};
  cv::circle(depth, cv::Point(900, 40), 8, cv::Scalar(2.6 + 0.5), -1);
  const Lifter lifter(w.scene.camera, LifterSettings{});
  core::DetectedSkeleton out;
  ASSERT_TRUE(lifter.lift(s, depth, out));
  EXPECT_FALSE(out.joints[core::index(core::Joint::RWrist)].valid);
  EXPECT_TRUE(out.joints[core::index(core::Joint::LWrist)].valid);
  LifterSettings tight;
  tight.max_depth_deviation_m = 0.4;
  ASSERT_TRUE(Lifter(w.scene.camera, tight).lift(s, depth, out));
  EXPECT_FALSE(out.joints[core::index(core::Joint::LWrist)].valid);
}

TEST(Lifter, SkeletonsWithFewerThanTheMinimumValidJointsAreDropped) {
  const World w = make_world(false, {{0.0, 2.6}});
  auto s = perfect_2d(w).at(0);
  s.confidence[core::index(core::Joint::Chest)] = 0;  // measured joints only: a synthesised chest does not count
  // Keep exactly 8 measured joints, then 7.
  int kept = 0;
  for (int j = 0; j < core::kNumJoints; ++j)
    if (s.confidence[j] > 0 && ++kept > 8) s.confidence[j] = 0;
  ASSERT_EQ(kept, 14);
  const Lifter lifter(w.scene.camera, LifterSettings{});
  EXPECT_EQ(lifter.lift_all({s}, w.frame.registered_depth_m).size(), 1u);
  for (int j = core::kNumJoints - 1; j >= 0; --j)
    if (s.confidence[j] > 0) {
      s.confidence[j] = 0;
      break;
    }
  EXPECT_EQ(lifter.lift_all({s}, w.frame.registered_depth_m).size(), 0u);
  LifterSettings lenient;
  lenient.min_valid_joints = 7;
  EXPECT_EQ(Lifter(w.scene.camera, lenient).lift_all({s}, w.frame.registered_depth_m).size(), 1u);
}

TEST(Lifter, ChestRuleFillsAMissingChestFromTheLiftedJoints) {
  const World w = make_world(false, {{0.0, 2.6}});
  auto s = perfect_2d(w).at(0);
  s.confidence[core::index(core::Joint::Chest)] = 0;
  const Lifter lifter(w.scene.camera, LifterSettings{});
  core::DetectedSkeleton out;
  ASSERT_TRUE(lifter.lift(s, w.frame.registered_depth_m, out));
  core::JointArray<Eigen::Vector3d> p;
  core::JointArray<bool> valid;
  for (int j = 0; j < core::kNumJoints; ++j) {
    p[j] = out.joints[j].p_camera_m;
    valid[j] = j != core::index(core::Joint::Chest) && out.joints[j].valid;
  }
  const auto expected = core::chest_rule(p, valid);
  ASSERT_TRUE(expected);
  const core::DetectedJoint& chest = out.joints[core::index(core::Joint::Chest)];
  EXPECT_TRUE(chest.valid);
  EXPECT_LT((chest.p_camera_m - *expected).norm(), 1e-12);
  EXPECT_LT((chest.uv_px - core::project(w.scene.camera, *expected)).norm(), 1e-9);
  EXPECT_FLOAT_EQ(chest.confidence, 1.0f);
  // Along the spine: core chest_along_spine on the same joints.
  LifterSettings spine;
  spine.chest_rule = ChestRule::AlongSpine;
  ASSERT_TRUE(Lifter(w.scene.camera, spine).lift(s, w.frame.registered_depth_m, out));
  EXPECT_LT((out.joints[core::index(core::Joint::Chest)].p_camera_m - *core::chest_along_spine(p, valid)).norm(), 1e-12);
  // Switched off: no chest.
  LifterSettings off;
  off.chest_rule = ChestRule::Off;
  ASSERT_TRUE(Lifter(w.scene.camera, off).lift(s, w.frame.registered_depth_m, out));
  EXPECT_FALSE(out.joints[core::index(core::Joint::Chest)].valid);
  // A chest the backend gave is lifted, not replaced.
  const auto given = perfect_2d(w).at(0);
  ASSERT_TRUE(lifter.lift(given, w.frame.registered_depth_m, out));
  EXPECT_EQ(out.joints[core::index(core::Joint::Chest)].uv_px, given.uv_px[core::index(core::Joint::Chest)]);
}

TEST(Lifter, InwardOffsetsMoveJointsAlongTheViewingRayWhenSwitchedOn) {
  const World w = make_world(true, {{0.8, 2.6}});
  const auto s = perfect_2d(w).at(0);
  LifterSettings on;
  on.inward_offsets = true;
  for (int j = 0; j < core::kNumJoints; ++j) on.inward_offset_m[j] = 0.01 * (j + 1);
  core::DetectedSkeleton surface, inside;
  ASSERT_TRUE(Lifter(w.scene.camera, LifterSettings{}).lift(s, w.frame.registered_depth_m, surface));
  ASSERT_TRUE(Lifter(w.scene.camera, on).lift(s, w.frame.registered_depth_m, inside));
  for (int j = 0; j < core::kNumJoints; ++j) {
    ASSERT_TRUE(surface.joints[j].valid);
    const Eigen::Vector3d a = surface.joints[j].p_camera_m, b = inside.joints[j].p_camera_m;
    EXPECT_NEAR((b - a).norm(), on.inward_offset_m[j], 1e-9);
    EXPECT_NEAR(b.normalized().dot(a.normalized()), 1.0, 1e-12);  // same ray
    EXPECT_GT(b.norm(), a.norm());                                // farther from the camera
  }
}

TEST(Lifter, RefusesSettingsOutOfRange) {
  LifterSettings s;
  s.epsilon_px_at_1080p = 0;
  EXPECT_THROW(Lifter(test::qhd_camera(false), s), core::InputError);
  s = {};
  s.min_confidence = 1.5;
  EXPECT_THROW(Lifter(test::qhd_camera(false), s), core::InputError);
  EXPECT_THROW(Lifter(core::PinholeCamera{}, LifterSettings{}), core::InputError);
}

}  // namespace
}  // namespace mvskel::tracker::detector
