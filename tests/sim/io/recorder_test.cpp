#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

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

// Writer threads encode captures in parallel; the folder is the same, file by file and byte for
// byte, as one written on the caller's thread (index lines in write() order).
TEST(Recorder, WriterThreadsWriteTheSameBytes) {
  const fs::path root = fs::temp_directory_path() / "mvskel_recorder_threads";
  fs::remove_all(root);
  for (int threads : {1, 3}) {
    Recorder rec(root / std::to_string(threads), {"k0", "k1"}, {{"name", "test"}},
                 RecorderOptions{.writer_threads = threads});
    for (std::uint64_t f = 0; f < 8; ++f) rec.write(make_capture(static_cast<int>(f % 2), f / 2, 0.0167 * f));
    rec.finish();
    EXPECT_EQ(rec.written(), 8u);
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root / "1"))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root / "1"));
  ASSERT_EQ(files.size(), 3u + 8u * 6u);  // manifest, index, truth; colour, 2 depth, registered, 2 labels each
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const fs::path& f : files) EXPECT_EQ(bytes(root / "1" / f), bytes(root / "3" / f)) << f;
  const auto entries = read_frame_index(root / "3");
  ASSERT_EQ(entries.size(), 8u);
  for (std::size_t i = 0; i < entries.size(); ++i) EXPECT_EQ(entries[i].frame_index, i / 2);
  fs::remove_all(root);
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
