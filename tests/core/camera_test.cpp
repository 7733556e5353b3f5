// Pinhole + Brown distortion: round-trip properties over whole images, for the Kinect v2 presets
// and for the real calibrated unit of tests/fixtures/iai_kinect2.
#include <cstdio>

#include <gtest/gtest.h>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/core/rig.hpp"
#include "test_util.hpp"

namespace mvskel::core {
namespace {

struct NamedCamera {
  std::string name;
  PinholeCamera camera;
};

std::vector<NamedCamera> cameras_under_test() {
  const KinectCalibration full = kinect_v2_preset(ColourResolution::Full1080p);
  const KinectCalibration qhd = kinect_v2_preset(ColourResolution::QHD540p);
  const KinectCalibration unit = io::read_iai_kinect2(test::fixture("iai_kinect2/001530565347"));
  return {{"preset depth", full.depth},   {"preset colour 1080p", full.colour}, {"preset colour qhd", qhd.colour},
          {"unit depth", unit.depth},     {"unit colour 1080p", unit.colour}};
}

// A dense grid over the whole image: every 2nd pixel, plus the last row and column.
std::vector<double> grid_coordinates(int size) {
  std::vector<double> c;
  for (int i = 0; i < size; i += 2) c.push_back(i);
  if (c.back() != size - 1) c.push_back(size - 1);
  return c;
}

template <class F>
void for_dense_grid(const PinholeCamera& cam, F&& f) {
  for (double v : grid_coordinates(cam.height_px))
    for (double u : grid_coordinates(cam.width_px)) f(Eigen::Vector2d(u, v));
}

TEST(PinholeCamera, ProjectOfUnprojectIsIdentityOverTheWholeImage) {
  for (const auto& [name, cam] : cameras_under_test()) {
    double worst_px = 0;
    int n = 0;
    for_dense_grid(cam, [&](const Eigen::Vector2d& uv) {
      for (double z : {0.5, 2.0, 4.5}) {
        const Eigen::Vector3d p = unproject(cam, uv, z);
        ASSERT_NEAR(p.z(), z, 1e-12);
        worst_px = std::max(worst_px, (project(cam, p) - uv).norm());
        ++n;
      }
    });
    EXPECT_LT(worst_px, 1e-6) << name;
    std::printf("  %-20s worst project(unproject(uv)) - uv: %.2e px over %d samples\n", name.c_str(), worst_px, n);
    EXPECT_GT(n, 3 * 200 * 200) << name << ": grid too coarse";
  }
}

TEST(PinholeCamera, DistortionRoundTripWithinAThousandthOfAPixelOverTheWholeImage) {
  for (const auto& [name, cam] : cameras_under_test()) {
    ASSERT_FALSE(cam.distortion.is_zero() && name.find("unit") != std::string::npos) << name;
    double worst_px = 0;
    for_dense_grid(cam, [&](const Eigen::Vector2d& uv) {
      worst_px = std::max(worst_px, (distort_pixel(cam, undistort_pixel(cam, uv)) - uv).norm());
    });
    EXPECT_LT(worst_px, 1e-3) << name;
    std::printf("  %-20s worst distort(undistort(uv)) - uv: %.2e px\n", name.c_str(), worst_px);
  }
}

TEST(PinholeCamera, UnprojectOfProjectRecoversRandomPointsInTheFieldOfView) {
  Rng rng(11);
  for (const auto& [name, cam] : cameras_under_test()) {
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector2d uv(rng.uniform(0, cam.width_px - 1), rng.uniform(0, cam.height_px - 1));
      const Eigen::Vector3d p = unproject(cam, uv, rng.uniform(0.5, 4.5));
      const Eigen::Vector3d back = unproject(cam, project(cam, p), p.z());
      ASSERT_LT((back - p).norm(), 1e-9) << name << " at " << uv.transpose();
    }
  }
}

TEST(PinholeCamera, DistortionMovesTheKinectDepthCornersByPixelsNotByNothing) {
  // Guards against a round trip that passes because distortion was silently dropped.
  const PinholeCamera depth = kinect_v2_preset().depth;
  const Eigen::Vector2d corner(0, 0);
  EXPECT_GT((undistort_pixel(depth, corner) - corner).norm(), 5.0);
}

TEST(PinholeCamera, ContainsIsHalfOpen) {
  const PinholeCamera depth = kinect_v2_preset().depth;
  EXPECT_TRUE(depth.contains({0, 0}));
  EXPECT_TRUE(depth.contains({511.99, 423.99}));
  EXPECT_FALSE(depth.contains({512, 10}));
  EXPECT_FALSE(depth.contains({-0.01, 10}));
}

TEST(PinholeCamera, QhdPresetIsTheFullLensAtHalfScale) {
  const PinholeCamera full = kinect_v2_preset(ColourResolution::Full1080p).colour;
  const PinholeCamera qhd = kinect_v2_preset(ColourResolution::QHD540p).colour;
  const PinholeCamera scaled = io::scale_to_resolution(full, 960, 540);
  EXPECT_EQ(qhd.width_px, 960);
  EXPECT_EQ(qhd.height_px, 540);
  EXPECT_DOUBLE_EQ(scaled.fx_px, qhd.fx_px);
  EXPECT_DOUBLE_EQ(scaled.cx_px, qhd.cx_px);
  EXPECT_DOUBLE_EQ(scaled.cy_px, qhd.cy_px);
  // The same ray lands on the same place of the picture at both sizes.
  const Eigen::Vector3d p(0.3, -0.2, 2.0);
  const Eigen::Vector2d a = project(full, p), b = project(qhd, p);
  EXPECT_NEAR((a.x() + 0.5) / 2 - 0.5, b.x(), 1e-9);
  EXPECT_NEAR((a.y() + 0.5) / 2 - 0.5, b.y(), 1e-9);
}

}  // namespace
}  // namespace mvskel::core
