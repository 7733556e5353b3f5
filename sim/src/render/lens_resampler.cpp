#include "render/lens_resampler.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "mvskel/core/error.hpp"

namespace mvskel::sim::render {
namespace {

constexpr int kMaxImageSidePx = 16384;

// z on the ray (x, y, 1) from the ideal pixel's plane 1/z = a x + b y + c (shaders.cpp). The
// plane is that of the triangle seen at the nearest ideal pixel; if it would move z by more than
// 10 % (the ray's own hit lies on another surface across an edge, or the plane is near edge-on),
// the pixel keeps the z rendered at the ideal pixel instead of extrapolating a wrong surface.
// Background pixels have a zero plane and z_centre = 0 and stay 0.
inline float depth_on_ray(const float* plane, const LensLookup& ray) {
  const float z_centre = plane[3];
  const float inverse_z = plane[0] * ray.x + plane[1] * ray.y + plane[2];
  const float z = inverse_z > 0.0f ? 1.0f / inverse_z : 0.0f;
  return std::abs(z - z_centre) <= 0.1f * z_centre ? z : z_centre;
}

// Runs rows(begin, end) over the image's rows on OpenCV's thread pool, in stripes of ~32 rows.
template <class Rows>
void for_rows(int height, const Rows& rows) {
  cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& r) { rows(r.start, r.end); }, height / 32.0);
}

}  // namespace

void validate_camera(const core::PinholeCamera& c, const std::string& what) {
  if (c.width_px <= 0 || c.height_px <= 0 || c.width_px > kMaxImageSidePx || c.height_px > kMaxImageSidePx)
    throw core::InputError(what + ": image size " + std::to_string(c.width_px) + "x" + std::to_string(c.height_px) +
                     " px is empty or larger than " + std::to_string(kMaxImageSidePx) + " px");
  if (!(std::isfinite(c.fx_px) && std::isfinite(c.fy_px) && c.fx_px > 0 && c.fy_px > 0))
    throw core::InputError(what + ": focal lengths fx_px = " + std::to_string(c.fx_px) + ", fy_px = " +
                     std::to_string(c.fy_px) + " must be finite and positive");
  if (!(std::isfinite(c.cx_px) && std::isfinite(c.cy_px)))
    throw core::InputError(what + ": principal point is not finite");
  const auto& d = c.distortion;
  if (!(std::isfinite(d.k1) && std::isfinite(d.k2) && std::isfinite(d.k3) && std::isfinite(d.p1) &&
        std::isfinite(d.p2)))
    throw core::InputError(what + ": distortion coefficients are not finite");
}

bool same_intrinsics(const core::PinholeCamera& a, const core::PinholeCamera& b) {
  const auto& p = a.distortion;
  const auto& q = b.distortion;
  return a.width_px == b.width_px && a.height_px == b.height_px && a.fx_px == b.fx_px && a.fy_px == b.fy_px &&
         a.cx_px == b.cx_px && a.cy_px == b.cy_px && p.k1 == q.k1 && p.k2 == q.k2 && p.k3 == q.k3 && p.p1 == q.p1 &&
         p.p2 == q.p2;
}

LensResampler make_lens_resampler(const core::PinholeCamera& camera, const std::string& what, int margin_px) {
  validate_camera(camera, what);
  LensResampler lens;
  lens.output = camera;
  const int w = camera.width_px, h = camera.height_px;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  lens.lookup.resize(n);

  if (camera.distortion.is_zero()) {
    lens.identity = true;
    lens.ideal = camera;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        lens.lookup[i] = {static_cast<std::int32_t>(i), static_cast<float>((u - camera.cx_px) / camera.fx_px),
                          static_cast<float>((v - camera.cy_px) / camera.fy_px)};
      }
    return lens;
  }

  // Where every pixel centre's ray lands in the ideal image with the same K.
  std::vector<Eigen::Vector2d> ideal_uv(n);
  double u_min = 1e300, u_max = -1e300, v_min = 1e300, v_max = -1e300;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector2d uv(u, v);
      const Eigen::Vector2d ideal = core::undistort_pixel(camera, uv);
      if (!ideal.allFinite() || (core::distort_pixel(camera, ideal) - uv).norm() > 1e-3)
        throw core::InputError(what + ": the lens distortion cannot be inverted at pixel (" + std::to_string(u) + ", " +
                         std::to_string(v) + "); the coefficients do not describe a real lens over this image");
      ideal_uv[static_cast<std::size_t>(v) * w + u] = ideal;
      u_min = std::min(u_min, ideal.x());
      u_max = std::max(u_max, ideal.x());
      v_min = std::min(v_min, ideal.y());
      v_max = std::max(v_max, ideal.y());
    }
  const double u0 = std::floor(u_min) - margin_px, v0 = std::floor(v_min) - margin_px;
  lens.ideal = camera;
  lens.ideal.distortion = {};
  lens.ideal.cx_px = camera.cx_px - u0;
  lens.ideal.cy_px = camera.cy_px - v0;
  lens.ideal.width_px = static_cast<int>(std::ceil(u_max) + margin_px - u0) + 1;
  lens.ideal.height_px = static_cast<int>(std::ceil(v_max) + margin_px - v0) + 1;
  if (lens.ideal.width_px > 4 * w || lens.ideal.height_px > 4 * h)
    throw core::InputError(what + ": the lens distortion is too strong to render (the undistorted view would be " +
                     std::to_string(lens.ideal.width_px) + "x" + std::to_string(lens.ideal.height_px) + " px)");

  cv::Mat map_x(h, w, CV_32FC1), map_y(h, w, CV_32FC1);
  const int iw = lens.ideal.width_px, ih = lens.ideal.height_px;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const Eigen::Vector2d& ideal = ideal_uv[i];
      const double iu = ideal.x() - u0, iv = ideal.y() - v0;  // in the rendered image
      const int su = std::clamp(static_cast<int>(std::lround(iu)), 0, iw - 1);
      const int sv = std::clamp(static_cast<int>(std::lround(iv)), 0, ih - 1);
      lens.lookup[i] = {sv * iw + su, static_cast<float>((ideal.x() - camera.cx_px) / camera.fx_px),
                        static_cast<float>((ideal.y() - camera.cy_px) / camera.fy_px)};
      map_x.at<float>(v, u) = static_cast<float>(iu);
      map_y.at<float>(v, u) = static_cast<float>(iv);
    }
  cv::convertMaps(map_x, map_y, lens.colour_map1, lens.colour_map2, CV_16SC2);
  return lens;
}

void resample_depth_view(const LensResampler& lens, const float* plane, const std::uint16_t* labels,
                         DepthView& out) {
  const int w = lens.output.width_px, h = lens.output.height_px;
  out.depth_m.create(h, w, CV_32FC1);
  out.cos_incidence.create(h, w, CV_32FC1);
  out.albedo.create(h, w, CV_32FC1);
  out.instance.create(h, w, CV_16UC1);
  out.part.create(h, w, CV_8UC1);
  constexpr float kUnit = 1.0f / 65535.0f;
  for_rows(h, [&](int v_begin, int v_end) {
    for (int v = v_begin; v < v_end; ++v) {
      float* depth = out.depth_m.ptr<float>(v);
      float* cos_incidence = out.cos_incidence.ptr<float>(v);
      float* albedo = out.albedo.ptr<float>(v);
      std::uint16_t* instance = out.instance.ptr<std::uint16_t>(v);
      std::uint8_t* part = out.part.ptr<std::uint8_t>(v);
      const LensLookup* lookup = lens.lookup.data() + static_cast<std::size_t>(v) * w;
      for (int u = 0; u < w; ++u) {
        const auto s = static_cast<std::size_t>(lookup[u].source);
        const std::uint16_t* label = labels + 4 * s;
        depth[u] = depth_on_ray(plane + 4 * s, lookup[u]);
        instance[u] = label[0];
        part[u] = static_cast<std::uint8_t>(label[1]);
        cos_incidence[u] = label[2] * kUnit;
        albedo[u] = label[3] * kUnit;
      }
    }
  });
}

void resample_colour_view(const LensResampler& lens, const cv::Mat& bgra, const float* plane,
                          const std::uint16_t* labels, cv::Mat& scratch, ColourView& out) {
  const int w = lens.output.width_px, h = lens.output.height_px;
  if (lens.identity) {
    cv::cvtColor(bgra, out.bgr, cv::COLOR_BGRA2BGR);
  } else {
    cv::remap(bgra, scratch, lens.colour_map1, lens.colour_map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::cvtColor(scratch, out.bgr, cv::COLOR_BGRA2BGR);
  }
  out.depth_m.create(h, w, CV_32FC1);
  out.instance.create(h, w, CV_16UC1);
  out.part.create(h, w, CV_8UC1);
  for_rows(h, [&](int v_begin, int v_end) {
    for (int v = v_begin; v < v_end; ++v) {
      float* depth = out.depth_m.ptr<float>(v);
      std::uint16_t* instance = out.instance.ptr<std::uint16_t>(v);
      std::uint8_t* part = out.part.ptr<std::uint8_t>(v);
      const LensLookup* lookup = lens.lookup.data() + static_cast<std::size_t>(v) * w;
      for (int u = 0; u < w; ++u) {
        const auto s = static_cast<std::size_t>(lookup[u].source);
        depth[u] = depth_on_ray(plane + 4 * s, lookup[u]);
        instance[u] = labels[2 * s];
        part[u] = static_cast<std::uint8_t>(labels[2 * s + 1]);
      }
    }
  });
}

}  // namespace mvskel::sim::render
