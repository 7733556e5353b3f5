// Pose metric definitions on hand-made data (docs/metrics.md).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "mvskel/core/random.hpp"
#include "mvskel/eval/metrics/pose_accumulator.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"
#include "mvskel/eval/metrics/running_stats.hpp"

namespace mvskel::eval::metrics {
namespace {

// A standing person (joint layout roughly human, not collinear), chest at `at`.
core::PersonPose standing(int id, const Eigen::Vector3d& at) {
  core::PersonPose p;
  p.person_id = id;
  const core::JointArray<Eigen::Vector3d> offsets = {{
      {0, 0, 0.45}, {0, 0, 0.25}, {-0.2, 0, 0.22}, {-0.25, 0.05, -0.05}, {-0.27, 0.1, -0.3},
      {0.2, 0, 0.22}, {0.25, 0.05, -0.05}, {0.27, 0.1, -0.3}, {-0.1, 0, -0.25}, {-0.1, 0.02, -0.7},
      {-0.1, 0, -1.15}, {0.1, 0, -0.25}, {0.1, 0.02, -0.7}, {0.1, 0, -1.15}, {0, 0, 0}}};
  for (int j = 0; j < core::kNumJoints; ++j) p.p_world_m[j] = at + offsets[j];
  return p;
}

EstimatedPerson estimate_of(const core::PersonPose& t, int id, const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  EstimatedPerson e;
  e.id = id;
  for (int j = 0; j < core::kNumJoints; ++j) {
    e.p_world_m[j] = t.p_world_m[j] + shift;
    e.valid[j] = true;
  }
  return e;
}

// Camera at the world origin looking along world +z (its frame is the world frame).
core::RigCamera simple_camera(core::BrownDistortion d = {}) {
  core::RigCamera c;
  c.name = "c0";
  c.calib.colour = {640, 480, 500, 500, 320, 240, d};
  c.T_world_colour = core::Isometry3::Identity();
  return c;
}

TEST(RunningStats, MatchesTwoPassAndMergesLikeOneStream) {
  core::Rng rng(3);
  RunningStats all, a, b;
  std::vector<double> xs;
  for (int i = 0; i < 1000; ++i) {
    const double x = 1e6 + rng.normal(0, 2);  // large offset: naive sum of squares would lose digits
    xs.push_back(x);
    all.add(x);
    (i < 300 ? a : b).add(x);
  }
  double mean = 0;
  for (double x : xs) mean += x;
  mean /= xs.size();
  double var = 0;
  for (double x : xs) var += (x - mean) * (x - mean);
  var /= xs.size();
  EXPECT_NEAR(all.mean(), mean, 1e-8);
  EXPECT_NEAR(all.variance(), var, 1e-6);
  a.merge(b);
  EXPECT_EQ(a.count(), 1000);
  EXPECT_NEAR(a.mean(), all.mean(), 1e-8);
  EXPECT_NEAR(a.stddev(), all.stddev(), 1e-7);
  EXPECT_EQ(a.min(), all.min());
  EXPECT_TRUE(std::isnan(RunningStats{}.mean()));
}

TEST(ReprojectionError, PixelDistanceByHand) {
  // Truth on the optical axis projects to the principal point; 0.1 m aside at 2 m is 25 px.
  const auto e = reprojection_error_px(simple_camera(), {0.1, 0, 2}, {0, 0, 2});
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 25.0, 1e-12);
}

TEST(ReprojectionError, IncludesLensDistortion) {
  // x = 0.05, r^2 = 0.0025, k1 = 0.1: u = 320 + 500 * 0.05 * (1 + 0.1 * 0.0025) = 345.00625.
  const auto e = reprojection_error_px(simple_camera({0.1, 0, 0, 0, 0}), {0.1, 0, 2}, {0, 0, 2});
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 25.00625, 1e-9);
}

TEST(ReprojectionError, UsesTheReferenceCameraPose) {
  core::RigCamera c = simple_camera();
  // Camera 3 m behind the origin along world -y, looking at +y; world x is image x.
  c.T_world_colour = core::look_at({0, -3, 0}, {0, 0, 0});
  const auto e = reprojection_error_px(c, {0.0, 0, 0.12}, {0, 0, 0});
  ASSERT_TRUE(e);
  EXPECT_NEAR(*e, 500 * 0.12 / 3.0, 1e-9);  // vertical offset at 3 m depth
}

TEST(ReprojectionError, UndefinedBehindCameraOrOutsideImage) {
  EXPECT_FALSE(reprojection_error_px(simple_camera(), {0, 0, -1}, {0, 0, 2}));
  EXPECT_FALSE(reprojection_error_px(simple_camera(), {0, 0, 2}, {0, 0, -1}));
  // Truth at x = 2 m, z = 2 m projects to u = 820 > 640.
  EXPECT_FALSE(reprojection_error_px(simple_camera(), {2, 0, 2}, {2, 0, 2}));
  EXPECT_TRUE(reprojection_error_px(simple_camera(), {2, 0, 2}, {2, 0, 2}, /*truth_inside_image=*/false));
}

TEST(Mpjpe, MeanOverValidJointsInMillimetres) {
  const core::PersonPose t = standing(1, {0, 0, 1.3});
  EstimatedPerson e = estimate_of(t, 5, {0.03, 0.04, 0});  // 50 mm everywhere
  e.p_world_m[core::index(core::Joint::Head)] += Eigen::Vector3d(0, 0, 0.1);  // head: |(30, 40, 100)| mm
  e.valid[core::index(core::Joint::LAnkle)] = false;
  const auto errors = joint_errors_mm(e, t);
  EXPECT_FALSE(errors[core::index(core::Joint::LAnkle)]);
  EXPECT_NEAR(*errors[core::index(core::Joint::RKnee)], 50.0, 1e-9);
  EXPECT_NEAR(*errors[core::index(core::Joint::Head)], std::sqrt(30.0 * 30 + 40 * 40 + 100 * 100), 1e-9);
  EXPECT_NEAR(*mpjpe_mm(e, t), (13 * 50.0 + std::sqrt(12500.0)) / 14.0, 1e-9);
  EstimatedPerson none;
  EXPECT_FALSE(mpjpe_mm(none, t));
}

TEST(Umeyama, RecoversASimilarityAndRejectsDegenerateInput) {
  core::Rng rng(9);
  std::vector<Eigen::Vector3d> from, to;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int i = 0; i < 10; ++i) {
    from.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    to.push_back(1.7 * R * from.back() + Eigen::Vector3d(3, -2, 1));
  }
  const auto sim = umeyama_similarity(from, to);
  ASSERT_TRUE(sim);
  EXPECT_NEAR(sim->scale, 1.7, 1e-10);
  EXPECT_LT((sim->R - R).norm(), 1e-10);
  EXPECT_LT((sim->t - Eigen::Vector3d(3, -2, 1)).norm(), 1e-10);

  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
  EXPECT_FALSE(umeyama_similarity(line, line));
  EXPECT_FALSE(umeyama_similarity(std::span(from).first(2), std::span(to).first(2)));
}

TEST(Umeyama, NeverReturnsAReflection) {
  std::vector<Eigen::Vector3d> from = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, to;
  for (const auto& p : from) to.emplace_back(-p.x(), p.y(), p.z());  // a mirror image
  const auto sim = umeyama_similarity(from, to);
  ASSERT_TRUE(sim);
  EXPECT_NEAR(sim->R.determinant(), 1.0, 1e-12);
}

// Property: PA-MPJPE is unchanged by any similarity applied to the estimate, MPJPE is not.
TEST(PaMpjpe, InvariantToASimilarityOfTheEstimate) {
  core::Rng rng(21);
  const core::PersonPose t = standing(1, {1, 2, 1.3});
  for (int trial = 0; trial < 50; ++trial) {
    EstimatedPerson e = estimate_of(t, 2);
    for (int j = 0; j < core::kNumJoints; ++j) {
      e.p_world_m[j] += Eigen::Vector3d(rng.normal(0, 0.03), rng.normal(0, 0.03), rng.normal(0, 0.03));
      e.valid[j] = !rng.bernoulli(0.2);
    }
    e.valid[0] = e.valid[1] = e.valid[8] = e.valid[11] = true;  // at least 4 non-coplanar joints
    const double before = *pa_mpjpe_mm(e, t);
    Similarity s;
    s.scale = rng.uniform(0.5, 2.0);
    s.R = Eigen::AngleAxisd(rng.uniform(-3, 3), Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized())
              .toRotationMatrix();
    s.t = Eigen::Vector3d(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    EstimatedPerson moved = e;
    for (auto& p : moved.p_world_m) p = s.apply(p);
    EXPECT_NEAR(*pa_mpjpe_mm(moved, t), before, 1e-6) << trial;
    EXPECT_LE(before, *mpjpe_mm(e, t) + 1e-9);  // alignment never makes the error worse
  }
  // An exact similarity of the truth aligns to zero.
  EstimatedPerson exact = estimate_of(t, 3);
  for (auto& p : exact.p_world_m) p = 0.8 * p + Eigen::Vector3d(0.5, 0, 0);
  EXPECT_NEAR(*pa_mpjpe_mm(exact, t), 0.0, 1e-9);
  EXPECT_GT(*mpjpe_mm(exact, t), 100.0);
}

TEST(MatchPeople, HungarianOnCentroidsWithGate) {
  const std::vector<core::PersonPose> truth = {standing(1, {0, 0, 1.3}), standing(2, {1, 0, 1.3})};
  std::vector<EstimatedPerson> est = {estimate_of(truth[1], 20, {0.1, 0, 0}), estimate_of(truth[0], 10, {0.45, 0, 0}),
                                      estimate_of(truth[0], 30, {5, 0, 0})};
  // Greedy on the closest pair (est 0 <-> truth 1 at 0.1 m) is also optimal here; est 2 is out of gate.
  auto m = match_people(truth, est, 0.5);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].truth_index, 0);
  EXPECT_EQ(m[0].estimate_index, 1);
  EXPECT_NEAR(m[0].distance_m, 0.45, 1e-12);
  EXPECT_EQ(m[1].estimate_index, 0);
  // The centroid falls back to the mean of valid joints when CHEST is missing.
  est[0].valid[core::index(core::Joint::Chest)] = false;
  EXPECT_TRUE(person_centroid_m(est[0]));
  EXPECT_FALSE(person_centroid_m(EstimatedPerson{}));
  EXPECT_EQ(match_people(truth, est, 0.3).size(), 1u);
}

TEST(PoseAccumulator, PckCoverageAndPerJointStatistics) {
  core::CameraRig rig;
  rig.cameras.push_back(simple_camera());
  rig.cameras[0].T_world_colour = core::look_at({0, -4, 1.3}, {0, 0, 1.3});
  PoseAccumulator acc(rig, 0);
  const std::vector<core::PersonPose> truth = {standing(1, {0, 0, 1.3}), standing(2, {2, 0, 1.3})};
  // Step 1: person 1 estimated with 30 mm error on all joints but two: 70 mm on r-wrist, 120 mm
  // on l-wrist, l-ankle missing; person 2 not estimated at all.
  EstimatedPerson e = estimate_of(truth[0], 7, {0.03, 0, 0});
  e.p_world_m[core::index(core::Joint::RWrist)] =
      truth[0].p_world_m[core::index(core::Joint::RWrist)] + Eigen::Vector3d(0.07, 0, 0);
  e.p_world_m[core::index(core::Joint::LWrist)] =
      truth[0].p_world_m[core::index(core::Joint::LWrist)] + Eigen::Vector3d(0.12, 0, 0);
  e.valid[core::index(core::Joint::LAnkle)] = false;
  const std::vector<EstimatedPerson> est = {e};
  const auto m = acc.add(0.0, truth, est);
  ASSERT_EQ(m.size(), 1u);
  const PoseSummary& s = acc.summary();
  EXPECT_EQ(s.overall.truth_count, 30);
  EXPECT_EQ(s.overall.covered_count, 14);
  EXPECT_DOUBLE_EQ(s.overall.coverage(), 14.0 / 30.0);
  EXPECT_DOUBLE_EQ(s.overall.pck(0), 12.0 / 30.0);  // <= 50 mm
  EXPECT_DOUBLE_EQ(s.overall.pck(1), 13.0 / 30.0);  // <= 100 mm
  EXPECT_NEAR(s.overall.error_mm.mean(), (12 * 30.0 + 70 + 120) / 14.0, 1e-9);
  EXPECT_NEAR(s.joints[core::index(core::Joint::LWrist)].error_mm.mean(), 120.0, 1e-9);
  EXPECT_EQ(s.joints[core::index(core::Joint::LAnkle)].covered_count, 0);
  EXPECT_EQ(s.joints[core::index(core::Joint::LAnkle)].truth_count, 2);
  EXPECT_EQ(s.matched_people, 1);
  EXPECT_EQ(s.truth_people, 2);
  // Reprojection: 30 mm sideways at 4 m depth seen by a 500 px lens = 3.75 px (on-axis joints).
  EXPECT_NEAR(s.joints[core::index(core::Joint::Chest)].reprojection_px.mean(), 500 * 0.03 / 4.0, 1e-9);
  EXPECT_EQ(acc.samples().size(), 14u);
  EXPECT_NEAR(acc.samples().back().nearest_camera_m, 4.0, 1e-9);  // chest is last, on the axis
  // Step 2: a perfect estimate of person 2 only.
  const std::vector<EstimatedPerson> est2 = {estimate_of(truth[1], 8)};
  acc.add(0.1, truth, est2);
  EXPECT_EQ(s.overall.truth_count, 60);
  EXPECT_EQ(s.overall.covered_count, 29);
  EXPECT_EQ(s.mpjpe_mm.count(), 2);
  EXPECT_NEAR(s.joints[core::index(core::Joint::Chest)].error_mm.mean(), 15.0, 1e-9);
  EXPECT_NEAR(s.joints[core::index(core::Joint::Chest)].error_mm.stddev(), 15.0, 1e-9);
}

// A Kinect v2 at `position` looking at `target`.
core::RigCamera kinect_at(const std::string& name, const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  core::RigCamera c;
  c.name = name;
  c.calib = core::kinect_v2_preset();
  c.T_world_colour = core::look_at(position, target);
  return c;
}

TEST(CameraView, APointIsInViewOnlyInsideBothImagesAndTheDepthRange) {
  const core::RigCamera cam = kinect_at("k", {0, -3, 1.3}, {0, 0, 1.3});
  const DepthRange kinect{0.5, 4.5};
  EXPECT_TRUE(in_camera_view(cam, {0, 0, 1.3}, kinect));
  EXPECT_FALSE(in_camera_view(cam, {0, -4, 1.3}, kinect));    // behind the camera
  EXPECT_FALSE(in_camera_view(cam, {0, 2, 1.3}, kinect));     // 5 m away: beyond 4.5 m
  EXPECT_TRUE(in_camera_view(cam, {0, 2, 1.3}, DepthRange{}));  // no range: any depth
  EXPECT_FALSE(in_camera_view(cam, {0, -2.7, 1.3}, kinect));  // 0.3 m: nearer than 0.5 m
  EXPECT_FALSE(in_camera_view(cam, {3, 0, 1.3}, kinect));     // 45 degrees aside: outside the 70-degree depth view
  EXPECT_FALSE(in_camera_view(cam, {0, 0, 1.3}, DepthRange{1.0, 0.0}));  // an empty range views nothing
}

TEST(CameraView, APersonIsInACamerasViewWhenMostOfItsJointsAre) {
  core::CameraRig rig;
  rig.cameras.push_back(kinect_at("front", {0, -3, 1.3}, {0, 0, 1.3}));
  rig.cameras.push_back(kinect_at("side", {3, 0, 1.3}, {0, 0, 1.3}));
  const std::vector<DepthRange> ranges = {{0.5, 4.5}, {0.5, 4.5}};
  EXPECT_EQ(cameras_viewing(rig, standing(1, {0, 0, 1.0}), ranges), 2);
  // Raised until only its knees and ankles (4 of 15 joints) are below the images' upper edge (a
  // Kinect's colour image sees about 27 degrees up: 2.8 m high at 3 m): in neither camera's view.
  EXPECT_EQ(cameras_viewing(rig, standing(2, {0, 0, 3.3}), ranges), 0);
  // The side camera moved back to 4.9 m: the person is beyond its 4.5 m range.
  core::CameraRig far = rig;
  far.cameras[1] = kinect_at("side", {4.9, 0, 1.3}, {0, 0, 1.3});
  EXPECT_EQ(cameras_viewing(far, standing(3, {0, 0, 1.0}), ranges), 1);
  EXPECT_EQ(cameras_viewing(far, standing(3, {0, 0, 1.0}), {}), 2);  // no ranges: any depth
  EXPECT_THROW(cameras_viewing(rig, standing(4, {0, 0, 1.0}), std::vector<DepthRange>(1)), std::logic_error);
}

TEST(PoseAccumulator, CoverageInTwoViewsCountsOnlyThePeopleTwoCamerasSee) {
  core::CameraRig rig;
  rig.cameras.push_back(kinect_at("front", {0, -3, 1.3}, {0, 0, 1.3}));
  rig.cameras.push_back(kinect_at("side", {3, 0, 1.3}, {0, 0, 1.3}));
  PoseEvalOptions options;
  options.depth_range_m = {{0.5, 4.5}, {0.5, 4.5}};
  PoseAccumulator acc(rig, 0, options);
  // Person 1 in the middle (both cameras), person 2 at (-2, 0.5): 5 m from the side camera.
  const std::vector<core::PersonPose> truth = {standing(1, {0, 0, 1.0}), standing(2, {-2.0, 0.5, 1.0})};
  ASSERT_EQ(cameras_viewing(rig, truth[0], options.depth_range_m), 2);
  ASSERT_EQ(cameras_viewing(rig, truth[1], options.depth_range_m), 1);
  // Only person 2 is estimated: the overall coverage is a half, the 2-view coverage nil.
  acc.add(0.0, truth, std::vector<EstimatedPerson>{estimate_of(truth[1], 9)});
  EXPECT_DOUBLE_EQ(acc.summary().overall.coverage(), 0.5);
  EXPECT_EQ(acc.summary().in_two_views.truth_count, 15);
  EXPECT_EQ(acc.summary().in_two_views.covered_count, 0);
  // Then only person 1, 20 mm off: the 2-view figures are person 1's alone.
  acc.add(0.1, truth, std::vector<EstimatedPerson>{estimate_of(truth[0], 7, {0.02, 0, 0})});
  EXPECT_EQ(acc.summary().in_two_views.truth_count, 30);
  EXPECT_EQ(acc.summary().in_two_views.covered_count, 15);
  EXPECT_DOUBLE_EQ(acc.summary().in_two_views.coverage(), 0.5);
  EXPECT_NEAR(acc.summary().in_two_views.error_mm.mean(), 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(acc.summary().in_two_views.pck(0), 0.5);
  EXPECT_THROW(PoseAccumulator(rig, 0, PoseEvalOptions{.depth_range_m = {{0.5, 4.5}}}), std::logic_error);
}

TEST(PoseEvaluation, KeepsOneAccumulatorPerMethod) {
  PoseEvaluation ev;
  const std::vector<core::PersonPose> truth = {standing(1, {0, 0, 1.3})};
  const std::vector<EstimatedPerson> good = {estimate_of(truth[0], 1, {0.01, 0, 0})};
  const std::vector<EstimatedPerson> bad = {estimate_of(truth[0], 1, {0.2, 0, 0})};
  ev.add(kMethodUkf, 0, truth, good);
  ev.add(kMethodMaf30, 0, truth, bad);
  ASSERT_TRUE(ev.find(kMethodUkf));
  EXPECT_NEAR(ev.find(kMethodUkf)->summary().overall.error_mm.mean(), 10.0, 1e-9);
  EXPECT_NEAR(ev.find(kMethodMaf30)->summary().overall.error_mm.mean(), 200.0, 1e-9);
  EXPECT_FALSE(ev.find(kMethodMaf40));
  EXPECT_THROW(PoseAccumulator(core::CameraRig{{simple_camera()}}, 3), core::InputError);
}

}  // namespace
}  // namespace mvskel::eval::metrics
