// Merging duplicate detections (overlapping tiles/crops) and mapping COCO-17 to the 15 joints.
#include <gtest/gtest.h>

#include "detector/cnn/people.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

Person17 person_at(double x, double y, float score, double size = 100) {
  Person17 p;
  p.score = score;
  for (int k = 0; k < kCocoKeypoints; ++k) {
    p.uv_px[k] = {x + size * (k % 3) / 2.0, y + size * (k / 3) / 5.0};
    p.confidence[k] = 0.5f;
  }
  return p;
}

TEST(CnnPeople, DuplicatesMergeToTheBetterAndDistinctPeopleStay) {
  std::vector<Person17> people = {person_at(0, 0, 0.4f), person_at(5, 3, 0.7f), person_at(400, 0, 0.5f)};
  const auto merged = merge_duplicates(people, 0.5);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_FLOAT_EQ(merged[0].score, 0.7f);
  EXPECT_FLOAT_EQ(merged[1].score, 0.5f);
}

TEST(CnnPeople, BoxNeedsTwoFoundKeypoints) {
  Person17 p;
  p.confidence[3] = 0.9f;
  EXPECT_EQ(keypoint_box(p).area(), 0.0);
  p.confidence[4] = 0.9f;
  p.uv_px[3] = {10, 20};
  p.uv_px[4] = {30, 60};
  EXPECT_EQ(keypoint_box(p), cv::Rect2d(10, 20, 20, 40));
}

TEST(CnnPeople, SkeletonHasNeckBetweenTheShouldersAndCocoLeftIsPaperLeft) {
  Person17 p = person_at(0, 0, 0.8f);
  const Skeleton2D s = to_skeleton(p);
  const Eigen::Vector2d mid = 0.5 * (p.uv_px[5] + p.uv_px[6]);
  EXPECT_TRUE(s.uv_px[core::index(core::Joint::Neck)].isApprox(mid));
  EXPECT_TRUE(s.uv_px[core::index(core::Joint::LShoulder)].isApprox(p.uv_px[5]));  // COCO 5 = left_shoulder
  EXPECT_TRUE(s.uv_px[core::index(core::Joint::RAnkle)].isApprox(p.uv_px[16]));
  EXPECT_FLOAT_EQ(s.score, 0.8f);
  EXPECT_GT(s.confidence[core::index(core::Joint::Chest)], 0.0f);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
