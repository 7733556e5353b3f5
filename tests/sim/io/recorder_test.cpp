#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/core.hpp>

#include "mvskel/sim/io/recorder.hpp"

namespace mvskel::sim::io {
namespace fs = std::filesystem;

namespace {
SimulatedCapture make_capture(int camera, std::uint64_t frame, double stamp) {
  SimulatedCapture c;
  c.frame.camera_index = camera;
  c.frame.frame_index = frame;
  c.frame.stamp_s = stamp;
  c.frame.colour_stamp_s = stamp + 0.001;
  c.frame.colour_bgr = cv::Mat(54, 96, CV_8UC3, cv::Scalar(10, 20, 30 + frame));
  c.frame.depth_m = cv::Mat(42, 51, CV_32FC1, cv::Scalar(1.5 + 0.1 * frame));
  c.frame.registered_depth_m = cv::Mat(54, 96, CV_32FC1, cv::Scalar(2.0));
  c.truth.camera_index = camera;
  c.truth.frame_index = frame;
  c.truth.stamp_s = stamp;
  c.truth.instance_colour = cv::Mat::zeros(54, 96, CV_16UC1);
  c.truth.part_colour = cv::Mat::zeros(54, 96, CV_8UC1);
  return c;
}
}  // namespace

TEST(Recorder, WritesEveryFileAndReadsTheFramesBack) {
  const fs::path dir = fs::temp_directory_path() / "mvskel_recorder_test";
  fs::remove_all(dir);
  {
    Recorder rec(dir, {"k0", "k1"}, {{"name", "test"}});
    rec.write(make_capture(0, 0, 0.0));
    rec.write(make_capture(1, 0, 0.01));
    rec.write(make_capture(0, 1, 0.033));
    rec.finish();
  }
  EXPECT_TRUE(fs::exists(dir / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir / "k0/depth_mm/000001.png"));
  EXPECT_TRUE(fs::exists(dir / "k1/labels/000000_colour_instance.png"));
  const auto entries = read_frame_index(dir);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].camera_name, "k0");
  EXPECT_EQ(entries[2].frame_index, 1u);
  const core::RgbdFrame f = load_recorded_frame(entries[2]);
  EXPECT_EQ(f.colour_bgr.size(), cv::Size(96, 54));
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(3, 3), 1.6f);
  EXPECT_FLOAT_EQ(f.registered_depth_m.at<float>(3, 3), 2.0f);
  EXPECT_DOUBLE_EQ(f.colour_stamp_s, 0.034);
}

TEST(Recorder, ABadIndexLineIsAnErrorNamingTheLine) {
  const fs::path dir = fs::temp_directory_path() / "mvskel_recorder_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "frames.jsonl") << "{\"camera_index\": 0}\n{not json\n";
  try {
    read_frame_index(dir);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames.jsonl:1"), std::string::npos);
  }
}

}  // namespace mvskel::sim::io
