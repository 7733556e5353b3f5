// The full kinect_v2 preset against Fankhauser et al. 2015 on rendered walls: the per-pixel
// temporal std of the measured depth over frames, in a 21x21 patch at the image centre, must be
// within 10 % of the reference axial sigma at 1-4 m and 0-70 deg incidence (every effect on, so
// lateral noise, quantisation and the rest may not add to what Fankhauser measured on such
// walls). And the depth-edge behaviour the lateral and flying-pixel stages exist for: mixed and
// jittered pixels at a depth edge, none away from it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <tuple>
#include <vector>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "sim/render/test_meshes.hpp"

namespace mvskel::sim::sensor {
namespace {

using core::BodyPart;
using core::Isometry3;
using core::PinholeCamera;
using render::DepthView;
using render::Renderer;
namespace test = render::test;

constexpr int kPatchHalfPx = 10;  // 21 x 21 pixels
constexpr int kFrames = 40;

class WallNoise : public ::testing::TestWithParam<std::tuple<double, double>> {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> WallNoise::renderer_;

// A 20 m wall through (0, 0, z_m) of the camera frame (= world frame), turned by theta_deg about
// the camera's y axis, so the incidence on the optical axis is theta_deg.
TriangleMesh wall(double z_m, double theta_deg) {
  const double t = theta_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d e1(0, 1, 0), e2(std::cos(t), 0, std::sin(t));  // e1 x e2 faces the camera
  TriangleMesh mesh;
  test::add_quad(mesh, {0, 0, z_m}, e1, e2, 10.0, 10.0, Rgb8{200, 200, 200}, BodyPart::None);
  return mesh;
}

TEST_P(WallNoise, KinectV2TemporalStdIsFankhauserWithinTenPercent) {
  const auto [z_m, theta_deg] = GetParam();
  const PinholeCamera cam = core::kinect_v2_preset().depth;
  const TriangleMesh mesh = wall(z_m, theta_deg);
  renderer_->set_scene_meshes({&mesh, 1});
  DepthView view;
  renderer_->render_depth(cam, Isometry3::Identity(), {}, view);
  const SensorModelParams params = *sensor_preset("kinect_v2");
  const SensorModel kinect(params, cam);
  const SensorModel ideal(*sensor_preset("ideal"), cam);
  const cv::Mat truth = ideal.measure_depth(view, {3, 0, 0});  // the rendered depth, as ideal returns it

  const int u0 = static_cast<int>(std::lround(cam.cx_px)), v0 = static_cast<int>(std::lround(cam.cy_px));
  const cv::Rect patch(u0 - kPatchHalfPx, v0 - kPatchHalfPx, 2 * kPatchHalfPx + 1, 2 * kPatchHalfPx + 1);
  const int n = patch.area();
  std::vector<double> sum(n, 0.0), sum2(n, 0.0);
  std::vector<int> count(n, 0);
  for (int f = 0; f < kFrames; ++f) {
    const cv::Mat m = kinect.measure_depth(view, {3, 0, static_cast<std::uint64_t>(f)});
    for (int i = 0; i < n; ++i) {
      const float z = m.at<float>(patch.y + i / patch.width, patch.x + i % patch.width);
      if (!(z > 0.0f)) continue;  // holes and dropouts are no sample
      const double r = z - truth.at<float>(patch.y + i / patch.width, patch.x + i % patch.width);
      sum[i] += r;
      sum2[i] += r * r;
      ++count[i];
    }
  }
  // Pooled per-pixel temporal variance (each pixel about its own mean) against the reference
  // variance at each pixel's own z and incidence; pooling variances keeps the ratio unbiased.
  double variance = 0.0, reference = 0.0;
  int pixels = 0;
  for (int i = 0; i < n; ++i) {
    if (count[i] < kFrames / 2) continue;
    const int v = patch.y + i / patch.width, u = patch.x + i % patch.width;
    const double mean = sum[i] / count[i];
    variance += (sum2[i] - count[i] * mean * mean) / (count[i] - 1);
    const double sigma = axial_sigma_m(params.depth, truth.at<float>(v, u), view.cos_incidence.at<float>(v, u));
    reference += sigma * sigma;
    ++pixels;
  }
  ASSERT_GT(pixels, n * 9 / 10) << "z " << z_m << " theta " << theta_deg;
  const double ratio = std::sqrt(variance / reference);
  EXPECT_NEAR(ratio, 1.0, 0.10) << "z " << z_m << " m, theta " << theta_deg << " deg: std / Fankhauser";
  std::printf("wall %.0f m %2.0f deg: std %.2f mm, Fankhauser %.2f mm, ratio %.3f\n", z_m, theta_deg,
              1e3 * std::sqrt(variance / pixels), 1e3 * std::sqrt(reference / pixels), ratio);
}

INSTANTIATE_TEST_SUITE_P(DistancesAndTilts, WallNoise,
                         ::testing::Combine(::testing::Values(1.0, 2.0, 3.0, 4.0), ::testing::Values(0.0, 45.0, 70.0)));

// A 0.6 m wide box face at 1.2 m in front of a wall at 3 m. Edge pixels (a 4-neighbour whose true
// depth jumps by more than flying_edge_jump_m) fly, i.e. return a depth more than 5 cm from their
// own true one: mixed with the other surface (flying pixels, probability 0.5) or reading it
// (lateral shift across the edge). Pixels 4 or more pixels away from any edge never do.
TEST(WallNoiseEdges, PixelsFlyAtDepthEdgesOnlyAtThePresetsRate) {
  const PinholeCamera cam = core::kinect_v2_preset().depth;
  TriangleMesh mesh = wall(3.0, 0.0);
  test::add_quad(mesh, {0, 0, 1.2}, {0, 1, 0}, {1, 0, 0}, 0.3, 0.3, Rgb8{200, 200, 200}, BodyPart::None);
  auto renderer = std::make_unique<Renderer>();
  renderer->set_scene_meshes({&mesh, 1});
  DepthView view;
  renderer->render_depth(cam, Isometry3::Identity(), {}, view);
  const SensorModelParams params = *sensor_preset("kinect_v2");
  const SensorModel kinect(params, cam);
  const float jump = static_cast<float>(params.depth.flying_edge_jump_m);

  // Distance in pixels (Chebyshev, up to 4) from each pixel to the nearest edge pixel.
  const cv::Mat& z = view.depth_m;
  cv::Mat edge = cv::Mat::zeros(z.size(), CV_8UC1);
  for (int v = 1; v + 1 < z.rows; ++v)
    for (int u = 1; u + 1 < z.cols; ++u) {
      const float c = z.at<float>(v, u);
      for (float q : {z.at<float>(v, u - 1), z.at<float>(v, u + 1), z.at<float>(v - 1, u), z.at<float>(v + 1, u)})
        if (c > 0 && q > 0 && std::fabs(q - c) > jump) edge.at<std::uint8_t>(v, u) = 1;
    }
  auto near_edge = [&](int v, int u) {
    for (int dv = -3; dv <= 3; ++dv)
      for (int du = -3; du <= 3; ++du) {
        const int vv = v + dv, uu = u + du;
        if (vv >= 0 && uu >= 0 && vv < z.rows && uu < z.cols && edge.at<std::uint8_t>(vv, uu)) return true;
      }
    return false;
  };
  long edge_returns = 0, edge_flying = 0, far_returns = 0, far_flying = 0;
  for (std::uint64_t f = 0; f < 10; ++f) {
    const cv::Mat m = kinect.measure_depth(view, {5, 1, f});
    for (int v = 4; v + 4 < z.rows; ++v)
      for (int u = 4; u + 4 < z.cols; ++u) {
        const float measured = m.at<float>(v, u), truth = z.at<float>(v, u);
        if (!(measured > 0.0f) || !(truth > 0.0f)) continue;
        const bool flies = std::fabs(measured - truth) > 0.05f;
        if (edge.at<std::uint8_t>(v, u)) {
          ++edge_returns;
          edge_flying += flies;
        } else if (!near_edge(v, u)) {
          ++far_returns;
          far_flying += flies;
        }
      }
  }
  ASSERT_GT(edge_returns, 5000);
  ASSERT_GT(far_returns, 1000000);
  EXPECT_EQ(far_flying, 0);
  const double share = static_cast<double>(edge_flying) / static_cast<double>(edge_returns);
  std::printf("edge pixels flying: %.3f (%ld of %ld)\n", share, edge_flying, edge_returns);
  // 0.49 with this scene and seeds.
  EXPECT_GT(share, 0.40);
  EXPECT_LT(share, 0.60);
}

}  // namespace
}  // namespace mvskel::sim::sensor
