#pragma once
// Per-joint unscented Kalman filter (section III-C): state x = (p, v) in the world frame, 6D,
// constant-velocity motion with continuous white-acceleration noise, measurement = the joint's 3D
// world position. The model is linear, so the unscented transform is exact here and the filter
// equals a Kalman filter (tests pin this to 1e-9); it is kept unscented as the paper's, so a
// non-linear measurement (e.g. pixels + depth) can replace the position without changing the rest.
// Fixed-size Eigen throughout: no heap allocation per predict or update.
#include <limits>

#include <Eigen/Core>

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

  // The state predicted to stamp_s, without changing the filter (for queries at any time).
  void predicted(double stamp_s, double accel_psd_m2ps3, State& x, Covariance& P) const;

  const State& x() const { return x_; }
  const Covariance& P() const { return P_; }
  double stamp_s() const { return stamp_s_; }

 private:
  UkfParams params_;
  double lambda_ = 0.0;
  Eigen::Matrix<double, 13, 1> wm_, wc_;  // sigma-point weights for the mean and the covariance
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  double stamp_s_ = 0.0;
  bool initialised_ = false;
};

}  // namespace mvskel::tracker::fusion
