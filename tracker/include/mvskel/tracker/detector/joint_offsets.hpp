#pragma once
// Per-joint inward offsets (beyond the paper): a lifted joint lies on the body surface the depth
// camera sees, the true joint is inside the body. The offset of joint j is the mean, over
// samples, of the distance from the lifted point to the true joint along the viewing ray:
//   d = (p_true - p_lifted) . p_lifted / |p_lifted|   (positive = farther from the camera).
// The lifter adds d_j along the ray when LifterSettings::inward_offsets is on. The
// `mvskel calibrate-offsets` command feeds these functions from the simulator's stream.
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector {

struct JointOffsetEstimate {
  core::JointArray<double> offset_m{};  // mean along-ray distance (0 where no sample)
  core::JointArray<double> std_m{};     // its sample standard deviation
  core::JointArray<int> samples{};      // samples that were used
  core::JointArray<int> rejected{};     // samples beyond max_abs_offset_m (wrong surface, mismatches)
};

// Welford accumulation, so millions of frames fit in constant memory.
// The ground-truth person a detected skeleton shows: the one whose colour-image joints are nearest
// on average (2D, over the skeleton's valid joints), if that mean distance is below max_match_px;
// nullptr otherwise (a false positive, or a skeleton without valid joints). `truth` must be of the
// skeleton's camera and frame (the caller checks).
const core::PersonView* matched_person(const core::DetectedSkeleton& skeleton, const core::FrameTruth& truth,
                                       double max_match_px);

class JointOffsetAccumulator {
 public:
  // Samples with |d| > max_abs_offset_m are counted as rejected (a joint lifted onto another
  // person or the wall is not a body-surface offset).
  explicit JointOffsetAccumulator(double max_abs_offset_m = 0.3);

  // One lifted joint (on the surface) and the true joint position, both in the same camera frame.
  void add(core::Joint joint, const Eigen::Vector3d& p_lifted_camera_m, const Eigen::Vector3d& p_true_camera_m);

  // Every valid joint of `detection` against the GT person it belongs to: each skeleton is matched
  // to the GT person whose colour-image joints are nearest on average (2D, over the skeleton's
  // valid joints), if that mean distance is below max_match_px; unmatched skeletons (false
  // positives) are skipped. Synthesised CHESTs count like any valid joint. `truth` must be the
  // same camera and frame as `detection` (InputError otherwise). Lift with inward_offsets off, or
  // the estimate is the residual after the current offsets. Returns skeletons matched.
  int add(const core::Detection& detection, const core::FrameTruth& truth, double max_match_px = 30.0);

  JointOffsetEstimate estimate() const;

 private:
  double max_abs_offset_m_;
  core::JointArray<int> n_{};
  core::JointArray<double> mean_{};
  core::JointArray<double> m2_{};
  core::JointArray<int> rejected_{};
};

struct JointOffsetSample {
  core::Joint joint = core::Joint::Head;
  Eigen::Vector3d p_lifted_camera_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_true_camera_m = Eigen::Vector3d::Zero();
};

// The same over a list of samples.
JointOffsetEstimate estimate_joint_offsets(const std::vector<JointOffsetSample>& samples,
                                           double max_abs_offset_m = 0.3);

}  // namespace mvskel::tracker::detector
