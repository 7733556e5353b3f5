// The simulated 2D backend's error model: each effect at the rate its parameter gives.
#include <gtest/gtest.h>

#include <cmath>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"
#include "raycast_scene.hpp"

namespace mvskel::tracker::detector {
namespace {

// A frame of the given size with one synthetic person: joints on a vertical line of `height_px`
// pixels centred in the image, left and right joints 0.2 * height apart, all visible.
struct Synthetic {
  core::RgbdFrame frame;
  core::FrameTruth truth;
};

core::PersonView standing(int id, double centre_u, double top_v, double height_px,
                          core::Visibility vis = core::Visibility::Visible) {
  static constexpr double kRows[core::kNumJoints] = {0.05, 0.15, 0.2,  0.35, 0.5,  0.2,  0.35, 0.5,
                                                     0.5,  0.75, 0.95, 0.5,  0.75, 0.95, 0.3};
  core::PersonView v;
  v.person_id = id;
  for (int j = 0; j < core::kNumJoints; ++j) {
    const core::Joint joint = static_cast<core::Joint>(j);
    const double side = core::mirror(joint) == joint ? 0.0
                        : (j >= core::index(core::Joint::LShoulder) && j <= core::index(core::Joint::LWrist)) ||
                                (j >= core::index(core::Joint::LHip) && j <= core::index(core::Joint::LAnkle))
                            ? 0.1
                            : -0.1;
    v.uv_colour_px[j] = {centre_u + side * height_px, top_v + kRows[j] * height_px};
    v.p_colour_m[j] = {0, 0, 3.0};
    v.visibility[j] = vis;
  }
  v.mask_area_px = static_cast<int>(0.25 * height_px * height_px);
  return v;
}

Synthetic synthetic(std::uint64_t frame_index, std::vector<core::PersonView> people, int width = 1920,
                    int height = 1080) {
  Synthetic s;
  s.frame.camera_index = 2;
  s.frame.frame_index = frame_index;
  // The backend reads only the colour image's size: one shared image per size keeps the
  // statistical tests from filling megabytes per frame.
  static cv::Mat full(1080, 1920, CV_8UC3, cv::Scalar(0, 0, 0)), half(540, 960, CV_8UC3, cv::Scalar(0, 0, 0));
  s.frame.colour_bgr = width == 1920 && height == 1080 ? full
                       : width == 960 && height == 540 ? half
                                                       : cv::Mat(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  s.truth.camera_index = 2;
  s.truth.frame_index = frame_index;
  s.truth.people = std::move(people);
  return s;
}

// Only jitter: no misses, swaps, false positives or confidence cut.
SimulatedBackendParams jitter_only() {
  SimulatedBackendParams p = *simulated_backend_preset("openpose_like");
  p.miss_visible = 0;
  p.swap_arms_probability = p.swap_legs_probability = 0;
  p.false_positives_per_frame = 0;
  p.min_reported_confidence = 0;
  p.confidence_error_slope = 0;
  p.confidence_noise = 0;
  p.emit_chest = true;
  return p;
}

TEST(SimulatedBackend, PerfectPresetReportsExactlyTheVisibleJointsWithConfidenceOne) {
  core::PersonView a = standing(0, 600, 100, 500), b = standing(1, 1300, 200, 400);
  a.visibility[core::index(core::Joint::LWrist)] = core::Visibility::OccludedByOther;
  a.visibility[core::index(core::Joint::RAnkle)] = core::Visibility::SelfOccluded;
  b.visibility[core::index(core::Joint::Head)] = core::Visibility::OutOfView;
  auto s = synthetic(5, {a, b});
  TruthSlot backend_truth;
  SimulatedBackend backend(*simulated_backend_preset("perfect"), 9, backend_truth.source());
  for (int rep = 0; rep < 20; ++rep) {
    s.frame.frame_index = s.truth.frame_index = rep;
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    ASSERT_EQ(out.size(), 2u);
    for (int p = 0; p < 2; ++p)
      for (int j = 0; j < core::kNumJoints; ++j) {
        const core::PersonView& gt = s.truth.people[p];
        if (gt.visibility[j] == core::Visibility::Visible) {
          EXPECT_EQ(out[p].uv_px[j], gt.uv_colour_px[j]);
          EXPECT_EQ(out[p].confidence[j], 1.0f);
        } else {
          EXPECT_EQ(out[p].confidence[j], 0.0f);
        }
      }
  }
}

TEST(SimulatedBackend, JitterStandardDeviationScalesWithThePersonsImageSize) {
  const SimulatedBackendParams p = jitter_only();
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 3, backend_truth.source());
  for (double height : {200.0, 400.0, 800.0}) {
    double sum2_head = 0, sum2_wrist = 0;
    const int n = 3000;
    for (int f = 0; f < n; ++f) {
      const auto s = synthetic(f, {standing(0, 960, 100, height)});
      const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
      ASSERT_EQ(out.size(), 1u);
      sum2_head += (out[0].uv_px[core::index(core::Joint::Head)] -
                    s.truth.people[0].uv_colour_px[core::index(core::Joint::Head)])
                       .squaredNorm();
      sum2_wrist += (out[0].uv_px[core::index(core::Joint::RWrist)] -
                     s.truth.people[0].uv_colour_px[core::index(core::Joint::RWrist)])
                        .squaredNorm();
    }
    // Per axis: E|e|^2 = 2 sigma^2. The scale is the joints' bounding box's larger side: from the
    // head (0.05 h) to the ankles (0.95 h).
    const double scale = 0.9 * height;
    const double sigma_head = std::sqrt(sum2_head / (2 * n)), sigma_wrist = std::sqrt(sum2_wrist / (2 * n));
    EXPECT_NEAR(sigma_head, p.jitter_sigma_fraction * scale * p.joint_sigma_factor[core::index(core::Joint::Head)],
                0.04 * p.jitter_sigma_fraction * scale);
    EXPECT_NEAR(sigma_wrist, p.jitter_sigma_fraction * scale * p.joint_sigma_factor[core::index(core::Joint::RWrist)],
                0.08 * p.jitter_sigma_fraction * scale);
    EXPECT_GT(sigma_wrist, 1.5 * sigma_head);  // wrists are worse
  }
}

// A binomial rate within 4.5 standard deviations.
void expect_rate(int hits, int n, double p, const char* what) {
  const double tol = 4.5 * std::sqrt(p * (1 - p) / n) + 1e-9;
  EXPECT_NEAR(double(hits) / n, p, tol) << what;
}

TEST(SimulatedBackend, MissRatesMatchTheirParametersPerVisibility) {
  SimulatedBackendParams p = jitter_only();
  p.miss_visible = 0.1;
  p.miss_self_occluded = 0.3;
  p.miss_occluded = 0.6;
  p.miss_out_of_view = 0.8;
  p.snap_to_occluder = 0;
  p.min_joints_in_view = 1;
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 4, backend_truth.source());
  core::PersonView v = standing(0, 960, 100, 600);
  const core::Visibility pattern[] = {core::Visibility::Visible, core::Visibility::SelfOccluded,
                                      core::Visibility::OccludedByOther, core::Visibility::OutOfView};
  for (int j = 0; j < core::kNumJoints; ++j) v.visibility[j] = pattern[j % 4];
  int missed[4] = {0, 0, 0, 0}, total[4] = {0, 0, 0, 0};
  for (int f = 0; f < 3000; ++f) {
    const auto s = synthetic(f, {v});
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    ASSERT_EQ(out.size(), 1u);
    for (int j = 0; j < core::kNumJoints; ++j) {
      ++total[j % 4];
      missed[j % 4] += out[0].confidence[j] == 0 ? 1 : 0;
    }
  }
  expect_rate(missed[0], total[0], 0.1, "visible");
  expect_rate(missed[1], total[1], 0.3, "self-occluded");
  expect_rate(missed[2], total[2], 0.6, "occluded");
  expect_rate(missed[3], total[3], 0.8, "out of view");
}

TEST(SimulatedBackend, LeftRightSwapsHappenAtTheirRatePerLimbPair) {
  SimulatedBackendParams p = jitter_only();
  p.jitter_sigma_fraction = 0;
  p.swap_arms_probability = 0.2;
  p.swap_legs_probability = 0.05;
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 5, backend_truth.source());
  int arms = 0, legs = 0;
  const int n = 4000;
  for (int f = 0; f < n; ++f) {
    const auto s = synthetic(f, {standing(0, 960, 100, 600)});
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    const core::PersonView& gt = s.truth.people[0];
    const bool arm =
        out[0].uv_px[core::index(core::Joint::RWrist)] == gt.uv_colour_px[core::index(core::Joint::LWrist)];
    // A swap takes the whole chain.
    EXPECT_EQ(
        arm, out[0].uv_px[core::index(core::Joint::RShoulder)] == gt.uv_colour_px[core::index(core::Joint::LShoulder)]);
    EXPECT_EQ(arm, out[0].uv_px[core::index(core::Joint::LElbow)] == gt.uv_colour_px[core::index(core::Joint::RElbow)]);
    const bool leg = out[0].uv_px[core::index(core::Joint::LKnee)] == gt.uv_colour_px[core::index(core::Joint::RKnee)];
    EXPECT_EQ(leg, out[0].uv_px[core::index(core::Joint::RHip)] == gt.uv_colour_px[core::index(core::Joint::LHip)]);
    arms += arm;
    legs += leg;
  }
  expect_rate(arms, n, 0.2, "arms");
  expect_rate(legs, n, 0.05, "legs");
}

TEST(SimulatedBackend, ConfidenceFallsWithErrorAndWithOcclusion) {
  SimulatedBackendParams p = *simulated_backend_preset("openpose_like");
  p.miss_visible = p.miss_occluded = 0;
  p.snap_to_occluder = 0;
  p.false_positives_per_frame = 0;
  p.min_reported_confidence = 0;
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 6, backend_truth.source());
  core::PersonView v = standing(0, 960, 100, 600);
  v.visibility[core::index(core::Joint::LKnee)] = core::Visibility::OccludedByOther;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, occluded = 0, visible = 0;
  int n = 0;
  for (int f = 0; f < 2000; ++f) {
    const auto s = synthetic(f, {v});
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    const int j = core::index(core::Joint::RKnee);
    const double e = (out[0].uv_px[j] - v.uv_colour_px[j]).norm(), c = out[0].confidence[j];
    sx += e, sy += c, sxx += e * e, syy += c * c, sxy += e * c, ++n;
    visible += c;
    occluded += out[0].confidence[core::index(core::Joint::LKnee)];
  }
  const double corr = (sxy / n - sx / n * sy / n) / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(corr, -0.3);
  EXPECT_LT(occluded / n, visible / n - 0.2);
}

TEST(SimulatedBackend, SmallPeopleBelowTheMaskAreaAreMissed) {
  SimulatedBackendParams p = jitter_only();
  p.min_mask_area_px_at_1080p = 5000;
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 7, backend_truth.source());
  core::PersonView big = standing(0, 500, 100, 400), small = standing(1, 1500, 100, 400);
  big.mask_area_px = 5001;
  small.mask_area_px = 4999;
  auto s = synthetic(1, {big, small});
  const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].uv_px[0].x(), 500, 30);
  // At 960x540 the threshold is a quarter of the area.
  big.mask_area_px = 1251;
  small.mask_area_px = 1249;
  auto half = synthetic(1, {big, small}, 960, 540);
  EXPECT_EQ(test::detect(backend, backend_truth, half.frame, half.truth).size(), 1u);
}

TEST(SimulatedBackend, FalsePositivePeopleAppearAtTheirRate) {
  SimulatedBackendParams p = jitter_only();
  p.false_positives_per_frame = 0.4;
  p.ghost_fraction = 0.5;
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 8, backend_truth.source());
  int extra = 0;
  const int n = 4000;
  for (int f = 0; f < n; ++f) {
    const auto s = synthetic(f, {standing(0, 960, 100, 600)});
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    extra += static_cast<int>(out.size()) - 1;
    for (const auto& sk : out)
      for (int j = 0; j < core::kNumJoints; ++j) {
        if (sk.confidence[j] == 0) continue;
        EXPECT_TRUE(sk.uv_px[j].x() >= 0 && sk.uv_px[j].x() <= 1919 && sk.uv_px[j].y() >= 0 && sk.uv_px[j].y() <= 1079);
      }
  }
  // Poisson(0.4) people per frame, less the few with no joint drawn (0.3^15 for a background one).
  EXPECT_NEAR(double(extra) / n, 0.4, 4.5 * std::sqrt(0.4 / n));
}

TEST(SimulatedBackend, SnapsAnOccludedJointToTheOccludersNearestSimilarPart) {
  // Person 0's right wrist is behind person 1: a torso pixel is nearer, but a wrist snaps to
  // a forearm or hand only, so it lands on person 1's forearm patch.
  core::PersonView victim = standing(0, 900, 100, 600);
  const int w = core::index(core::Joint::RWrist);
  victim.visibility[w] = core::Visibility::OccludedByOther;
  auto s = synthetic(1, {victim});
  s.truth.instance_colour = cv::Mat(1080, 1920, CV_16UC1, cv::Scalar(0));
  s.truth.part_colour = cv::Mat(1080, 1920, CV_8UC1, cv::Scalar(0));
  const Eigen::Vector2d gt = victim.uv_colour_px[w];
  const cv::Rect torso(int(gt.x()) - 10, int(gt.y()) - 10, 20, 20), forearm(int(gt.x()) + 30, int(gt.y()) - 5, 10, 10);
  s.truth.instance_colour(torso).setTo(2);
  s.truth.part_colour(torso).setTo(static_cast<int>(core::BodyPart::Torso));
  s.truth.instance_colour(forearm).setTo(2);
  s.truth.part_colour(forearm).setTo(static_cast<int>(core::BodyPart::LForearm));
  SimulatedBackendParams p = jitter_only();
  p.jitter_sigma_fraction = 0;
  p.snap_to_occluder = 0.5;
  p.miss_occluded = 1.0;  // not snapped: missed
  TruthSlot backend_truth;
  SimulatedBackend backend(p, 10, backend_truth.source());
  int snapped = 0;
  const int n = 2000;
  for (int f = 0; f < n; ++f) {
    s.frame.frame_index = s.truth.frame_index = f;
    const auto out = test::detect(backend, backend_truth, s.frame, s.truth);
    if (out[0].confidence[w] == 0) continue;
    ++snapped;
    EXPECT_EQ(out[0].uv_px[w], Eigen::Vector2d(forearm.x, std::lround(gt.y()))) << "nearest forearm pixel";
    EXPECT_FLOAT_EQ(out[0].confidence[w], static_cast<float>(p.confidence_visible)) << "a confident mistake";
  }
  expect_rate(snapped, n, 0.5, "snapped");
}

TEST(SimulatedBackend, SameSeedSameOutputAndStreamsDifferPerSeedCameraAndFrame) {
  const auto p = *simulated_backend_preset("harsh");
  const auto s = synthetic(7, {standing(0, 600, 100, 500), standing(1, 1300, 200, 400)});
  const auto run = [&](std::uint64_t seed, const Synthetic& in) {
    return SimulatedBackend(p, seed, test::truth_of(in.truth)).detect(in.frame);
  };
  const auto same = [](const std::vector<Skeleton2D>& a, const std::vector<Skeleton2D>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].uv_px != b[i].uv_px || a[i].confidence != b[i].confidence || a[i].score != b[i].score) return false;
    return true;
  };
  EXPECT_TRUE(same(run(1, s), run(1, s)));
  EXPECT_FALSE(same(run(1, s), run(2, s)));
  auto other_frame = s;
  other_frame.frame.frame_index = other_frame.truth.frame_index = 8;
  EXPECT_FALSE(same(run(1, s), run(1, other_frame)));
  auto other_camera = s;
  other_camera.frame.camera_index = other_camera.truth.camera_index = 3;
  EXPECT_FALSE(same(run(1, s), run(1, other_camera)));
  // A person's errors do not depend on who else is in the frame.
  const auto alone = synthetic(7, {standing(1, 1300, 200, 400)});
  auto p_no_fp = p;
  p_no_fp.false_positives_per_frame = 0;
  p_no_fp.person_miss_probability = 0;
  const auto both_out = SimulatedBackend(p_no_fp, 1, test::truth_of(s.truth)).detect(s.frame);
  const auto alone_out = SimulatedBackend(p_no_fp, 1, test::truth_of(alone.truth)).detect(alone.frame);
  ASSERT_EQ(both_out.size(), 2u);
  ASSERT_EQ(alone_out.size(), 1u);
  EXPECT_EQ(both_out[1].uv_px, alone_out[0].uv_px);
}

TEST(SimulatedBackend, RefusesMissingOrMismatchedTruth) {
  auto s = synthetic(1, {standing(0, 600, 100, 500)});
  TruthSlot backend_truth;
  SimulatedBackend backend(*simulated_backend_preset("openpose_like"), 1, backend_truth.source());
  try {
    backend.detect(s.frame);  // nothing posted
    FAIL() << "null truth accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no ground truth"), std::string::npos) << e.what();
  }
  s.truth.frame_index = 2;
  EXPECT_THROW(test::detect(backend, backend_truth, s.frame, s.truth), core::InputError);
  s.truth.frame_index = 1;
  s.truth.instance_colour = cv::Mat(540, 960, CV_16UC1, cv::Scalar(0));
  EXPECT_THROW(test::detect(backend, backend_truth, s.frame, s.truth), core::InputError);
}

TEST(SimulatedBackend, RefusesParametersOutOfRange) {
  auto p = *simulated_backend_preset("openpose_like");
  p.miss_visible = 1.2;
  EXPECT_THROW(SimulatedBackend(p, 1, test::no_truth()), core::InputError);
  p = *simulated_backend_preset("openpose_like");
  p.fp_confidence_min = 0.9;
  p.fp_confidence_max = 0.2;
  EXPECT_THROW(SimulatedBackend(p, 1, test::no_truth()), core::InputError);
  EXPECT_THROW(SimulatedBackend(*simulated_backend_preset("openpose_like"), 1, nullptr), core::InputError);
  EXPECT_FALSE(simulated_backend_preset("openpose"));
  for (const auto& name : simulated_backend_preset_names()) EXPECT_NO_THROW(validate(*simulated_backend_preset(name)));
}

TEST(SimulatedBackend, OnTheRayCastWorldPerfectReportsExactlyTheUnoccludedJoints) {
  // Person 1 stands in front of person 0: the label images flag person 0's hidden joints, and
  // the perfect preset reports exactly the others.
  test::RaycastScene scene;
  scene.camera = test::qhd_camera(false);
  scene.add_person(0, -0.2, 3.2);
  scene.add_person(1, 0.1, 2.4);
  core::RgbdFrame frame;
  core::FrameTruth truth;
  frame.camera_index = 0;
  scene.render(frame, truth);
  int occluded = 0;
  for (auto v : truth.people[0].visibility) occluded += v == core::Visibility::OccludedByOther;
  EXPECT_GE(occluded, 5);
  TruthSlot perfect_truth;
  SimulatedBackend perfect(*simulated_backend_preset("perfect"), 1, perfect_truth.source());
  const auto out = test::detect(perfect, perfect_truth, frame, truth);
  ASSERT_EQ(out.size(), 2u);
  for (int j = 0; j < core::kNumJoints; ++j)
    EXPECT_EQ(out[0].confidence[j] > 0, truth.people[0].visibility[j] == core::Visibility::Visible);
}

}  // namespace
}  // namespace mvskel::tracker::detector
