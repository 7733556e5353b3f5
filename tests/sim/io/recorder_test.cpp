#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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

// Fast stores the colour PNG uncompressed and run-length codes the EXRs: a larger folder with the
// same values. Every file reads back equal to the Compact folder's, and the bytes still do not
// depend on the writer threads.
TEST(Recorder, FastFilesHoldTheSameValuesAsCompactOnes) {
  const fs::path root = fs::temp_directory_path() / "mvskel_recorder_fast";
  fs::remove_all(root);
  const auto noisy = [](int camera, std::uint64_t frame) {
    SimulatedCapture c = make_capture(camera, frame, 0.033 * static_cast<double>(frame));
    cv::RNG rng(frame + 1);
    rng.fill(c.frame.colour_bgr, cv::RNG::NORMAL, 120, 6);
    rng.fill(c.frame.depth_m, cv::RNG::UNIFORM, 0.5f, 4.5f);
    c.frame.depth_m(cv::Rect(0, 0, 51, 10)).setTo(0.0f);
    c.truth.instance_colour(cv::Rect(20, 10, 30, 30)).setTo(2);
    return c;
  };
  const std::vector<std::pair<std::string, RecorderOptions>> runs = {
      {"compact", RecorderOptions{.writer_threads = 1}},
      {"fast1", RecorderOptions{.files = FileEncoding::Fast, .writer_threads = 1}},
      {"fast3", RecorderOptions{.files = FileEncoding::Fast, .writer_threads = 3}}};
  for (const auto& [name, options] : runs) {
    Recorder rec(root / name, {"k0", "k1"}, {{"name", "test"}}, options);
    for (std::uint64_t f = 0; f < 4; ++f) rec.write(noisy(static_cast<int>(f % 2), f / 2));
    rec.finish();
  }
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "compact")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), root / "compact");
    EXPECT_EQ(bytes(root / "fast1" / rel), bytes(root / "fast3" / rel)) << rel;
    const std::string ext = rel.extension().string();
    if (ext != ".png" && ext != ".exr") {
      EXPECT_EQ(bytes(root / "fast1" / rel), bytes(e.path())) << rel;  // index, truth, manifest
      continue;
    }
    const cv::Mat compact = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    const cv::Mat fast = cv::imread((root / "fast1" / rel).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(compact.empty()) << rel;
    ASSERT_EQ(fast.type(), compact.type()) << rel;
    ASSERT_EQ(fast.size(), compact.size()) << rel;
    EXPECT_EQ(cv::norm(fast, compact, cv::NORM_INF), 0.0) << rel;
    ++compared;
  }
  EXPECT_EQ(compared, 4u * 6u);
  const fs::path colour = "k0/colour/000000.png", depth = "k0/depth/000000.exr";
  EXPECT_GT(bytes(root / "fast1" / colour).size(), bytes(root / "compact" / colour).size());
  EXPECT_NE(bytes(root / "fast1" / depth), bytes(root / "compact" / depth));
  const core::RgbdFrame f = load_recorded_frame(read_frame_index(root / "fast3")[0]);
  EXPECT_EQ(cv::norm(f.colour_bgr, noisy(0, 0).frame.colour_bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(f.depth_m, noisy(0, 0).frame.depth_m, cv::NORM_INF), 0.0);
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
