// The Detector (backend + lifter): stamps, input checks, end to end on the ray-cast world.
#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "raycast_scene.hpp"

namespace mvskel::tracker::detector {
namespace {

using test::World;

World two_people() {
  core::RgbdFrame frame;
  frame.camera_index = 1;
  frame.camera_name = "kinect_b";
  frame.frame_index = 42;
  frame.stamp_s = 1.400;         // depth capture
  frame.colour_stamp_s = 1.4125; // colour capture (Kinect v2 does not trigger them together)
  return test::rendered(test::people_at(true, {{-0.5, 2.7}, {0.7, 3.1}}), frame);
}

DetectorSettings perfect_settings() {
  DetectorSettings s;
  s.simulated = *simulated_backend_preset("perfect");
  return s;
}

TEST(Detector, StampsTheColourCaptureTimeAndNamesTheCamera) {
  World w = two_people();
  TruthSlot d_truth;
  Detector d = make_simulated_detector(perfect_settings(), w.scene.camera, 1, d_truth.source());
  const core::Detection det = test::detect(d, d_truth, w.frame, w.truth);
  EXPECT_EQ(det.stamp_s, 1.4125);
  EXPECT_EQ(det.camera_index, 1);
  EXPECT_EQ(det.camera_name, "kinect_b");
  EXPECT_EQ(det.frame_index, 42u);
  ASSERT_EQ(det.skeletons.size(), 2u);
  for (const auto& sk : det.skeletons) {
    EXPECT_EQ(sk.valid_joints(), core::kNumJoints);
    EXPECT_FLOAT_EQ(sk.confidence, 1.0f);
  }
  // Lifted joints are near their GT joint (within the body's radius: they lie on the surface).
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j < core::kNumJoints; ++j)
      EXPECT_LT((det.skeletons[p].joints[j].p_camera_m - w.truth.people[p].p_colour_m[j]).norm(), 0.16);
}

TEST(Detector, DefaultPresetOnTheRayCastWorldKeepsMostJointsNearTheSurface) {
  World w = two_people();
  DetectorSettings s;  // openpose_like
  TruthSlot d_truth;
  Detector d = make_simulated_detector(s, w.scene.camera, 3, d_truth.source());
  int frames_with_both = 0, valid = 0, near = 0;
  for (int f = 0; f < 30; ++f) {
    w.frame.frame_index = w.truth.frame_index = f;
    const core::Detection det = test::detect(d, d_truth, w.frame, w.truth);
    frames_with_both += det.skeletons.size() >= 2;
    for (const auto& sk : det.skeletons)
      for (const auto& j : sk.joints) {
        if (!j.valid) continue;
        ++valid;
        double best = 1e9;
        for (const auto& person : w.truth.people)
          for (const auto& gt : person.p_colour_m) best = std::min(best, (j.p_camera_m - gt).norm());
        near += best < 0.25;
      }
  }
  EXPECT_GE(frames_with_both, 25);
  EXPECT_GT(valid, 30 * 2 * 10);
  EXPECT_GT(double(near) / valid, 0.9);
}

void expect_input_error(Detector& d, TruthSlot& slot, const core::RgbdFrame& f, const core::FrameTruth& t,
                        const std::string& what) {
  try {
    test::detect(d, slot, f, t);
    FAIL() << "accepted a frame with " << what;
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kinect_b"), std::string::npos) << e.what();
  }
}

TEST(Detector, InvalidInputsGiveErrorsNamingTheProblem) {
  const World w = two_people();
  TruthSlot d_truth;
  Detector d = make_simulated_detector(perfect_settings(), w.scene.camera, 1, d_truth.source());
  core::RgbdFrame f = w.frame;
  f.colour_bgr = cv::Mat();
  expect_input_error(d, d_truth, f, w.truth, "colour image is empty");
  f = w.frame;
  f.colour_bgr = cv::Mat(540, 960, CV_8UC1, cv::Scalar(0));
  expect_input_error(d, d_truth, f, w.truth, "expected CV_8UC3");
  f = w.frame;
  f.colour_bgr = cv::Mat(1080, 1920, CV_8UC3, cv::Scalar(0, 0, 0));
  expect_input_error(d, d_truth, f, w.truth, "colour camera's calibration is 960x540");
  f = w.frame;
  f.registered_depth_m = cv::Mat();
  expect_input_error(d, d_truth, f, w.truth, "registered depth image is empty");
  f = w.frame;
  f.registered_depth_m = cv::Mat(424, 512, CV_32FC1, cv::Scalar(1));
  expect_input_error(d, d_truth, f, w.truth, "registered depth image is 512x424");
  f = w.frame;
  f.registered_depth_m = cv::Mat(540, 960, CV_16UC1, cv::Scalar(1000));
  expect_input_error(d, d_truth, f, w.truth, "expected CV_32FC1");
  d_truth.post(nullptr);
  EXPECT_THROW(d.detect(w.frame), core::InputError);  // the simulated backend needs truth
}

TEST(Detector, OnlyTheSimulatedBackendIsBuiltHere) {
  DetectorSettings s;
  s.backend = "cnn";
  EXPECT_THROW(make_simulated_detector(s, test::qhd_camera(false), 1, test::no_truth()), core::InputError);
  EXPECT_THROW(Detector(nullptr, test::qhd_camera(false), LifterSettings{}), core::InputError);
}

TEST(Detector, SettingsSeedOverridesTheDefaultSeed) {
  World w = two_people();
  DetectorSettings s;
  s.simulated = *simulated_backend_preset("harsh");
  s.seed = 5;
  Detector a = make_simulated_detector(s, w.scene.camera, 1, test::truth_of(w.truth));
  Detector b = make_simulated_detector(s, w.scene.camera, 2, test::truth_of(w.truth));
  const core::Detection da = a.detect(w.frame), db = b.detect(w.frame);
  ASSERT_EQ(da.skeletons.size(), db.skeletons.size());
  for (std::size_t i = 0; i < da.skeletons.size(); ++i)
    for (int j = 0; j < core::kNumJoints; ++j)
      EXPECT_EQ(da.skeletons[i].joints[j].uv_px, db.skeletons[i].joints[j].uv_px);
}

}  // namespace
}  // namespace mvskel::tracker::detector
