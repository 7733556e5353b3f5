#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/sim/io/image_io.hpp"

namespace mvskel::sim::io {
namespace fs = std::filesystem;

namespace {
fs::path tmp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mvskel_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
cv::Mat ramp_depth() {
  cv::Mat d(424, 512, CV_32FC1);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) d.at<float>(v, u) = 0.5f + 0.001f * static_cast<float>(u + v);
  d.at<float>(10, 10) = 0.0f;
  return d;
}
std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(DepthExr, RoundTripIsExactAndDeterministic) {
  const fs::path d = tmp_dir("exr");
  const cv::Mat depth = ramp_depth();
  write_depth_exr(d / "a.exr", depth);
  write_depth_exr(d / "b.exr", depth);
  const cv::Mat back = read_depth_exr(d / "a.exr");
  ASSERT_EQ(back.size(), depth.size());
  EXPECT_EQ(cv::norm(back, depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(bytes(d / "a.exr"), bytes(d / "b.exr"));
}

// OpenCV is what most users read the files with: cv::imread must see float metres, not the
// all-zero image it returns for a channel it does not map (such as Z).
TEST(DepthExr, OpenCvImreadReadsFloatMetres) {
  const fs::path d = tmp_dir("exr_opencv");
  const cv::Mat depth = ramp_depth();
  write_depth_exr(d / "a.exr", depth);
  const cv::Mat read = cv::imread((d / "a.exr").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(read.empty());
  ASSERT_EQ(read.type(), CV_32FC1);
  ASSERT_EQ(read.size(), depth.size());
  EXPECT_EQ(cv::norm(read, depth, cv::NORM_INF), 0.0);
  EXPECT_FLOAT_EQ(read.at<float>(423, 511), 0.5f + 0.001f * (423 + 511));
  EXPECT_EQ(read.at<float>(10, 10), 0.0f);  // no return stays 0
}

// Every compression the recorder may use is lossless: the floats read back bit for bit, through
// OpenEXR (read_depth_exr) and through OpenCV, and each gives the same bytes for the same image.
TEST(DepthExr, EveryCompressionReadsBackExactly) {
  const fs::path d = tmp_dir("exr_compressions");
  cv::Mat depth = ramp_depth();
  depth(cv::Rect(0, 200, 512, 100)).setTo(0.0f);  // a run of no returns, what RLE codes
  for (const auto c : {ExrCompression::None, ExrCompression::Rle, ExrCompression::Zip}) {
    write_depth_exr(d / "a.exr", depth, 1, c);
    write_depth_exr(d / "b.exr", depth, 1, c);
    EXPECT_EQ(bytes(d / "a.exr"), bytes(d / "b.exr"));
    EXPECT_EQ(cv::norm(read_depth_exr(d / "a.exr"), depth, cv::NORM_INF), 0.0) << static_cast<int>(c);
    const cv::Mat read = cv::imread((d / "a.exr").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(read.type(), CV_32FC1);
    EXPECT_EQ(cv::norm(read, depth, cv::NORM_INF), 0.0) << static_cast<int>(c);
  }
  // The compression is what the file says it is: uncompressed holds every float.
  write_depth_exr(d / "none.exr", depth, 1, ExrCompression::None);
  write_depth_exr(d / "zip.exr", depth, 1, ExrCompression::Zip);
  EXPECT_GT(bytes(d / "none.exr").size(), depth.total() * sizeof(float));
  EXPECT_LT(bytes(d / "zip.exr").size(), bytes(d / "none.exr").size());
}

TEST(DepthExr, MissingOrCorruptFileNamesIt) {
  const fs::path d = tmp_dir("exr_bad");
  try {
    read_depth_exr(d / "nope.exr");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.exr"), std::string::npos);
  }
  std::ofstream(d / "junk.exr") << "not an exr";
  EXPECT_THROW(read_depth_exr(d / "junk.exr"), core::InputError);
}

TEST(DepthMm16, RoundsClampsAndKeepsNoReturnAtZero) {
  cv::Mat d(1, 5, CV_32FC1);
  d.at<float>(0) = 1.2344f;
  d.at<float>(1) = std::numeric_limits<float>::quiet_NaN();
  d.at<float>(2) = -1.0f;
  d.at<float>(3) = 100.0f;
  d.at<float>(4) = 0.0f;
  const cv::Mat mm = depth_to_mm16(d);
  EXPECT_EQ(mm.at<std::uint16_t>(0), 1234);
  EXPECT_EQ(mm.at<std::uint16_t>(1), 0);
  EXPECT_EQ(mm.at<std::uint16_t>(2), 0);
  EXPECT_EQ(mm.at<std::uint16_t>(3), 65535);
  EXPECT_EQ(mm.at<std::uint16_t>(4), 0);
  const fs::path dir = tmp_dir("png");
  core::io::write_png(dir / "d.png", mm);
  const cv::Mat back = read_image(dir / "d.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(back, mm, cv::NORM_INF), 0.0);
  EXPECT_NEAR(mm16_to_depth(back).at<float>(0), 1.234f, 1e-6);
}

}  // namespace mvskel::sim::io
