#pragma once
// Analytic DepthViews for the sensor-model tests and benchmark: planes seen by a pinhole camera,
// built from the camera's rays (no renderer involved).
#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "mvskel/core/camera.hpp"
#include "mvskel/sim/render/rendered_view.hpp"

namespace mvskel::sim::sensor::testing {

// A small camera: a narrow field of view, so incidence is nearly uniform across the image.
inline core::PinholeCamera small_camera(int size_px = 32) {
  core::PinholeCamera c;
  c.width_px = c.height_px = size_px;
  c.fx_px = c.fy_px = 365.456;
  c.cx_px = c.cy_px = (size_px - 1) / 2.0;
  return c;
}

inline render::DepthView empty_view(const core::PinholeCamera& cam) {
  render::DepthView v;
  v.depth_m = cv::Mat::zeros(cam.height_px, cam.width_px, CV_32FC1);
  v.cos_incidence = cv::Mat::zeros(cam.height_px, cam.width_px, CV_32FC1);
  v.albedo = cv::Mat::zeros(cam.height_px, cam.width_px, CV_32FC1);
  v.instance = cv::Mat::zeros(cam.height_px, cam.width_px, CV_16UC1);
  v.part = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8UC1);
  return v;
}

// Paints the plane n . p = n . p0 (camera frame) into pixels where it is nearer than what is
// there (or where nothing is), restricted to pixels whose hit point satisfies `inside`.
template <class Inside>
void paint_plane(const core::PinholeCamera& cam, const Eigen::Vector3d& n_unnormalised, const Eigen::Vector3d& p0,
                 float albedo, render::DepthView& view, Inside inside) {
  const Eigen::Vector3d n = n_unnormalised.normalized();
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d ray = core::unproject(cam, Eigen::Vector2d(u, v), 1.0);  // z = 1
      const double denom = n.dot(ray);
      if (std::fabs(denom) < 1e-9) continue;
      const double z = n.dot(p0) / denom;
      if (!(z > 0)) continue;
      if (!inside(Eigen::Vector3d(ray * z))) continue;
      float& zd = view.depth_m.at<float>(v, u);
      if (zd > 0 && zd <= z) continue;
      zd = static_cast<float>(z);
      view.cos_incidence.at<float>(v, u) = static_cast<float>(std::fabs(denom) / ray.norm());
      view.albedo.at<float>(v, u) = albedo;
    }
  }
}

// A flat wall through (0, 0, z_m), turned by theta_deg about the camera's y axis (so the
// incidence angle on the optical axis is theta).
inline render::DepthView wall_view(const core::PinholeCamera& cam, double z_m, double theta_deg, float albedo = 0.8f) {
  render::DepthView v = empty_view(cam);
  const double t = theta_deg * std::numbers::pi / 180.0;
  paint_plane(cam, Eigen::Vector3d(std::sin(t), 0, -std::cos(t)), Eigen::Vector3d(0, 0, z_m), albedo, v,
              [](const Eigen::Vector3d&) { return true; });
  return v;
}

// Fronto-parallel step: columns u < edge_u at z_near_m, the others at z_far_m.
inline render::DepthView step_view(const core::PinholeCamera& cam, int edge_u, float z_near_m, float z_far_m) {
  render::DepthView v = empty_view(cam);
  for (int r = 0; r < cam.height_px; ++r)
    for (int u = 0; u < cam.width_px; ++u) {
      v.depth_m.at<float>(r, u) = u < edge_u ? z_near_m : z_far_m;
      v.cos_incidence.at<float>(r, u) = 1.0f;
      v.albedo.at<float>(r, u) = 0.8f;
    }
  return v;
}

// A room-like view for benchmarks: a back wall at 4 m turned by 20 deg, a floor 1.2 m below the
// camera, and a dark 0.5 x 1.7 m box (a person stand-in) at 2 m.
inline render::DepthView room_view(const core::PinholeCamera& cam) {
  render::DepthView v = empty_view(cam);
  paint_plane(cam, {0.34, 0, -0.94}, {0, 0, 4.0}, 0.8f, v, [](const Eigen::Vector3d&) { return true; });
  paint_plane(cam, {0, -1, 0}, {0, 1.2, 0}, 0.5f, v, [](const Eigen::Vector3d&) { return true; });
  paint_plane(cam, {0, 0, -1}, {0, 0, 2.0}, 0.08f, v,
              [](const Eigen::Vector3d& p) { return std::fabs(p.x()) < 0.25 && p.y() > -0.5 && p.y() < 1.2; });
  return v;
}

}  // namespace mvskel::sim::sensor::testing
