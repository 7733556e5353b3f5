#pragma once
// Pose accuracy against exact ground truth (docs/metrics.md): the paper's reprojection error on a
// reference camera C0 (eq. 7), MPJPE, PA-MPJPE, PCK and joint coverage, for single time steps and
// accumulated over a run per method (UKF, MAF_30, MAF_40, raw single-view).
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/joints.hpp"
#include "mvskel/core/rig.hpp"

namespace mvskel::eval::metrics {

// One estimated person at one time stamp, whatever produced it (a fused track, a moving-average
// baseline, a raw single-view skeleton lifted to the world). Adapters from the fusion's Track
// types come with the end-to-end bench.
struct EstimatedPerson {
  int id = -1;                                // track id (or detection index for raw skeletons)
  core::JointArray<Eigen::Vector3d> p_world_m = core::zero_joints<Eigen::Vector3d>();
  core::JointArray<bool> valid{};                   // false: the method gives no position for the joint
};

// Streaming mean / standard deviation (Welford 1962), numerically stable over millions of
// samples. stddev() is the population value (divide by n, numpy's default ddof = 0): the paper
// does not say which it prints, and on thousands of samples the two agree to 0.1 %.
class RunningStats {
 public:
  void add(double x);
  void merge(const RunningStats& other);  // Chan et al.'s parallel update
  std::int64_t count() const { return n_; }
  double mean() const;                    // NaN when empty
  double variance() const;                // population; NaN when empty
  double stddev() const;
  double min() const;                     // NaN when empty
  double max() const;

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

// Eq. (7): e = |p* - K T_W^C0 P_W|, the pixel distance in the reference camera's colour image
// between the ground-truth joint's projection p* and the estimate's projection (both through
// core::project, distortion included, which is how the simulator places p* in FrameTruth).
// nullopt when the estimate or the truth is not in front of the camera (z <= 1 cm), or, with
// truth_inside_image, when p* falls outside the image (the paper's annotators could only click
// joints that were in the picture).
std::optional<double> reprojection_error_px(const core::RigCamera& c0, const Eigen::Vector3d& p_world_estimate_m,
                                            const Eigen::Vector3d& p_world_truth_m,
                                            bool truth_inside_image = true);

// Per-joint Euclidean error in millimetres; nullopt where the estimate is not valid.
core::JointArray<std::optional<double>> joint_errors_mm(const EstimatedPerson& estimate, const core::PersonPose& truth);

// MPJPE: mean of joint_errors_mm over the valid joints; nullopt when none is valid.
std::optional<double> mpjpe_mm(const EstimatedPerson& estimate, const core::PersonPose& truth);

// A similarity transform p -> scale * R * p + t.
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return scale * (R * p) + t; }
};

// Least-squares similarity taking `from` onto `to` (Umeyama 1991, SVD of the cross-covariance,
// with the reflection fix so R is a rotation). nullopt with fewer than 3 points, different
// sizes, or degenerate (collinear / coincident) `from` points.
std::optional<Similarity> umeyama_similarity(std::span<const Eigen::Vector3d> from,
                                             std::span<const Eigen::Vector3d> to);

// PA-MPJPE: the estimate's valid joints aligned onto the truth by umeyama_similarity, then the
// per-joint errors (mm) of the aligned joints; all nullopt when the alignment is undefined.
core::JointArray<std::optional<double>> procrustes_joint_errors_mm(const EstimatedPerson& estimate,
                                                             const core::PersonPose& truth);
std::optional<double> pa_mpjpe_mm(const EstimatedPerson& estimate, const core::PersonPose& truth);

// The point that stands for a person when matching: CHEST if valid (the paper's centroid,
// section III-C), otherwise the mean of the valid joints; nullopt when no joint is valid.
std::optional<Eigen::Vector3d> person_centroid_m(const EstimatedPerson& person);
Eigen::Vector3d person_centroid_m(const core::PersonPose& truth);  // CHEST of the ground truth

// GT-to-estimate matching at one time step: Hungarian on centroid distances, pairs farther than
// gate_m are not allowed. Returns (truth index, estimate index) pairs, sorted by truth index.
struct PersonMatch {
  int truth_index = -1;
  int estimate_index = -1;
  double distance_m = 0.0;
};
std::vector<PersonMatch> match_people(std::span<const core::PersonPose> truth,
                                      std::span<const EstimatedPerson> estimates, double gate_m);

struct PoseEvalOptions {
  double match_gate_m = 0.5;                  // centroid distance beyond which GT and estimate are not paired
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
