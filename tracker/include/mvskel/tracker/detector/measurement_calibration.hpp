#pragma once
// Calibration of the detector's measurement model against ground truth (beyond the paper): what
// a lifted joint says about the true joint centre, per joint and per depth, for one 2D backend on
// one sensor. Three figures per joint:
//   - the inward offset: the median along-ray distance from the lifted surface point to the true
//     joint, d = (p_true - p_lifted) . p_lifted / |p_lifted| (positive = behind the surface);
//   - the lateral spread: how far the true joint lies from the ray through the 2D keypoint, in
//     metres at the joint (the 2D detector's error), sigma_lateral(z) = a + b z;
//   - the depth spread: of d about the offset, sigma_depth(z) = c + e z^2 (ToF noise grows ~z^2,
//     shared/notes/kinect-v2.md).
// Spreads are robust (1.4826 x the median absolute deviation, per 0.5 m depth bin), so the rare
// depths on the wall behind a limb, which the fusion's depth check refuses, do not inflate them;
// they are counted apart (|d - offset| beyond max_abs_offset_m). `mvskel calibrate-noise` feeds
// this from the simulator's stream on a training scene and writes the YAML the tracker's defaults
// are compiled from (docs/fusion.md section 2).
#include <array>
#include <vector>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector {

struct JointMeasurementFit {
  double offset_m = 0.0;       // inward offset (median along-ray distance)
  double sigma_lateral_m = 0.0, lateral_per_m = 0.0;
  double sigma_depth_m = 0.0, depth_per_m2 = 0.0;
  int lateral_samples = 0;     // keypoints with a bearing (lifted or not)
  int depth_samples = 0;       // lifted points within max_abs_offset_m of the offset
  int depth_outliers = 0;      // lifted points beyond it: another surface (wall, floor, person)
  double outlier_fraction() const;
};

struct MeasurementCalibrationOptions {
  double max_abs_offset_m = 0.3;  // |d - offset| beyond: a depth of another surface
  double bin_width_m = 0.5;       // depth bins of the spread fits
  int min_bin_samples = 20;       // bins with fewer samples are left out of the fits
  bool pool_sides = true;         // left and right joints share one fit (see docs/detector.md)
  double max_match_px = 30.0;     // skeleton-to-person matching, as JointOffsetAccumulator
};

class MeasurementCalibrator {
 public:
  explicit MeasurementCalibrator(MeasurementCalibrationOptions options = {});

  // One keypoint: its bearing (normalised image coordinates of the undistorted keypoint), the
  // lifted point if it has one (nullptr: the lifter could not place it), and the true joint, all in
  // the same colour camera frame.
  void add(core::Joint joint, const Eigen::Vector2d& bearing, const Eigen::Vector3d* p_lifted_camera_m,
           const Eigen::Vector3d& p_true_camera_m);

  // Every joint of `detection` with a 2D confidence of at least min_confidence, against the GT
  // person its skeleton is matched to (nearest mean 2D distance of its valid joints, below
  // max_match_px; unmatched skeletons are skipped). `colour` undistorts the keypoints. `truth`
  // must be of the same camera and frame (InputError otherwise). Lift with inward offsets off.
  // Returns the skeletons matched.
  int add(const core::Detection& detection, const core::FrameTruth& truth, const core::PinholeCamera& colour,
          double min_confidence);

  // Fits every joint (joints without samples: all zeros). Robust statistics over the stored
  // samples; call once at the end.
  core::JointArray<JointMeasurementFit> fit() const;

 private:
  struct Sample {
    double z_m;
    double value_m;
  };
  MeasurementCalibrationOptions options_;
  core::JointArray<std::vector<Sample>> lateral_;  // one per lateral component (two per keypoint)
  core::JointArray<std::vector<Sample>> along_;    // along-ray distance d of lifted points
  core::JointArray<int> keypoints_{};
};

// sigma(z) = a + b g(z), g(z) = z or z^2, fitted by weighted least squares (weights: bin counts)
// to robust per-bin spreads of samples' values about `centre` (0 for the lateral errors, the offset
// for the depths); samples with |value - centre| > max_abs_m are left out. b < 0 falls back to a
// constant. Returns {a, b}; {0, 0} without samples. Exposed for its tests.
std::array<double, 2> fit_spread(std::vector<double> z_m, std::vector<double> value_m, double centre_m,
                                 bool quadratic, double bin_width_m, int min_bin_samples,
                                 double max_abs_m = 1e300);

}  // namespace mvskel::tracker::detector
