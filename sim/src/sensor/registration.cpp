#include "mvskel/sim/sensor/registration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mvskel/core/camera.hpp"

namespace mvskel::sim::sensor {

namespace {

// ceil for floats well inside the int range, without a libm call.
inline int ceil_int(float x) {
  const int i = static_cast<int>(x);
  return i + (x > static_cast<float>(i) ? 1 : 0);
}

// The colour pixel that a colour-frame direction projects to (distortion applied).
Eigen::Vector2d project_direction(const core::PinholeCamera& colour, const Eigen::Vector3d& d) {
  return core::project(colour, d);
}

// Undistorted depth ray (x_n, y_n, 1) through depth pixel (u, v).
Eigen::Vector3d depth_ray(const core::PinholeCamera& depth, double u, double v) {
  return core::unproject(depth, Eigen::Vector2d(u, v), 1.0);
}

bool same_surface(float a, float b) {
  return std::fabs(a - b) <= Registration::kSameSurfaceAbsolute_m + Registration::kSameSurfaceRelative * std::min(a, b);
}

}  // namespace

Registration::Registration(const core::KinectCalibration& calib) : calib_(calib) {
  const auto& depth = calib_.depth;
  const auto& colour = calib_.colour;
  if (depth.width_px <= 0 || depth.height_px <= 0 || colour.width_px <= 0 || colour.height_px <= 0)
    throw std::invalid_argument("Registration: camera sizes must be positive");
  colour_distorted_ = !colour.distortion.is_zero();
  const Eigen::Matrix3d R = calib_.T_colour_depth.linear();
  const int w = depth.width_px, h = depth.height_px;
  lut_.resize(static_cast<std::size_t>(w) * h);
  // Rays through the pixel edges are shared by neighbours: compute each once.
  std::vector<Eigen::Vector2d> edge_u(static_cast<std::size_t>(w + 1));  // colour px of the vertical edges of one row
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u <= w; ++u) edge_u[u] = project_direction(colour, R * depth_ray(depth, u - 0.5, v));
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3d ray = R * depth_ray(depth, u, v);
      const Eigen::Vector2d c = project_direction(colour, ray);
      const Eigen::Vector2d top = project_direction(colour, R * depth_ray(depth, u, v - 0.5));
      const Eigen::Vector2d bottom = project_direction(colour, R * depth_ray(depth, u, v + 0.5));
      PixelLut& e = lut_[static_cast<std::size_t>(v) * w + u];
      e.ray_x = static_cast<float>(ray.x());
      e.ray_y = static_cast<float>(ray.y());
      e.ray_z = static_cast<float>(ray.z());
      e.left_px = static_cast<float>(std::fabs(c.x() - edge_u[u].x()));
      e.right_px = static_cast<float>(std::fabs(edge_u[u + 1].x() - c.x()));
      e.up_px = static_cast<float>(std::fabs(c.y() - top.y()));
      e.down_px = static_cast<float>(std::fabs(bottom.y() - c.y()));
    }
  }
}

void Registration::apply(const cv::Mat& depth_m, cv::Mat& out) const {
  const auto& depth = calib_.depth;
  const auto& colour = calib_.colour;
  if (depth_m.type() != CV_32FC1 || depth_m.cols != depth.width_px || depth_m.rows != depth.height_px)
    throw std::invalid_argument("Registration::apply: depth_m must be CV_32FC1 at the depth camera's size");
  if (out.data == depth_m.data && !depth_m.empty())
    throw std::invalid_argument("Registration::apply: out must not alias depth_m");
  out.create(colour.height_px, colour.width_px, CV_32FC1);
  // Empty = +inf while splatting, so the z-buffer test is a branch-free min; 0 after.
  out.setTo(std::numeric_limits<float>::infinity());

  const auto t = calib_.T_colour_depth.translation().cast<float>();
  const float tx = t.x(), ty = t.y(), tz = t.z();
  const float fx = static_cast<float>(colour.fx_px), fy = static_cast<float>(colour.fy_px);
  const float cx = static_cast<float>(colour.cx_px), cy = static_cast<float>(colour.cy_px);
  const float shift = static_cast<float>(calib_.depth_shift_m);
  const int cw = colour.width_px, ch = colour.height_px;
  const float u_guard_lo = -static_cast<float>(cw), u_guard_hi = 2.0f * cw;
  const float v_guard_lo = -static_cast<float>(ch), v_guard_hi = 2.0f * ch;
  const int w = depth.width_px, h = depth.height_px;

  for (int v = 0; v < h; ++v) {
    const float* z_row = depth_m.ptr<float>(v);
    const PixelLut* lut_row = lut_.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      float z = z_row[u];
      if (!(z > 0.0f && z < std::numeric_limits<float>::infinity())) continue;
      z += shift;
      if (!(z > 0.0f)) continue;
      const PixelLut& e = lut_row[u];
      const float X = z * e.ray_x + tx, Y = z * e.ray_y + ty, Z = z * e.ray_z + tz;
      if (!(Z > 1e-3f)) continue;
      const float iz = 1.0f / Z;
      float x = X * iz, y = Y * iz;
      if (colour_distorted_) {
        const Eigen::Vector2d xy = core::distort_normalized(colour.distortion, Eigen::Vector2d(x, y));
        x = static_cast<float>(xy.x());
        y = static_cast<float>(xy.y());
      }
      const float uc = fx * x + cx, vc = fy * y + cy;
      if (!(uc > u_guard_lo && uc < u_guard_hi && vc > v_guard_lo && vc < v_guard_hi)) continue;
      // The footprint shrinks with the parallax: at finite depth the same pixel square subtends
      // (z ray_z) / Z of its size at infinity.
      const float s = z * e.ray_z * iz;
      // Colour pixel centres (integer coordinates) inside [uc - left, uc + right) x [vc - up, vc + down).
      const int u0 = std::max(0, ceil_int(uc - s * e.left_px));
      const int u1 = std::min(cw, ceil_int(uc + s * e.right_px));
      const int v0 = std::max(0, ceil_int(vc - s * e.up_px));
      const int v1 = std::min(ch, ceil_int(vc + s * e.down_px));
      for (int vv = v0; vv < v1; ++vv) {
        float* o = out.ptr<float>(vv);
        for (int uu = u0; uu < u1; ++uu)
          o[uu] = std::min(o[uu], Z);  // z-buffer: the nearer surface wins
      }
    }
  }

  // Close 1-pixel cracks between footprints of one surface (float rounding where two footprints
  // meet, or where a lens stretches pixels): a hole whose two horizontal or two vertical
  // neighbours are the same surface takes their mean. Never across a depth edge, so foreground
  // does not bleed; never into 2-pixel gaps, so real occlusion shadows stay empty. Rows above are
  // final (0 = empty), rows below still hold +inf for empty: `has` accepts neither.
  const float inf = std::numeric_limits<float>::infinity();
  auto has = [inf](float z) { return z > 0.0f && z < inf; };
  for (int vv = 0; vv < ch; ++vv) {
    float* o = out.ptr<float>(vv);
    const float* above = vv > 0 ? out.ptr<float>(vv - 1) : nullptr;
    const float* below = vv + 1 < ch ? out.ptr<float>(vv + 1) : nullptr;
    for (int uu = 0; uu < cw; ++uu) {
      if (o[uu] != inf) continue;
      float z = 0.0f;
      if (uu > 0 && uu + 1 < cw && has(o[uu - 1]) && has(o[uu + 1]) && same_surface(o[uu - 1], o[uu + 1])) {
        z = 0.5f * (o[uu - 1] + o[uu + 1]);
      } else if (above && below && has(above[uu]) && has(below[uu]) && same_surface(above[uu], below[uu])) {
        z = 0.5f * (above[uu] + below[uu]);
      }
      o[uu] = z;
    }
  }
}

cv::Mat Registration::apply(const cv::Mat& depth_m) const {
  cv::Mat out;
  apply(depth_m, out);
  return out;
}

}  // namespace mvskel::sim::sensor
