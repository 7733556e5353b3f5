// Depth -> colour registration against analytic scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "analytic_views.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/sensor/registration.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"

namespace mvskel::sim::sensor {
namespace {

using testing::empty_view;
using testing::paint_plane;

auto everywhere = [](const Eigen::Vector3d&) { return true; };

// The plane Z = z_colour_m of the colour frame, as the depth camera sees it.
render::DepthView colour_fronto_plane(const core::KinectCalibration& k, double z_colour_m) {
  render::DepthView v = empty_view(k.depth);
  const core::Isometry3 T_depth_colour = k.T_colour_depth.inverse();
  const Eigen::Vector3d n_depth = T_depth_colour.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p_depth = T_depth_colour * Eigen::Vector3d(0, 0, z_colour_m);
  paint_plane(k.depth, n_depth, p_depth, 0.8f, v, everywhere);
  return v;
}

// Colour pixels whose plane point the depth camera sees at least `margin_px` inside its image must
// all be registered, with the plane's depth.
void expect_plane_registered(const core::KinectCalibration& k, const cv::Mat& reg, double z_colour_m, double tol_m) {
  ASSERT_EQ(reg.rows, k.colour.height_px);
  ASSERT_EQ(reg.cols, k.colour.width_px);
  const core::Isometry3 T_depth_colour = k.T_colour_depth.inverse();
  const double margin_px = 2.0;
  int seen = 0, missing = 0;
  for (int v = 0; v < reg.rows; ++v)
    for (int u = 0; u < reg.cols; ++u) {
      const float z = reg.at<float>(v, u);
      if (z != 0.0f) {
        ASSERT_NEAR(z, z_colour_m, tol_m) << u << "," << v;
      }
      const Eigen::Vector3d p_colour = core::unproject(k.colour, Eigen::Vector2d(u, v), z_colour_m);
      const Eigen::Vector2d uv_depth = core::project(k.depth, T_depth_colour * p_colour);
      if (uv_depth.x() < margin_px || uv_depth.y() < margin_px || uv_depth.x() > k.depth.width_px - 1 - margin_px ||
          uv_depth.y() > k.depth.height_px - 1 - margin_px)
        continue;
      ++seen;
      missing += z == 0.0f;
    }
  EXPECT_GT(seen, reg.total() / 3);
  EXPECT_EQ(missing, 0) << "of " << seen;
}

TEST(Registration, FrontoParallelPlaneHasTheExtrinsicsDepth) {
  const core::KinectCalibration k = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  const Registration reg(k);
  render::DepthView v = empty_view(k.depth);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, 2.0}, 0.8f, v, everywhere);
  // R = I in the preset: the colour-frame depth is z + t_z.
  expect_plane_registered(k, reg.apply(v.depth_m), 2.0 + k.T_colour_depth.translation().z(), 1e-5);
}

TEST(Registration, RotatedExtrinsicAndDistortedColourLens) {
  for (auto res : {core::ColourResolution::QHD540p, core::ColourResolution::Full1080p}) {
    core::KinectCalibration k = core::kinect_v2_preset(res);
    k.T_colour_depth.linear() =
        (Eigen::AngleAxisd(0.07, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX())).toRotationMatrix();
    k.colour.distortion = {0.04, -0.02, 0.0005, -0.0003, 0.0};
    const Registration reg(k);
    expect_plane_registered(k, reg.apply(colour_fronto_plane(k, 2.5).depth_m), 2.5, 2e-5);
  }
}

TEST(Registration, DepthShiftIsAddedFirst) {
  core::KinectCalibration k = core::kinect_v2_preset();
  k.depth_shift_m = 0.03;
  render::DepthView v = empty_view(k.depth);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, 1.97}, 0.8f, v, everywhere);
  expect_plane_registered(k, Registration(k).apply(v.depth_m), 2.0 + k.T_colour_depth.translation().z(), 1e-5);
}

TEST(Registration, OcclusionKeepsTheNearerSurfaceWithoutBleeding) {
  const core::KinectCalibration k = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  const double z_fg = 1.2, z_bg = 3.0, half = 0.3;
  auto in_square = [&](const Eigen::Vector3d& p_depth) {
    return std::fabs(p_depth.x()) < half && std::fabs(p_depth.y()) < half;
  };
  render::DepthView v = empty_view(k.depth);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, z_bg}, 0.8f, v, everywhere);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, z_fg}, 0.8f, v, in_square);
  const cv::Mat reg = Registration(k).apply(v.depth_m);

  // Analytic colour image: what each colour ray hits first (R = I, so depth-frame planes are
  // colour-frame planes shifted by t), and whether the depth camera sees that point.
  const Eigen::Vector3d t = k.T_colour_depth.translation();
  const float zc_fg = static_cast<float>(z_fg + t.z()), zc_bg = static_cast<float>(z_bg + t.z());
  cv::Mat truth(reg.size(), CV_8UC1);  // 2 = foreground, 1 = background seen by depth, 0 = shadow
  for (int r = 0; r < reg.rows; ++r)
    for (int u = 0; u < reg.cols; ++u) {
      const Eigen::Vector3d p_fg = core::unproject(k.colour, Eigen::Vector2d(u, r), zc_fg) - t;
      if (in_square(p_fg)) {
        truth.at<std::uint8_t>(r, u) = 2;
        continue;
      }
      const Eigen::Vector3d p_bg = core::unproject(k.colour, Eigen::Vector2d(u, r), zc_bg) - t;
      truth.at<std::uint8_t>(r, u) = in_square(p_bg * (z_fg / p_bg.z())) ? 0 : 1;
    }
  auto near_label = [&](int r, int u, std::uint8_t label) {  // within 1 colour px
    for (int dr = -1; dr <= 1; ++dr)
      for (int du = -1; du <= 1; ++du) {
        const int rr = std::clamp(r + dr, 0, reg.rows - 1), uu = std::clamp(u + du, 0, reg.cols - 1);
        if (truth.at<std::uint8_t>(rr, uu) == label) return true;
      }
    return false;
  };
  int fg = 0, shadow = 0;
  for (int r = 0; r < reg.rows; ++r)
    for (int u = 0; u < reg.cols; ++u) {
      const float z = reg.at<float>(r, u);
      const std::uint8_t label = truth.at<std::uint8_t>(r, u);
      bool boundary = false;  // a neighbour with another label
      for (std::uint8_t other = 0; other < 3; ++other)
        if (other != label && near_label(r, u, other)) boundary = true;
      if (z == zc_fg) {
        ASSERT_TRUE(label == 2 || near_label(r, u, 2)) << "foreground bled to " << u << "," << r;
      }
      if (boundary) continue;
      if (label == 2) {
        ++fg;
        ASSERT_EQ(z, zc_fg) << "z-buffer lost the nearer surface at " << u << "," << r;
      } else if (label == 0) {
        ++shadow;
        ASSERT_EQ(z, 0.0f) << "occlusion shadow filled at " << u << "," << r;
      } else if (z != 0.0f) {
        ASSERT_NEAR(z, zc_bg, 1e-5);
      }
    }
  EXPECT_GT(fg, 10000);
  EXPECT_GT(shadow, 500);  // ~0.05 m baseline: a visible shadow strip beside the square
}

TEST(Registration, NothingOutsideTheColourImageAndNoDataStaysEmpty) {
  const core::KinectCalibration k = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  const Registration reg(k);
  // The depth camera's top rows see above the colour camera's field of view (60 vs 54 deg).
  render::DepthView v = empty_view(k.depth);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, 2.0}, 0.8f, v, everywhere);
  v.depth_m.rowRange(8, v.depth_m.rows).setTo(0.0f);
  cv::Mat out = reg.apply(v.depth_m);
  EXPECT_EQ(out.rows, k.colour.height_px);
  EXPECT_EQ(out.cols, k.colour.width_px);
  EXPECT_EQ(cv::countNonZero(out), 0);
  // NaN, infinite and negative depths register nowhere.
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -2.0f};
  for (float b : bad) {
    v.depth_m.setTo(b);
    reg.apply(v.depth_m, out);
    EXPECT_EQ(cv::countNonZero(out), 0) << b;
  }
}

}  // namespace
}  // namespace mvskel::sim::sensor

namespace mvskel::sim::sensor {
namespace {

TEST(MeasureFrame, CarriesTheCaptureAndRegistersTheMeasuredDepth) {
  const core::KinectCalibration k = core::kinect_v2_preset(core::ColourResolution::QHD540p);
  const SensorModel model(*sensor_preset("kinect_v2"), k.depth);
  const Registration reg(k);
  render::DepthView depth = empty_view(k.depth);
  paint_plane(k.depth, {0, 0, -1}, {0, 0, 2.0}, 0.8f, depth, everywhere);
  render::ColourView colour;
  colour.bgr = cv::Mat(k.colour.height_px, k.colour.width_px, CV_8UC3, cv::Scalar(90, 120, 150));
  const Capture capture{2, 17, 0.5671, 0.5691};
  const core::RgbdFrame f = measure_frame(model, reg, depth, colour, capture, "kinect_c", 42);
  EXPECT_EQ(f.camera_index, 2);
  EXPECT_EQ(f.camera_name, "kinect_c");
  EXPECT_EQ(f.frame_index, 17u);
  EXPECT_EQ(f.stamp_s, 0.5671);
  EXPECT_EQ(f.colour_stamp_s, 0.5691);
  const FrameSeed seed{42, 2, 17};
  const cv::Mat d = model.measure_depth(depth, seed);
  EXPECT_EQ(cv::norm(f.depth_m, d, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(f.registered_depth_m, reg.apply(d), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(f.colour_bgr, model.add_colour_noise(colour.bgr, seed), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(f.colour_bgr, colour.bgr, cv::NORM_INF), 0.0);  // noise was added
}

}  // namespace
}  // namespace mvskel::sim::sensor
