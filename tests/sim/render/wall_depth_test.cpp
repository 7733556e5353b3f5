// A flat wall at z in {1, 2, 3, 4} m facing the camera, tilted by 0, 30 and 60 degrees: every
// pixel that sees it carries the analytic plane's z to 1 mm and the analytic cos(incidence), in
// the Kinect v2 depth camera (with its lens distortion) and in colour cameras with and without
// distortion.
#include <cmath>
#include <memory>
#include <numbers>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/renderer.hpp"
#include "test_meshes.hpp"

namespace mvskel::sim::render {
namespace {

constexpr double kHalfSizeM = 10.0;      // the wall is 20 m x 20 m
constexpr double kCheckedRangeM = 8.0;   // pixels whose analytic hit lies beyond are not checked

struct Wall {
  Eigen::Vector3d point_camera;   // where the optical axis meets it
  Eigen::Vector3d normal_camera;  // towards the camera
  Eigen::Vector3d e1, e2;         // in-plane axes
};

// Tilted by theta about an axis in the image plane that is neither x nor y, so both image
// directions are exercised.
Wall make_wall(double z_m, double theta_deg) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.6, 0.8, 0.0);
  const Eigen::Matrix3d R(Eigen::AngleAxisd(theta_deg * std::numbers::pi / 180.0, axis));
  Wall w;
  w.point_camera = Eigen::Vector3d(0, 0, z_m);
  w.normal_camera = R * Eigen::Vector3d(0, 0, -1);
  w.e1 = R * Eigen::Vector3d(0, 1, 0);
  w.e2 = R * Eigen::Vector3d(1, 0, 0);  // e1 x e2 = R (0, 0, -1): faces the camera
  return w;
}

core::Isometry3 camera_pose() { return core::look_at({0.7, -1.2, 1.6}, {2.5, 1.0, 1.1}); }

TriangleMesh wall_mesh_world(const Wall& w, const core::Isometry3& T_world_camera) {
  TriangleMesh mesh;
  test::add_quad(mesh, T_world_camera * w.point_camera, T_world_camera.linear() * w.e1, T_world_camera.linear() * w.e2,
                 kHalfSizeM, kHalfSizeM, Rgb8{128, 128, 128}, core::BodyPart::None);
  return mesh;
}

struct PlaneCheck {
  int expected = 0;     // pixels whose ray hits the wall within kCheckedRangeM
  int missing = 0;      // of those, rendered as nothing
  int checked = 0;      // rendered pixels compared
  double max_depth_error_m = 0;
  double max_cos_error = 0;
  int stray = 0;        // rendered where the ray does not meet the plane in front of the camera
};

// Compares a rendered depth (and cos(incidence), if given) image with the analytic wall.
PlaneCheck check_plane(const core::PinholeCamera& cam, const Wall& w, const cv::Mat& depth,
                       const cv::Mat* cos_incidence) {
  PlaneCheck c;
  const double d = w.normal_camera.dot(w.point_camera);
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d r = core::unproject(cam, Eigen::Vector2d(u, v), 1.0);  // (x, y, 1): t is z
      const double denominator = w.normal_camera.dot(r);
      const double z = denominator != 0 ? d / denominator : -1;
      const float rendered = depth.at<float>(v, u);
      if (z <= 0) {
        if (rendered > 0) ++c.stray;
        continue;
      }
      const Eigen::Vector3d in_plane = z * r - w.point_camera;
      // Near the wall's edges a pixel may see the edge: keep 3 pixel footprints (on the wall) away.
      const double cos_expected = std::abs(denominator) / r.norm();
      const double margin_m = 3 * z * r.norm() / (cam.fx_px * cos_expected);
      const bool inside = std::abs(in_plane.dot(w.e1)) < kHalfSizeM - margin_m &&
                          std::abs(in_plane.dot(w.e2)) < kHalfSizeM - margin_m;
      if (!inside || z > kCheckedRangeM) continue;
      ++c.expected;
      if (!(rendered > 0)) {
        ++c.missing;
        continue;
      }
      ++c.checked;
      c.max_depth_error_m = std::max(c.max_depth_error_m, std::abs(rendered - z));
      if (cos_incidence) {
        c.max_cos_error = std::max(c.max_cos_error, std::abs(cos_incidence->at<float>(v, u) - cos_expected));
      }
    }
  return c;
}

class WallDepth : public ::testing::TestWithParam<std::tuple<double, double>> {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> WallDepth::renderer_;

TEST_P(WallDepth, DepthCameraSeesTheAnalyticPlaneThroughTheKinectLens) {
  const auto [z_m, theta_deg] = GetParam();
  const Wall wall = make_wall(z_m, theta_deg);
  const core::KinectCalibration kinect = core::kinect_v2_preset();
  ASSERT_FALSE(kinect.depth.distortion.is_zero());
  const core::Isometry3 T_world_depth = camera_pose();
  const TriangleMesh mesh = wall_mesh_world(wall, T_world_depth);
  renderer_->set_scene_meshes({&mesh, 1});
  DepthView view;
  renderer_->render_depth(kinect.depth, T_world_depth, {}, view);
  ASSERT_EQ(view.depth_m.size(), cv::Size(512, 424));
  const PlaneCheck c = check_plane(kinect.depth, wall, view.depth_m, &view.cos_incidence);
  EXPECT_GT(c.expected, 512 * 424 / 3);
  EXPECT_EQ(c.missing, 0);
  EXPECT_EQ(c.stray, 0);
  EXPECT_LT(c.max_depth_error_m, 1e-3) << "z " << z_m << " theta " << theta_deg;
  // Labels and surface attributes come from the nearest ideal pixel, at most ~0.7 px from the
  // pixel's own ray: the incidence angle differs by at most ~0.7 / fx rad there.
  EXPECT_LT(c.max_cos_error, 0.004) << "z " << z_m << " theta " << theta_deg;
  EXPECT_EQ(cv::countNonZero(view.instance), 0);
  EXPECT_EQ(cv::countNonZero(view.part), 0);
}

TEST_P(WallDepth, ColourCameraSeesTheAnalyticPlaneWithAndWithoutDistortion) {
  const auto [z_m, theta_deg] = GetParam();
  const Wall wall = make_wall(z_m, theta_deg);
  core::PinholeCamera plain = core::kinect_v2_preset(core::ColourResolution::QHD540p).colour;
  core::PinholeCamera distorted = plain;
  distorted.distortion = {0.06, -0.09, 0.0012, -0.0008, 0.02};
  const core::Isometry3 T_world_colour = camera_pose();
  const TriangleMesh mesh = wall_mesh_world(wall, T_world_colour);
  renderer_->set_scene_meshes({&mesh, 1});
  for (const core::PinholeCamera& cam : {plain, distorted}) {
    ColourView view;
    renderer_->render_colour(cam, T_world_colour, {}, view);
    ASSERT_EQ(view.bgr.size(), cv::Size(960, 540));
    ASSERT_EQ(view.bgr.type(), CV_8UC3);
    const PlaneCheck c = check_plane(cam, wall, view.depth_m, nullptr);
    EXPECT_GT(c.expected, 960 * 540 / 3);
    EXPECT_EQ(c.missing, 0);
    EXPECT_EQ(c.stray, 0);
    EXPECT_LT(c.max_depth_error_m, 1e-3) << "z " << z_m << " theta " << theta_deg << " k1 " << cam.distortion.k1;
  }
}

INSTANTIATE_TEST_SUITE_P(DistancesAndTilts, WallDepth,
                         ::testing::Combine(::testing::Values(1.0, 2.0, 3.0, 4.0), ::testing::Values(0.0, 30.0, 60.0)));

}  // namespace
}  // namespace mvskel::sim::render
