#pragma once
// Pose accuracy accumulated over a run per method (UKF, MAF_30, MAF_40, raw single-view): the
// per-joint and pooled summaries (reprojection error, MPJPE, PA-MPJPE, PCK, coverage) and the
// samples behind the plots (docs/metrics.md).
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"
#include "mvskel/eval/metrics/running_stats.hpp"

namespace mvskel::eval::metrics {

// The depths one camera measures (its sensor model's range: libfreenect2's 0.5 - 4.5 m for a
// Kinect v2).
struct DepthRange {
  double min_m = 0.0;
  double max_m = std::numeric_limits<double>::infinity();
};

struct PoseEvalOptions {
  double match_gate_m = 0.5;                  // centroid distance beyond which GT and estimate are not paired
  // Per rig camera (empty: any positive depth, for every camera). A GT joint is in a camera's view
  // when it projects into both its colour and its depth image, in front of it, at a depth within
  // this range; occlusion is not considered. A GT person is in the camera's view when a majority
  // of its joints are (kMinJointsInView). PoseSummary::in_two_views pools the person-steps seen
  // so by two or more cameras: the part of a run a multi-view tracker can be asked to cover.
  std::vector<DepthRange> depth_range_m;
  std::vector<double> pck_thresholds_mm = {50.0, 100.0};
  bool reprojection_truth_inside_image = true;
  bool keep_samples = true;                   // keep per-joint samples for the plots
};

// One matched joint at one time step (for plots and CSV dumps).
struct PoseSample {
  double stamp_s = 0.0;
  int truth_id = -1;
  int estimate_id = -1;
  core::Joint joint = core::Joint::Head;
  double error_mm = 0.0;
  double reprojection_px = std::numeric_limits<double>::quiet_NaN();  // NaN: not measurable in C0
  double nearest_camera_m = std::numeric_limits<double>::quiet_NaN(); // GT joint to nearest camera centre
};

struct JointSummary {
  RunningStats reprojection_px;   // eq. (7) on the reference camera
  RunningStats error_mm;          // MPJPE contributions
  RunningStats pa_error_mm;       // PA-MPJPE contributions
  std::int64_t truth_count = 0;   // GT joints seen (all GT persons, matched or not)
  std::int64_t covered_count = 0; // of which a matched estimate gave a valid position
  std::vector<std::int64_t> within_threshold;  // per PCK threshold: covered joints within it

  double coverage() const;        // covered_count / truth_count (NaN when no GT)
  double pck(std::size_t threshold_index) const;  // within / truth_count: uncovered joints count as misses
};

struct PoseSummary {
  std::vector<double> pck_thresholds_mm;
  core::JointArray<JointSummary> joints{};
  JointSummary overall;           // all joints pooled
  JointSummary in_two_views;      // all joints pooled, of the GT people in view of 2+ cameras only
  RunningStats mpjpe_mm;          // per matched person-step MPJPE
  RunningStats pa_mpjpe_mm;       // per matched person-step PA-MPJPE
  std::int64_t steps = 0;
  std::int64_t truth_people = 0;      // GT person-steps
  std::int64_t matched_people = 0;    // of which matched to an estimate
  std::int64_t unmatched_estimates = 0;
};

// Accumulates one method's estimates against ground truth over a run. Each add() is one time
// stamp: GT sampled at exactly the instant the estimates refer to.
class PoseAccumulator {
 public:
  // rig may be empty (no reprojection error, no camera distance); reference_camera indexes it.
  explicit PoseAccumulator(core::CameraRig rig = {}, int reference_camera = 0, PoseEvalOptions options = {});

  // Returns the matches made at this step.
  std::vector<PersonMatch> add(double stamp_s, std::span<const core::PersonPose> truth,
                               std::span<const EstimatedPerson> estimates);

  const PoseSummary& summary() const { return summary_; }
  const std::vector<PoseSample>& samples() const { return samples_; }
  const PoseEvalOptions& options() const { return options_; }

 private:
  core::CameraRig rig_;
  int reference_camera_;
  PoseEvalOptions options_;
  PoseSummary summary_;
  std::vector<PoseSample> samples_;
};

// The methods compared in the paper, named as the reports print them.
inline constexpr const char* kMethodUkf = "UKF";
inline constexpr const char* kMethodMaf30 = "MAF_30";
inline constexpr const char* kMethodMaf40 = "MAF_40";
inline constexpr const char* kMethodRaw = "raw";
// All of them, in the order the reports list them.
inline constexpr std::array<const char*, 4> kMethods = {kMethodUkf, kMethodMaf30, kMethodMaf40, kMethodRaw};

// Joints of a GT person that must be in a camera's view for the person to be (a majority of 15).
inline constexpr int kMinJointsInView = core::kNumJoints / 2 + 1;

// Inputs: a rig camera, a world point, the camera's depth range. Output: whether the point is in
// the camera's view in the sense of PoseEvalOptions::depth_range_m (both images, lens distortion
// included, depth within range). Never fails.
bool in_camera_view(const core::RigCamera& camera, const Eigen::Vector3d& p_world_m, const DepthRange& range);

// Inputs: a rig, one GT person, per-camera depth ranges (empty or one per camera). Output: how
// many of the rig's cameras have a majority of the person's joints in view. Throws
// std::logic_error when `ranges` is neither empty nor one per camera.
int cameras_viewing(const core::CameraRig& rig, const core::PersonPose& person, std::span<const DepthRange> ranges);

// One accumulator per method, all sharing the rig, reference camera and options.
class PoseEvaluation {
 public:
  explicit PoseEvaluation(core::CameraRig rig = {}, int reference_camera = 0, PoseEvalOptions options = {});
  std::vector<PersonMatch> add(const std::string& method, double stamp_s, std::span<const core::PersonPose> truth,
                               std::span<const EstimatedPerson> estimates);
  const std::map<std::string, PoseAccumulator>& methods() const { return methods_; }
  const PoseAccumulator* find(const std::string& method) const;

 private:
  core::CameraRig rig_;
  int reference_camera_;
  PoseEvalOptions options_;
  std::map<std::string, PoseAccumulator> methods_;
};

}  // namespace mvskel::eval::metrics
