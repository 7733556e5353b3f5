#pragma once
// Pose accuracy of one estimated person against exact ground truth at one time step
// (docs/metrics.md): the paper's reprojection error on a reference camera C0 (eq. 7), per-joint
// errors, MPJPE, PA-MPJPE, and the matching of estimates to ground-truth people.
#include <optional>
#include <span>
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

}  // namespace mvskel::eval::metrics
