// Single-step pose metrics (docs/metrics.md): eq. (7), joint errors, Umeyama/Procrustes, matching.
#include <cmath>

#include <Eigen/SVD>

#include "metrics/assignment.hpp"
#include "mvskel/core/camera.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"

namespace mvskel::eval::metrics {

namespace {
// Points closer than this to the camera plane have no meaningful projection.
constexpr double kMinDepth_m = 0.01;
}  // namespace

std::optional<double> reprojection_error_px(const core::RigCamera& c0, const Eigen::Vector3d& p_world_estimate_m,
                                            const Eigen::Vector3d& p_world_truth_m, bool truth_inside_image) {
  const core::Isometry3 T_colour_world = c0.T_world_colour.inverse();
  const Eigen::Vector3d est_colour = T_colour_world * p_world_estimate_m;
  const Eigen::Vector3d truth_colour = T_colour_world * p_world_truth_m;
  if (est_colour.z() <= kMinDepth_m || truth_colour.z() <= kMinDepth_m) return std::nullopt;
  const Eigen::Vector2d p_star = core::project(c0.calib.colour, truth_colour);
  if (truth_inside_image && !c0.calib.colour.contains(p_star)) return std::nullopt;
  return (p_star - core::project(c0.calib.colour, est_colour)).norm();
}

core::JointArray<std::optional<double>> joint_errors_mm(const EstimatedPerson& e, const core::PersonPose& truth) {
  core::JointArray<std::optional<double>> out{};
  for (int j = 0; j < core::kNumJoints; ++j)
    if (e.valid[j]) out[j] = 1000.0 * (e.p_world_m[j] - truth.p_world_m[j]).norm();
  return out;
}

namespace {
std::optional<double> mean_of(const core::JointArray<std::optional<double>>& errors) {
  double sum = 0;
  int n = 0;
  for (const auto& x : errors)
    if (x) {
      sum += *x;
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / n;
}
}  // namespace

std::optional<double> mpjpe_mm(const EstimatedPerson& e, const core::PersonPose& truth) {
  return mean_of(joint_errors_mm(e, truth));
}

std::optional<Similarity> umeyama_similarity(std::span<const Eigen::Vector3d> from,
                                             std::span<const Eigen::Vector3d> to) {
  const std::size_t n = from.size();
  if (n < 3 || to.size() != n) return std::nullopt;
  Eigen::Vector3d mu_from = Eigen::Vector3d::Zero(), mu_to = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mu_from += from[i];
    mu_to += to[i];
  }
  mu_from /= static_cast<double>(n);
  mu_to /= static_cast<double>(n);
  double var_from = 0;
  Eigen::Matrix3d scatter_from = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // cross-covariance, Umeyama's eq. (38)
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = from[i] - mu_from, y = to[i] - mu_to;
    var_from += x.squaredNorm();
    scatter_from += x * x.transpose();
    sigma += y * x.transpose();
  }
  var_from /= static_cast<double>(n);
  sigma /= static_cast<double>(n);
  // Collinear or coincident source points leave the rotation about their line undetermined.
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3d>(scatter_from).singularValues();
  if (!(spread(0) > 1e-18) || spread(1) <= 1e-10 * spread(0)) return std::nullopt;

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;  // no reflections
  Similarity sim;
  sim.R = svd.matrixU() * S * svd.matrixV().transpose();
  sim.scale = (svd.singularValues().asDiagonal() * S).trace() / var_from;  // Umeyama's eq. (42)
  sim.t = mu_to - sim.scale * sim.R * mu_from;
  return sim;
}

core::JointArray<std::optional<double>> procrustes_joint_errors_mm(const EstimatedPerson& e,
                                                                   const core::PersonPose& truth) {
  std::vector<Eigen::Vector3d> from, to;
  from.reserve(core::kNumJoints);
  to.reserve(core::kNumJoints);
  for (int j = 0; j < core::kNumJoints; ++j)
    if (e.valid[j]) {
      from.push_back(e.p_world_m[j]);
      to.push_back(truth.p_world_m[j]);
    }
  core::JointArray<std::optional<double>> out{};
  const auto sim = umeyama_similarity(from, to);
  if (!sim) return out;
  for (int j = 0; j < core::kNumJoints; ++j)
    if (e.valid[j]) out[j] = 1000.0 * (sim->apply(e.p_world_m[j]) - truth.p_world_m[j]).norm();
  return out;
}

std::optional<double> pa_mpjpe_mm(const EstimatedPerson& e, const core::PersonPose& truth) {
  return mean_of(procrustes_joint_errors_mm(e, truth));
}

std::optional<Eigen::Vector3d> person_centroid_m(const EstimatedPerson& p) {
  if (p.valid[core::index(core::Joint::Chest)]) return p.p_world_m[core::index(core::Joint::Chest)];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < core::kNumJoints; ++j)
    if (p.valid[j]) {
      sum += p.p_world_m[j];
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / n;
}

Eigen::Vector3d person_centroid_m(const core::PersonPose& truth) {
  return truth.p_world_m[core::index(core::Joint::Chest)];
}

std::vector<PersonMatch> match_people(std::span<const core::PersonPose> truth,
                                      std::span<const EstimatedPerson> estimates, double gate_m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd d(static_cast<Eigen::Index>(truth.size()), static_cast<Eigen::Index>(estimates.size()));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector3d c_truth = person_centroid_m(truth[i]);
    for (std::size_t k = 0; k < estimates.size(); ++k) {
      const auto c_est = person_centroid_m(estimates[k]);
      const double dist = c_est ? (*c_est - c_truth).norm() : nan;
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = (c_est && dist <= gate_m) ? dist : nan;
    }
  }
  std::vector<PersonMatch> out;
  for (const auto& [i, k] : min_cost_assignment(d)) out.push_back({i, k, d(i, k)});
  return out;
}

}  // namespace mvskel::eval::metrics
