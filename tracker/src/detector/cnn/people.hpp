#pragma once
// COCO-17 people as the CNN decoders produce them, and what the backends do with them: the box
// around the keypoints, merging duplicates from overlapping windows, mapping to the 15-joint model.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "mvskel/tracker/pose_backend.hpp"

namespace mvskel::cnn {

inline constexpr int kCocoKeypoints = 17;

struct Person17 {
  std::array<Eigen::Vector2d, kCocoKeypoints> uv_px{};  // pixel coordinates (frame: the producer's)
  std::array<float, kCocoKeypoints> confidence{};       // 0 = not found
  float score = 0.0f;
};

// The axis-aligned box around the keypoints with confidence > 0; empty when fewer than two.
cv::Rect2d keypoint_box(const Person17& person);
double box_iou(const cv::Rect2d& a, const cv::Rect2d& b);
// Greedy non-maximum suppression: by descending score, a person whose keypoint box overlaps an
// already kept one by more than `iou` is dropped. Ties in score keep the earlier person.
std::vector<Person17> merge_duplicates(std::vector<Person17> people, double iou);
// COCO-17 -> the 15-joint model (coco17_to_paper15: NECK and CHEST synthesised).
Skeleton2D to_skeleton(const Person17& person);

}  // namespace mvskel::cnn
