#include "mvskel/tracker/fusion/ukf.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace mvskel::tracker::fusion {
namespace {

constexpr int kN = 6;
using Sigma = Eigen::Matrix<double, kN, 2 * kN + 1>;

// Lower Cholesky factor of a covariance; a covariance that rounding has pushed to semi-definite
// gets a tiny diagonal load (relative 1e-12 of its trace) instead of failing.
Eigen::Matrix<double, kN, kN> sqrt_cov(const Eigen::Matrix<double, kN, kN>& P) {
  Eigen::LLT<Eigen::Matrix<double, kN, kN>> llt(P);
  if (llt.info() == Eigen::Success) return llt.matrixL();
  Eigen::Matrix<double, kN, kN> loaded = P;
  loaded.diagonal().array() += 1e-12 * std::max(P.trace(), 1e-12);
  llt.compute(loaded);
  if (llt.info() != Eigen::Success) throw std::logic_error("JointUkf: covariance is not positive definite");
  return llt.matrixL();
}

void symmetrise(Eigen::Matrix<double, kN, kN>& P) { P = 0.5 * (P + P.transpose()).eval(); }

// The 2n + 1 scaled sigma points of N(x, P): x, then x +- the columns of sqrt((n + lambda) P).
Sigma sigma_points(const Eigen::Matrix<double, kN, 1>& x, const Eigen::Matrix<double, kN, kN>& P, double lambda) {
  const Eigen::Matrix<double, kN, kN> L = std::sqrt(kN + lambda) * sqrt_cov(P);
  Sigma X;
  X.col(0) = x;
  for (int i = 0; i < kN; ++i) {
    X.col(1 + i) = x + L.col(i);
    X.col(1 + kN + i) = x - L.col(i);
  }
  return X;
}

}  // namespace

Eigen::Matrix<double, 6, 6> cv_process_noise(double dt, double q) {
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  const double a = q * dt * dt * dt / 3.0, b = q * dt * dt / 2.0, c = q * dt;
  for (int i = 0; i < 3; ++i) {
    Q(i, i) = a;
    Q(i, i + 3) = Q(i + 3, i) = b;
    Q(i + 3, i + 3) = c;
  }
  return Q;
}

JointUkf::JointUkf(const UkfParams& params) : params_(params) {
  lambda_ = params.alpha * params.alpha * (kN + params.kappa) - kN;
  if (!(kN + lambda_ > 0.0)) throw std::invalid_argument("JointUkf: alpha^2 (n + kappa) must be > 0");
  const double wi = 0.5 / (kN + lambda_);
  wm_.setConstant(wi);
  wc_.setConstant(wi);
  wm_[0] = lambda_ / (kN + lambda_);
  wc_[0] = wm_[0] + (1.0 - params.alpha * params.alpha + params.beta);
}

void JointUkf::initialise(double stamp_s, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, double vvar) {
  x_.head<3>() = p;
  x_.tail<3>().setZero();
  P_.setZero();
  P_.topLeftCorner<3, 3>() = R;
  P_.bottomRightCorner<3, 3>().diagonal().setConstant(vvar);
  stamp_s_ = stamp_s;
  initialised_ = true;
}

void JointUkf::predicted(double stamp_s, double q, State& x, Covariance& P) const {
  const double dt = std::max(0.0, stamp_s - stamp_s_);
  if (dt == 0.0) {
    x = x_;
    P = P_;
    return;
  }
  // Sigma points of the current state through the constant-velocity transition f(x) = (p + v dt, v).
  Sigma X = sigma_points(x_, P_, lambda_);
  X.topRows<3>() += dt * X.bottomRows<3>();
  x = X * wm_;
  // Weighted deviations as one fixed-size product D W D^T. lazyProduct: coefficient-based, which
  // for 6x13 operands is several times faster than Eigen's blocked GEMM path.
  const Sigma D = X.colwise() - x;
  const Sigma DW = D * wc_.asDiagonal();
  P = DW.lazyProduct(D.transpose());
  P += cv_process_noise(dt, q);
  symmetrise(P);
}

void JointUkf::predict(double stamp_s, double q) {
  State x;
  Covariance P;
  predicted(stamp_s, q, x, P);
  x_ = x;
  P_ = P;
  stamp_s_ = std::max(stamp_s_, stamp_s);
}

template <int M, class H>
JointUkf::Innovation<M> JointUkf::innovation(const H& h, const Eigen::Matrix<double, M, 1>& z,
                                             const Eigen::Matrix<double, M, M>& R) const {
  using ZPoints = Eigen::Matrix<double, M, 2 * kN + 1>;
  const Sigma X = sigma_points(x_, P_, lambda_);
  ZPoints Z;
  for (int i = 0; i < 2 * kN + 1; ++i) Z.col(i) = h(Eigen::Matrix<double, kN, 1>(X.col(i)));
  const Eigen::Matrix<double, M, 1> zm = Z * wm_;
  const ZPoints DZ = Z.colwise() - zm;
  const ZPoints DZW = DZ * wc_.asDiagonal();
  const Eigen::Matrix<double, M, M> S = DZW.lazyProduct(DZ.transpose()) + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> S_llt(S);
  if (S_llt.info() != Eigen::Success) throw std::logic_error("JointUkf: innovation covariance is not positive definite");
  Innovation<M> in;
  // S is at most 3x3 and positive definite (checked above): its closed-form inverse is exact enough
  // and cheaper than triangular solves.
  in.S_inv = S.inverse();
  in.nu = z - zm;
  in.mahalanobis_sq = in.nu.dot(in.S_inv * in.nu);
  const Sigma DX = X.colwise() - x_;
  in.Pxz = DX.lazyProduct(DZW.transpose());
  return in;
}

template <int M>
double JointUkf::apply(const Innovation<M>& in, double max_mahalanobis_sq) {
  if (!(in.mahalanobis_sq <= max_mahalanobis_sq)) return in.mahalanobis_sq;  // gated out: the state stays
  // K = Pxz S^-1; K S K^T = K Pxz^T.
  const Eigen::Matrix<double, kN, M> K = in.Pxz.lazyProduct(in.S_inv);
  x_ += K * in.nu;
  P_ -= K.lazyProduct(in.Pxz.transpose());
  symmetrise(P_);
  return in.mahalanobis_sq;
}

double JointUkf::update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R, double max_mahalanobis_sq) {
  const auto h = [](const Eigen::Matrix<double, kN, 1>& x) -> Eigen::Vector3d { return x.head<3>(); };
  return apply(innovation<3>(h, z, R), max_mahalanobis_sq);
}

namespace {

// The joint in the camera frame, in front of it: a sigma point behind the camera (a prediction
// far off) is clamped to 1 mm depth so the projection stays finite.
Eigen::Vector3d in_camera(const Eigen::Isometry3d& T_cw, const Eigen::Matrix<double, kN, 1>& x) {
  Eigen::Vector3d q = T_cw * Eigen::Vector3d(x.head<3>());
  q.z() = std::max(q.z(), 1e-3);
  return q;
}

}  // namespace

double JointUkf::update_bearing(const Eigen::Isometry3d& T_cw, const Eigen::Vector2d& xy, double sigma,
                                double max_mahalanobis_sq) {
  const auto h = [&T_cw](const Eigen::Matrix<double, kN, 1>& x) -> Eigen::Vector2d {
    const Eigen::Vector3d q = in_camera(T_cw, x);
    return q.head<2>() / q.z();
  };
  const Eigen::Matrix2d R = sigma * sigma * Eigen::Matrix2d::Identity();
  return apply(innovation<2>(h, xy, R), max_mahalanobis_sq);
}

namespace {

// The range |p_camera| of the joint from a camera's centre, as a 1-vector.
struct RangeFrom {
  const Eigen::Isometry3d& T_cw;
  Eigen::Matrix<double, 1, 1> operator()(const Eigen::Matrix<double, kN, 1>& x) const {
    return Eigen::Matrix<double, 1, 1>((T_cw * Eigen::Vector3d(x.head<3>())).norm());
  }
};

}  // namespace

double JointUkf::update_range(const Eigen::Isometry3d& T_cw, double range_m, double sigma_m,
                              double max_mahalanobis_sq) {
  return apply(innovation<1>(RangeFrom{T_cw}, Eigen::Matrix<double, 1, 1>(range_m),
                             Eigen::Matrix<double, 1, 1>(sigma_m * sigma_m)),
               max_mahalanobis_sq);
}

double JointUkf::range_mahalanobis_sq(const Eigen::Isometry3d& T_cw, double range_m, double sigma_m) const {
  return innovation<1>(RangeFrom{T_cw}, Eigen::Matrix<double, 1, 1>(range_m),
                       Eigen::Matrix<double, 1, 1>(sigma_m * sigma_m))
      .mahalanobis_sq;
}

}  // namespace mvskel::tracker::fusion
