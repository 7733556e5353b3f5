// Letterboxing an image region into the network input and mapping back: a point drawn in the
// image must map back onto itself (property, seeded points), for the full frame, tiles and crops.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "detector/cnn/letterbox.hpp"
#include "mvskel/core/random.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

// Centroid of the bright pixels of a CV_8UC3 image (continuous coordinates: pixel centre + 0.5).
Eigen::Vector2d bright_centroid_continuous(const cv::Mat& img) {
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(grey, false);
  return {m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5};
}

void check_round_trip(cv::Size image_size, const cv::Rect& region, cv::Size input, int trials, std::uint64_t seed) {
  core::Rng rng(seed);
  const cv::Rect inside = region & cv::Rect(0, 0, image_size.width, image_size.height);
  for (int t = 0; t < trials; ++t) {
    const cv::Point2d c(rng.uniform(inside.x + 40, inside.x + inside.width - 40),
                        rng.uniform(inside.y + 40, inside.y + inside.height - 40));
    cv::Mat image(image_size, CV_8UC3, cv::Scalar::all(0));
    // A disc (radius 15 px) drawn with sub-pixel centre, anti-aliased.
    cv::circle(image, cv::Point(int(std::lround(c.x * 16)), int(std::lround(c.y * 16))), 15 * 16,
               cv::Scalar::all(255), cv::FILLED, cv::LINE_AA, 4);
    InputWindow w;
    const cv::Mat in = letterbox(image, region, input, &w);
    ASSERT_EQ(in.size(), input);
    const Eigen::Vector2d back = to_image_px(w, bright_centroid_continuous(in));
    EXPECT_NEAR(back.x(), c.x, 0.5) << "trial " << t;
    EXPECT_NEAR(back.y(), c.y, 0.5) << "trial " << t;
  }
}

TEST(Letterbox, FullKinectFrameMapsBackOntoItself) {
  check_round_trip({1920, 1080}, {0, 0, 1920, 1080}, {256, 256}, 10, 1);
}

TEST(Letterbox, TileAndCropPartlyOutsideTheImageMapBackOntoThemselves) {
  check_round_trip({960, 540}, tiles_2x1({960, 540}, 0.1)[1], {256, 256}, 10, 2);
  check_round_trip({960, 540}, {700, 300, 400, 400}, {385, 385}, 10, 3);  // crop past the corner
}

TEST(Letterbox, KeepsTheAspectRatioWithCentredBars) {
  InputWindow w;
  const cv::Mat img(540, 960, CV_8UC3, cv::Scalar::all(200));
  const cv::Mat in = letterbox(img, {0, 0, 960, 540}, {256, 256}, &w);
  EXPECT_DOUBLE_EQ(w.scale.x(), 256.0 / 960);
  EXPECT_DOUBLE_EQ(w.scale.y(), 144.0 / 540);
  EXPECT_DOUBLE_EQ(w.offset_in.y(), 56.0);  // (256 - 144) / 2 rows of black above
  EXPECT_EQ(in.at<cv::Vec3b>(10, 128)[0], 0);
  EXPECT_EQ(in.at<cv::Vec3b>(128, 128)[0], 200);
}

TEST(Letterbox, TilesCoverTheImageWithTheirOverlap) {
  const auto t = tiles_2x1({960, 540}, 0.1);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], cv::Rect(0, 0, 576, 540));
  EXPECT_EQ(t[1], cv::Rect(384, 0, 576, 540));
  const cv::Rect crop = square_crop({100, 50, 40, 100}, 0.25);
  EXPECT_EQ(crop.width, 150);
  EXPECT_EQ(crop.height, 150);
  EXPECT_NEAR(crop.x + crop.width / 2.0, 120, 1);
  EXPECT_NEAR(crop.y + crop.height / 2.0, 100, 1);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
