// The measurement model's calibration (measurement_calibration.hpp): per joint the inward offset
// and the robust spreads across and along the viewing ray, as functions of depth, recovered from
// synthetic keypoints whose errors are known.
#include <cmath>

#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/tracker/detector/measurement_calibration.hpp"

namespace mvskel::tracker::detector {
namespace {

TEST(FitSpread, RecoversALinearAndAQuadraticGrowthWithDepth) {
  core::Rng rng(5);
  std::vector<double> z, lat, dep;
  for (int i = 0; i < 40000; ++i) {
    const double zi = rng.uniform(1.0, 5.0);
    z.push_back(zi);
    lat.push_back(rng.normal(0.0, 0.01 + 0.004 * zi));
    dep.push_back(0.05 + rng.normal(0.0, 0.01 + 0.002 * zi * zi));
  }
  const auto a = fit_spread(z, lat, 0.0, false, 0.5, 20);
  EXPECT_NEAR(a[0], 0.01, 0.002);
  EXPECT_NEAR(a[1], 0.004, 0.0006);
  const auto b = fit_spread(z, dep, 0.05, true, 0.5, 20);
  EXPECT_NEAR(b[0], 0.01, 0.002);
  EXPECT_NEAR(b[1], 0.002, 0.0003);
}

TEST(FitSpread, IsRobustToAFewFarOutliersAndFallsBackToAConstant) {
  core::Rng rng(6);
  std::vector<double> z, v;
  for (int i = 0; i < 20000; ++i) {
    z.push_back(rng.uniform(1.0, 5.0));
    // 10 % on the wall behind, a metre off: a mean-square fit would read them as noise.
    v.push_back(rng.uniform() < 0.1 ? 1.0 : rng.normal(0.0, 0.02));
  }
  const auto s = fit_spread(z, v, 0.0, false, 0.5, 20);
  EXPECT_NEAR(s[0] + 3.0 * s[1], 0.0225, 0.004);  // inflated by the outliers' share only
  EXPECT_LT(s[1], 0.002);
  // Spreads that fall with depth are read as a constant; no samples give zeros.
  std::vector<double> zf, vf;
  for (int i = 0; i < 4000; ++i) {
    zf.push_back(rng.uniform(1.0, 5.0));
    vf.push_back(rng.normal(0.0, 0.06 - 0.01 * zf.back()));
  }
  EXPECT_EQ(fit_spread(zf, vf, 0.0, false, 0.5, 20)[1], 0.0);
  EXPECT_EQ(fit_spread({}, {}, 0.0, false, 0.5, 20), (std::array<double, 2>{0.0, 0.0}));
  EXPECT_THROW(fit_spread({1.0}, {}, 0.0, false, 0.5, 20), std::invalid_argument);
}

TEST(MeasurementCalibrator, RecoversOffsetsAndSpreadsPerJointAndCountsOtherSurfaces) {
  core::Rng rng(7);
  MeasurementCalibrator c;
  for (int i = 0; i < 30000; ++i) {
    const core::Joint j = static_cast<core::Joint>(rng.below(core::kNumJoints));
    const Eigen::Vector3d p_true(rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0), rng.uniform(1.5, 4.5));
    const Eigen::Vector3d ray = p_true.normalized();
    Eigen::Vector3d across = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * 0.015;
    across -= across.dot(ray) * ray;
    // The keypoint's ray misses the joint by `across`; the lifted point lies on it, `offset` in
    // front of the joint (plus depth noise), or on the wall 1 m behind (5 %).
    const Eigen::Vector3d seen = p_true + across;
    const Eigen::Vector2d bearing = seen.head<2>() / seen.z();
    const double offset = 0.02 * (core::index(j) % 8 + 1);
    const double along = rng.uniform() < 0.05 ? -1.0 : offset + rng.normal(0.0, 0.01);
    const Eigen::Vector3d lifted = seen.normalized() * (seen.norm() - along);
    c.add(j, bearing, &lifted, p_true);
  }
  const auto fit = c.fit();
  for (int j = 0; j < core::kNumJoints; ++j) {
    // Left and right share one fit: their offsets were drawn alike only for the pairs whose
    // indices agree modulo 8 (the test's offsets), so check the pooled value against its sides.
    const JointMeasurementFit& f = fit[j];
    EXPECT_GT(f.depth_samples, 1000);
    EXPECT_NEAR(f.sigma_lateral_m + 3.0 * f.lateral_per_m, 0.015, 0.003) << j;
    EXPECT_NEAR(f.outlier_fraction(), 0.05, 0.02) << j;
  }
  EXPECT_NEAR(fit[core::index(core::Joint::Head)].offset_m, 0.02, 0.002);
  EXPECT_NEAR(fit[core::index(core::Joint::Neck)].offset_m, 0.04, 0.002);
  EXPECT_NEAR(fit[core::index(core::Joint::Head)].sigma_depth_m, 0.01, 0.003);
  EXPECT_EQ(fit[core::index(core::Joint::RWrist)].offset_m, fit[core::index(core::Joint::LWrist)].offset_m);
}

TEST(MeasurementCalibrator, ADetectionPairedWithAnotherFramesTruthIsAnInputError) {
  MeasurementCalibrator c;
  core::Detection d;
  d.camera_index = 0;
  d.frame_index = 3;
  core::FrameTruth t;
  t.camera_index = 0;
  t.frame_index = 4;
  EXPECT_THROW(c.add(d, t, core::kinect_v2_preset().colour, 0.5), core::InputError);
}

}  // namespace
}  // namespace mvskel::tracker::detector
