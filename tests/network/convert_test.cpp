// Core types through their network messages and back: exactly the same values, so that the
// network carries what the in-memory pipeline passes.
#include <gtest/gtest.h>

#include <cmath>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/network/convert.hpp"

namespace mvskel::network {
namespace {

core::Detection random_detection(core::Rng& rng) {
  core::Detection d;
  d.camera_index = 2;
  d.camera_name = "C2";
  d.frame_index = 123456789012ULL;
  d.stamp_s = 12.3456789012345678;
  d.skeletons.resize(3);
  for (auto& s : d.skeletons) {
    s.confidence = static_cast<float>(rng.uniform());
    for (auto& j : s.joints) {
      j.p_camera_m = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.5, 6)};
      j.uv_px = {rng.uniform(0, 960), rng.uniform(0, 540)};
      j.confidence = static_cast<float>(rng.uniform());
      j.valid = rng.bernoulli(0.7);
    }
  }
  return d;
}

TEST(Convert, DetectionsSurviveTheirMessageBitForBit) {
  core::Rng rng(5);
  SkeletonArrayOut out;
  for (int k = 0; k < 20; ++k) {
    const core::Detection d = random_detection(rng);
    const msg::SkeletonArray& m = out.build(d, 1.7e9 + k);
    EXPECT_EQ(m.capture_wall_s, 1.7e9 + k);
    EXPECT_STREQ(m.header.frame_id, "C2_color_optical_frame");
    const core::Detection back = detection_of(m, "t");
    ASSERT_EQ(back.skeletons.size(), d.skeletons.size());
    EXPECT_EQ(back.stamp_s, d.stamp_s);
    EXPECT_EQ(back.frame_index, d.frame_index);
    EXPECT_EQ(back.camera_name, d.camera_name);
    for (std::size_t s = 0; s < d.skeletons.size(); ++s) {
      EXPECT_EQ(back.skeletons[s].confidence, d.skeletons[s].confidence);
      for (int j = 0; j < core::kNumJoints; ++j) {
        EXPECT_EQ(back.skeletons[s].joints[j].p_camera_m, d.skeletons[s].joints[j].p_camera_m);
        EXPECT_EQ(back.skeletons[s].joints[j].uv_px, d.skeletons[s].joints[j].uv_px);
        EXPECT_EQ(back.skeletons[s].joints[j].confidence, d.skeletons[s].joints[j].confidence);
        EXPECT_EQ(back.skeletons[s].joints[j].valid, d.skeletons[s].joints[j].valid);
      }
    }
  }
}

TEST(Convert, JointCovarianceIsFilledForValidJointsOnly) {
  core::Rng rng(6);
  SkeletonArrayOut out;
  const core::Detection d = random_detection(rng);
  const msg::SkeletonArray& m =
      out.build(d, 0.0, [](const Eigen::Vector3d& p) { return Eigen::Matrix3d::Identity() * p.z(); });
  for (std::uint32_t s = 0; s < m.skeletons._length; ++s)
    for (int j = 0; j < core::kNumJoints; ++j) {
      const msg::Joint3D& mj = m.skeletons._buffer[s].joints[j];
      EXPECT_EQ(mj.covariance[0], mj.valid ? mj.z : 0.0);
      EXPECT_EQ(mj.covariance[1], 0.0);
    }
}

TEST(Convert, TracksSurviveTheirMessageBitForBit) {
  core::io::TrackFrame f;
  f.stamp_s = 3.14159265358979;
  f.camera_index = 1;
  f.frame_index = 77;
  core::Rng rng(7);
  for (int t = 0; t < 3; ++t) {
    core::TrackEstimate e;
    e.id = 10 + t;
    e.stamp_s = f.stamp_s;
    e.created_s = 1.0 / 3.0;
    e.last_seen_s = 2.0 / 3.0;
    e.detections = 17;
    e.validated = t != 1;
    e.centroid_xy_m = {rng.normal(), rng.normal()};
    e.centroid_v_xy_mps = {rng.normal(), rng.normal()};
    for (auto& j : e.joints) {
      j.present = rng.bernoulli(0.8);
      j.p_world_m = {rng.normal(), rng.normal(), rng.normal()};
      j.v_world_mps = {rng.normal(), rng.normal(), rng.normal()};
      j.cov_p_m2 = Eigen::Matrix3d::Random();
      j.confidence = rng.uniform();
      j.last_seen_s = rng.uniform();
    }
    e.baselines.resize(2);
    e.baselines[0].window = 30;
    e.baselines[1].window = 40;
    for (auto& b : e.baselines)
      for (auto& j : b.joints) {
        j.present = rng.bernoulli(0.5);
        j.p_world_m = {rng.normal(), rng.normal(), rng.normal()};
        j.samples = static_cast<int>(rng.below(40));
      }
    f.tracks.push_back(e);
  }
  SkeletonTrackArrayOut out;
  const core::io::TrackFrame back = track_frame_of(out.build(f, 5.0), "t");
  // The JSON-lines form is written from every field with round-trip precision: equal lines, equal frames.
  EXPECT_EQ(core::io::format_track_line(back), core::io::format_track_line(f));
  EXPECT_EQ(back.tracks[2].joints[4].cov_p_m2, f.tracks[2].joints[4].cov_p_m2);
}

TEST(Convert, FrameTruthAndItsLabelImagesSurvive) {
  core::FrameTruth t;
  t.camera_index = 3;
  t.frame_index = 9;
  t.stamp_s = 0.1 + 0.2;
  t.instance_colour = cv::Mat(54, 96, CV_16UC1);
  t.part_colour = cv::Mat(54, 96, CV_8UC1);
  cv::randu(t.instance_colour, 0, 5);
  cv::randu(t.part_colour, 0, 17);
  core::PersonView v;
  v.person_id = 4;
  for (int j = 0; j < core::kNumJoints; ++j) {
    v.p_world_m[j] = {0.1 * j, 1.0 / (j + 1), 3.0};
    v.p_colour_m[j] = {0.3 * j, 0.7, 2.5};
    v.uv_colour_px[j] = {10.25 * j, 3.5};
    v.uv_depth_px[j] = {7.75 * j, 1.5};
    v.visibility[j] = static_cast<core::Visibility>(j % 4);
  }
  v.mask_area_px = 321;
  t.people = {v};
  FrameTruthOut out;
  const core::FrameTruth back = frame_truth_of(out.build(t, "C3_color_optical_frame"), "t");
  EXPECT_EQ(back.stamp_s, t.stamp_s);
  EXPECT_EQ(back.frame_index, 9u);
  ASSERT_EQ(back.people.size(), 1u);
  EXPECT_EQ(back.people[0].p_world_m, v.p_world_m);
  EXPECT_EQ(back.people[0].uv_depth_px, v.uv_depth_px);
  EXPECT_EQ(back.people[0].visibility, v.visibility);
  EXPECT_EQ(back.people[0].mask_area_px, 321);
  EXPECT_EQ(cv::countNonZero(back.instance_colour != t.instance_colour), 0);
  EXPECT_EQ(cv::countNonZero(back.part_colour != t.part_colour), 0);
}

TEST(Convert, ImagesKeepTheirPixelsAndRefuseBadSizes) {
  cv::Mat depth(4, 6, CV_32FC1);
  cv::randu(depth, 0.5f, 4.0f);
  ImageOut out;
  msg::Image m = out.build(depth, 1.0, "f");
  EXPECT_STREQ(m.encoding, "32FC1");
  EXPECT_EQ(m.step, 24u);
  EXPECT_EQ(cv::countNonZero(image_of(m, "t") != depth), 0);
  m.data._length -= 4;
  EXPECT_THROW(image_of(m, "t"), core::InputError);
  cv::Mat rgb(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
  msg::Image c = out.build(rgb, 1.0, "f");
  static char rgb8[] = "rgb8";
  c.encoding = rgb8;
  EXPECT_EQ(image_of(c, "t").at<cv::Vec3b>(0, 0), cv::Vec3b(3, 2, 1));
}

TEST(Convert, NonFiniteMessagesAreInputErrorsNamingTheTopic) {
  core::Rng rng(8);
  SkeletonArrayOut out;
  core::Detection d = random_detection(rng);
  d.skeletons[1].joints[3].p_camera_m.x() = std::nan("");
  try {
    detection_of(out.build(d, 0.0), "rt/mvskel/C2/skeletons");
    FAIL() << "accepted a NaN coordinate";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().file, "rt/mvskel/C2/skeletons");
  }
  d = random_detection(rng);
  d.stamp_s = INFINITY;
  EXPECT_THROW(detection_of(out.build(d, 0.0), "t"), core::InputError);
}

TEST(Convert, RosTimeRoundsToTheNearestNanosecond) {
  for (double t : {0.0, 1.0, 1.4999999996, 1.9999999996, 12.3456789012, 3599.999999999}) {
    const msg::Time r = ros_time(t);
    EXPECT_LT(r.nanosec, 1000000000u);
    EXPECT_NEAR(seconds(r), t, 0.51e-9) << t;
  }
  EXPECT_EQ(ros_time(1.9999999996).sec, 2);
  EXPECT_EQ(ros_time(1.9999999996).nanosec, 0u);
}

TEST(Convert, CameraInfoCarriesTheIntrinsics) {
  core::PinholeCamera c;
  c.width_px = 960;
  c.height_px = 540;
  c.fx_px = 529.5;
  c.fy_px = 530.25;
  c.cx_px = 477.1;
  c.cy_px = 269.9;
  c.distortion = {0.01, -0.02, 0.001, 0.002, 0.003};
  CameraInfoOut out;
  const core::PinholeCamera back = camera_of(out.build(c, 2.0, "C0_color_optical_frame"));
  EXPECT_EQ(back.fx_px, c.fx_px);
  EXPECT_EQ(back.cy_px, c.cy_px);
  EXPECT_EQ(back.distortion.k3, c.distortion.k3);
  EXPECT_EQ(back.width_px, 960);
}

}  // namespace
}  // namespace mvskel::network
