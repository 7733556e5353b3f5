#pragma once
// Per-joint unscented Kalman filter (section III-C): state x = (p, v) in the world frame, 6D,
// constant-velocity motion with continuous white-acceleration noise, measurement = the joint's 3D
// world position. The model is linear, so the unscented transform is exact here and the filter
// equals a Kalman filter (tests pin this to 1e-9); it is kept unscented as the paper's, so a
// non-linear measurement (e.g. pixels + depth) can replace the position without changing the rest.
// Fixed-size Eigen throughout: no heap allocation per predict or update.
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mvskel::tracker::fusion {

// Merwe's scaled sigma points (van der Merwe 2004): lambda = alpha^2 (n + kappa) - n. alpha = 1,
// kappa = 0 puts the 12 outer points at sqrt(6) sigma with a zero centre weight; this avoids the
// large negative centre weight of alpha = 1e-3, which loses digits in the covariance.
struct UkfParams {
  double alpha = 1.0;
  double beta = 2.0;   // optimal for Gaussian priors
  double kappa = 0.0;
};

// Constant-velocity process noise for a step dt from white acceleration of power spectral density
// q [m^2/s^3] (Bar-Shalom, Li, Kirubarajan 2001, 6.2.2): per axis Q = q [dt^3/3 dt^2/2; dt^2/2 dt].
// Unlike the per-step (discrete) model, two steps of dt/2 add up to one of dt: right for the
// irregular, asynchronous intervals between detections.
Eigen::Matrix<double, 6, 6> cv_process_noise(double dt_s, double accel_psd_m2ps3);

class JointUkf {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  using Covariance = Eigen::Matrix<double, 6, 6>;

  explicit JointUkf(const UkfParams& params = {});

  // Starts the filter at a first observation: position p with covariance R, velocity 0 with
  // variance velocity_variance per axis.
  void initialise(double stamp_s, const Eigen::Vector3d& p_world_m, const Eigen::Matrix3d& R_m2,
                  double velocity_variance_m2ps2);
  void reset() { initialised_ = false; }
  bool initialised() const { return initialised_; }

  // Moves the state to stamp_s (a stamp before the filter's own is treated as dt = 0).
  void predict(double stamp_s, double accel_psd_m2ps3);
  // Measurement update with a world position and its covariance; returns the squared Mahalanobis
  // distance d^2 of the innovation. The update is applied only when d^2 <= max_mahalanobis_sq
  // (an outlier gate; by default every measurement is applied).
  double update(const Eigen::Vector3d& z_world_m, const Eigen::Matrix3d& R_m2,
                double max_mahalanobis_sq = std::numeric_limits<double>::infinity());

  // Unscented update with a bearing: the joint seen from a camera with pose T_camera_world at the
  // normalised image coordinates xy_norm = (x / z, y / z) of the camera frame (an undistorted
  // keypoint), with isotropic noise sigma_norm (radians, near the optical axis). Returns d^2 (2 dof);
  // applied only when d^2 <= max_mahalanobis_sq. Sigma points behind the camera are clamped to
  // z = 1 mm, so a wild prediction gives a large d^2, never a division by zero.
  double update_bearing(const Eigen::Isometry3d& T_camera_world, const Eigen::Vector2d& xy_norm, double sigma_norm,
                        double max_mahalanobis_sq = std::numeric_limits<double>::infinity());
  // Unscented update with the joint's range |p_camera| from that camera's centre, noise sigma_m.
  // Returns d^2 (1 dof); applied only when d^2 <= max_mahalanobis_sq.
  double update_range(const Eigen::Isometry3d& T_camera_world, double range_m, double sigma_m,
                      double max_mahalanobis_sq = std::numeric_limits<double>::infinity());
  // The squared Mahalanobis distance a range would have (1 dof), without applying it: the depth
  // check before a range is applied.
  double range_mahalanobis_sq(const Eigen::Isometry3d& T_camera_world, double range_m, double sigma_m) const;

  // The state predicted to stamp_s, without changing the filter (for queries at any time).
  void predicted(double stamp_s, double accel_psd_m2ps3, State& x, Covariance& P) const;

  const State& x() const { return x_; }
  const Covariance& P() const { return P_; }
  double stamp_s() const { return stamp_s_; }

 private:
  // The unscented transform of a measurement function h (M outputs) with noise R at z: the
  // innovation, its inverse covariance, the state-measurement cross covariance and d^2.
  template <int M>
  struct Innovation {
    Eigen::Matrix<double, M, 1> nu;
    Eigen::Matrix<double, M, M> S_inv;
    Eigen::Matrix<double, 6, M> Pxz;
    double mahalanobis_sq = 0.0;
  };
  template <int M, class H>
  Innovation<M> innovation(const H& h, const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R) const;
  // Applies it when its d^2 <= max_mahalanobis_sq; returns d^2.
  template <int M>
  double apply(const Innovation<M>& in, double max_mahalanobis_sq);

  UkfParams params_;
  double lambda_ = 0.0;
  Eigen::Matrix<double, 13, 1> wm_, wc_;  // sigma-point weights for the mean and the covariance
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  double stamp_s_ = 0.0;
  bool initialised_ = false;
};

}  // namespace mvskel::tracker::fusion
