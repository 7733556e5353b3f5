#pragma once
// Lifting 2D skeletons to 3D with the registered depth image (section III-B, eq. 4-6): for each
// joint, the median of the valid depths within epsilon pixels, then X = (u - cx) Z / fx,
// Y = (v - cy) Z / fy on the undistorted pixel with the colour camera's K; then the validity rules
// of the original implementation (shared/notes/original-implementation.md).
#include <vector>

#include <opencv2/core/mat.hpp>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/detection.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/tracker/detector/pose_backend.hpp"

namespace mvskel::tracker::detector {

enum class DepthWindow {
  Disc,    // eq. (5): pixels with ||(x, y) - (x_p, y_p)|| < epsilon (the default)
  Square,  // the original code's +-epsilon window (Chebyshev distance <= epsilon)
};

// How the lifter synthesises CHEST when the backend gives none.
enum class ChestRule {
  Off,         // no CHEST
  Original,    // core chest_rule: the original's, depth replaced by the hips' and neck's mean
  AlongSpine,  // core chest_along_spine: the same point in 3D, as the ground truth defines CHEST
};

struct LifterSettings {
  // Window radius at 1080p; scaled by colour height / 1080 (3.5 px at 960x540). 7 px is the
  // original code's +-7 window.
  double epsilon_px_at_1080p = 7.0;
  DepthWindow window = DepthWindow::Disc;
  // Validity rules of the original implementation, as defaults.
  double min_confidence = 0.5;         // 2D confidence below this: invalid
  double min_depth_m = 0.001;          // Z < 1 mm: invalid
  double max_depth_deviation_m = 0.8;  // |Z - median joint depth of the skeleton| > 0.8 m: invalid
  int min_valid_joints = 8;            // fewer measured valid joints: the skeleton is dropped
  ChestRule chest_rule = ChestRule::Original;  // CHEST when the backend gives no valid one
  // Beyond the paper (off by default): move each valid joint from the body surface inward along
  // the viewing ray by inward_offset_m[joint] metres (estimated by estimate_joint_offsets).
  bool inward_offsets = false;
  core::JointArray<double> inward_offset_m{};
};

// Range checks (epsilon > 0 and at most 50 px, confidence in [0, 1], ...): InputError naming the
// field.
void validate(const LifterSettings& settings);

// Not thread-safe: it owns the median buffer (no allocation per joint). One Lifter per camera
// thread.
class Lifter {
 public:
  // `colour` is the colour camera the 2D joints and the registered depth live in.
  Lifter(const core::PinholeCamera& colour, LifterSettings settings);

  // Eq. (5)-(6): the lower median of the valid depths (finite, > 0) in the window around uv_px,
  // or 0 when there is none. The lower median is a depth that exists in the window, so a window
  // across a silhouette returns one surface or the other, never a point in mid-air between them.
  // `registered_depth_m` is CV_32FC1 of the colour camera's size (not re-checked here).
  float window_depth_m(const cv::Mat& registered_depth_m, const Eigen::Vector2d& uv_px) const;

  // Lifts one skeleton. Returns false when the skeleton is dropped (fewer than min_valid_joints
  // measured valid joints); `out` is filled either way (invalid joints keep their 2D data).
  bool lift(const Skeleton2D& skeleton, const cv::Mat& registered_depth_m, core::DetectedSkeleton& out) const;
  // All skeletons of a frame; dropped ones are left out.
  std::vector<core::DetectedSkeleton> lift_all(const std::vector<Skeleton2D>& skeletons,
                                         const cv::Mat& registered_depth_m) const;

  double epsilon_px() const { return epsilon_px_; }
  int window_pixels() const { return static_cast<int>(offsets_.size()); }
  const LifterSettings& settings() const { return settings_; }
  const core::PinholeCamera& camera() const { return camera_; }

 private:
  core::PinholeCamera camera_;
  LifterSettings settings_;
  double epsilon_px_ = 0;
  std::vector<cv::Point> offsets_;            // window pixel offsets, fixed at construction
  mutable std::vector<float> window_buffer_;  // preallocated median buffer (capacity = offsets_)
};

}  // namespace mvskel::tracker::detector
