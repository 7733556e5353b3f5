// The preview tool draws people where their ground truth is (and writes a PNG to look at).
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "humans_fixtures.hpp"
#include "mvskel/sim/humans/preview.hpp"

namespace mvskel::sim::humans {
namespace {

TEST(Preview, DrawsThreePeopleAroundTheirJoints) {
  PersonSpec a = testing::cmu_person();
  a.placement.xy_m = {-0.6, 0.0};
  PersonSpec b = testing::boxing_person();
  b.id = 4;
  b.placement.xy_m = {0.8, 0.3};
  b.placement.heading_deg = 180.0;
  b.appearance.shirt = {180, 40, 40};
  b.body.height_m = 1.65;
  PersonSpec c = testing::cmu_person("01_03.bvh");
  c.id = 5;
  c.body.kind = BodyKind::Human;
  c.placement.xy_m = {0.0, -1.2};
  c.placement.keep_root_translation = false;  // stays in the picture
  c.appearance.shirt = {30, 150, 60};
  const std::vector<Human> people = {make_human(a), make_human(b), make_human(c)};
  const cv::Mat img = preview_image(people, 3.5, {3.2, -2.6, 1.6}, {0.0, -0.3, 0.9});
  ASSERT_EQ(img.type(), CV_8UC3);
  cv::imwrite(std::string(MVSKEL_BINARY_DIR) + "/humans_preview.png", img);
  // Shirt-coloured pixels of person b (shaded, so roughly red) are present.
  int red = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      red += p[2] > 90 && p[1] < 40 && p[0] < 40;
    }
  EXPECT_GT(red, 300);
}

}  // namespace
}  // namespace mvskel::sim::humans
