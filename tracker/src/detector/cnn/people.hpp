#pragma once
// People as the CNN decoders produce them (COCO-17 for MoveNet and PoseNet, the 15-joint model for
// OpenPose, which is mapped before the region logic so that its own NECK survives), and what the
// backends do with them: the box around the keypoints, merging duplicates from overlapping
// windows, mapping to the 15-joint model.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "mvskel/tracker/detector/pose_backend.hpp"

namespace mvskel::tracker::detector::cnn {

inline constexpr int kCocoKeypoints = 17;

template <int N>
struct CnnPerson {
  std::array<Eigen::Vector2d, N> uv_px{};  // pixel coordinates (frame: the producer's)
  std::array<float, N> confidence{};       // 0 = not found
  float score = 0.0f;
};
using Person17 = CnnPerson<kCocoKeypoints>;  // COCO-17 keypoints
using Person15 = CnnPerson<core::kNumJoints>;      // the 15-joint model

// The axis-aligned box around the keypoints with confidence > 0; empty when fewer than two.
template <int N>
cv::Rect2d keypoint_box(const CnnPerson<N>& person);
double box_iou(const cv::Rect2d& a, const cv::Rect2d& b);
// Greedy non-maximum suppression: by descending score, a person whose keypoint box overlaps an
// already kept one by more than `iou` is dropped. Ties in score keep the earlier person.
template <int N>
std::vector<CnnPerson<N>> merge_duplicates(std::vector<CnnPerson<N>> people, double iou);
// COCO-17 -> the 15-joint model (coco17_to_paper15: NECK and CHEST synthesised).
Skeleton2D to_skeleton(const Person17& person);
// Already in the 15-joint model: copied.
Skeleton2D to_skeleton(const Person15& person);

}  // namespace mvskel::tracker::detector::cnn
