#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "support/alloc_counter.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"

namespace mvskel::tracker::fusion {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The textbook linear Kalman filter for the same model, written independently of the UKF.
struct ExactKalman {
  Vec6 x;
  Mat6 P;
  void predict(double dt, double q) {
    Mat6 F = Mat6::Identity();
    F.topRightCorner<3, 3>() = dt * Eigen::Matrix3d::Identity();
    Mat6 Q = Mat6::Zero();
    Q.topLeftCorner<3, 3>() = q * dt * dt * dt / 3.0 * Eigen::Matrix3d::Identity();
    Q.topRightCorner<3, 3>() = q * dt * dt / 2.0 * Eigen::Matrix3d::Identity();
    Q.bottomLeftCorner<3, 3>() = q * dt * dt / 2.0 * Eigen::Matrix3d::Identity();
    Q.bottomRightCorner<3, 3>() = q * dt * Eigen::Matrix3d::Identity();
    x = F * x;
    P = F * P * F.transpose() + Q;
  }
  void update(const Eigen::Vector3d& z, const Eigen::Matrix3d& R) {
    Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
    H.leftCols<3>().setIdentity();
    const Eigen::Matrix3d S = H * P * H.transpose() + R;
    const Eigen::Matrix<double, 6, 3> K = P * H.transpose() * S.inverse();
    x += K * (z - H * x);
    P = (Mat6::Identity() - K * H) * P;
    P = 0.5 * (P + P.transpose()).eval();
  }
};

Eigen::Matrix3d random_spd(core::Rng& rng, double lo_sigma, double hi_sigma) {
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A.data()[i] = rng.normal();
  const Eigen::Matrix3d Qr = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
  Eigen::Vector3d s;
  for (int i = 0; i < 3; ++i) s[i] = std::pow(rng.uniform(lo_sigma, hi_sigma), 2);
  return Qr * s.asDiagonal() * Qr.transpose();
}

void expect_ukf_equals_kalman(const UkfParams& params, std::uint64_t seed) {
  core::Rng rng(seed);
  JointUkf ukf(params);
  ExactKalman kf;
  const double q = 100.0 / 30.0;
  const Eigen::Vector3d p0(1.0, -2.0, 1.3);
  const Eigen::Matrix3d R0 = random_spd(rng, 0.01, 0.1);
  ukf.initialise(0.0, p0, R0, 1.0);
  kf.x << p0, Eigen::Vector3d::Zero();
  kf.P = Mat6::Zero();
  kf.P.topLeftCorner<3, 3>() = R0;
  kf.P.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity();
  double t = 0.0;
  Eigen::Vector3d truth = p0, v(0.5, 0.2, 0.0);
  for (int step = 0; step < 10000; ++step) {
    const double dt = rng.uniform(0.001, 0.1);
    t += dt;
    truth += v * dt;
    ukf.predict(t, q);
    kf.predict(dt, q);
    const Eigen::Matrix3d R = random_spd(rng, 0.005, 0.2);
    const Eigen::Vector3d z = truth + Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 0.05;
    const double d2 = ukf.update(z, R);
    kf.update(z, R);
    ASSERT_GE(d2, 0.0);
    ASSERT_LT((ukf.x() - kf.x).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
    ASSERT_LT((ukf.P() - kf.P).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, kf.P.cwiseAbs().maxCoeff())) << "step " << step;
  }
}

TEST(JointUkf, MatchesExactKalmanFilterOnTheLinearModelDefaultSigmaPoints) { expect_ukf_equals_kalman({}, 1); }

TEST(JointUkf, MatchesExactKalmanFilterWithOtherSigmaPointScalings) {
  expect_ukf_equals_kalman({0.5, 2.0, 1.0}, 2);
  expect_ukf_equals_kalman({1.0, 0.0, -3.0 + 6.5}, 3);  // Julier-style kappa
}

TEST(JointUkf, CovarianceStaysSymmetricPositiveDefiniteOverLongIrregularRuns) {
  core::Rng rng(11);
  JointUkf ukf;
  ukf.initialise(0.0, Eigen::Vector3d(0, 0, 1), 0.001 * Eigen::Matrix3d::Identity(), 1.0);
  double t = 0.0;
  for (int step = 0; step < 30000; ++step) {
    // Mostly camera-rate intervals, sometimes near-zero ones (two cameras at once), sometimes gaps.
    const double u = rng.uniform();
    const double dt = u < 0.1 ? rng.uniform(0.0, 1e-6) : u < 0.98 ? rng.uniform(0.005, 0.05) : rng.uniform(0.5, 5.0);
    t += dt;
    ukf.predict(t, 3.3);
    if (rng.bernoulli(0.9)) ukf.update(Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()), random_spd(rng, 1e-4, 0.5));
    const Mat6& P = ukf.P();
    ASSERT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0) << "step " << step;
    ASSERT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(P).eigenvalues().minCoeff(), 0.0) << "step " << step;
    ASSERT_TRUE(ukf.x().allFinite());
  }
}

TEST(JointUkf, PredictedDoesNotChangeTheFilterAndEqualsPredict) {
  JointUkf a;
  a.initialise(1.0, Eigen::Vector3d(1, 2, 3), 0.01 * Eigen::Matrix3d::Identity(), 1.0);
  a.update(Eigen::Vector3d(1.1, 2, 3), 0.01 * Eigen::Matrix3d::Identity());
  const JointUkf before = a;
  JointUkf::State x;
  JointUkf::Covariance P;
  a.predicted(1.5, 2.0, x, P);
  EXPECT_EQ(a.x(), before.x());
  EXPECT_EQ(a.P(), before.P());
  a.predict(1.5, 2.0);
  EXPECT_EQ(a.x(), x);
  EXPECT_EQ(a.P(), P);
  EXPECT_EQ(a.stamp_s(), 1.5);
  a.predicted(1.0, 2.0, x, P);  // earlier than the filter: no backwards prediction
  EXPECT_EQ(x, a.x());
}

TEST(JointUkf, ProcessNoiseAddsUpOverSplitIntervals) {
  // The continuous white-acceleration model: predicting 0.1 s in one step or in two of 0.05 s
  // gives the same covariance (a discrete per-step model would not).
  JointUkf one, two;
  for (JointUkf* f : {&one, &two}) f->initialise(0.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity(), 1.0);
  one.predict(0.1, 3.0);
  two.predict(0.05, 3.0);
  two.predict(0.1, 3.0);
  EXPECT_LT((one.P() - two.P()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(JointUkf, PredictAndUpdateDoNotAllocate) {
  JointUkf f;
  f.initialise(0.0, Eigen::Vector3d::Zero(), 0.01 * Eigen::Matrix3d::Identity(), 1.0);
  const std::size_t before = test::allocations();
  for (int i = 1; i < 1000; ++i) {
    f.predict(i / 30.0, 3.0);
    f.update(Eigen::Vector3d(0.01 * i, 0, 0), 0.001 * Eigen::Matrix3d::Identity());
  }
  EXPECT_EQ(test::allocations(), before);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
