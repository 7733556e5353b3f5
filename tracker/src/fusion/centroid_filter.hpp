#pragma once
// The association filter K_im of the paper: the skeleton centroid on the ground plane, state
// (x, y, vx, vy), constant velocity with white acceleration. Linear, so an exact Kalman filter.
// Ground plane rather than 3D: the centroid's height changes with posture (bending, sitting) and
// says nothing about who is who, while it would make the gate depend on posture.
#include <Eigen/Core>
#include <Eigen/Cholesky>

namespace mvskel::tracker::fusion {

class CentroidFilter {
 public:
  using State = Eigen::Vector4d;
  using Covariance = Eigen::Matrix4d;

  void initialise(double stamp_s, const Eigen::Vector2d& xy, const Eigen::Matrix2d& R, double velocity_variance) {
    x_ << xy, 0.0, 0.0;
    P_.setZero();
    P_.topLeftCorner<2, 2>() = R;
    P_.bottomRightCorner<2, 2>().diagonal().setConstant(velocity_variance);
    stamp_s_ = stamp_s;
  }

  void predicted(double stamp_s, double q, State& x, Covariance& P) const {
    const double dt = std::max(0.0, stamp_s - stamp_s_);
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = F(1, 3) = dt;
    x = F * x_;
    P = F * P_ * F.transpose();
    const double a = q * dt * dt * dt / 3.0, b = q * dt * dt / 2.0, c = q * dt;
    for (int i = 0; i < 2; ++i) {
      P(i, i) += a;
      P(i, i + 2) += b;
      P(i + 2, i) += b;
      P(i + 2, i + 2) += c;
    }
  }

  void predict(double stamp_s, double q) {
    State x;
    Covariance P;
    predicted(stamp_s, q, x, P);
    x_ = x;
    P_ = P;
    stamp_s_ = std::max(stamp_s_, stamp_s);
  }

  void update(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
    const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + R;
    const Eigen::Matrix<double, 4, 2> PHt = P_.leftCols<2>();
    const Eigen::Matrix<double, 4, 2> K = S.llt().solve(PHt.transpose()).transpose();
    x_ += K * (z - x_.head<2>());
    // Joseph form keeps P symmetric positive definite: (I - KH) P (I - KH)^T + K R K^T.
    Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
    IKH.leftCols<2>() -= K;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
    P_ = 0.5 * (P_ + P_.transpose()).eval();
  }

  const State& x() const { return x_; }
  const Covariance& P() const { return P_; }
  double stamp_s() const { return stamp_s_; }

 private:
  State x_ = State::Zero();
  Covariance P_ = Covariance::Identity();
  double stamp_s_ = 0.0;
};

}  // namespace mvskel::tracker::fusion
