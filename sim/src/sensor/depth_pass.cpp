// The depth measurement pass: one sweep over the pixels for the per-pixel effects, then the sparse
// effects (random and clustered holes) drawn with mvskel::Rng. docs/noise-model.md gives the model
// of each effect and its sources.
#include "sensor/depth_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "mvskel/core/random.hpp"
#include "sensor/depth_rows.hpp"
#include "sensor/noise_tables.hpp"
#include "sensor/pixel_model.hpp"

namespace mvskel::sim::sensor::detail {

namespace {

constexpr double kMaxAxialAngleRad = 89.0 * std::numbers::pi / 180.0;

// Zero each pixel with probability p: geometric gaps between holes (the number of non-holes
// before the next hole is Geometric(p)), so the cost is per hole, not per pixel. Row-major pixel
// index, whatever the Mat's row stride.
void punch_random_holes(double p, std::uint64_t seed, cv::Mat& out) {
  if (p <= 0.0) return;
  if (p >= 1.0) {
    out.setTo(0.0f);
    return;
  }
  core::Rng rng(seed);
  const double log_q = std::log1p(-p);
  const std::size_t count = out.total(), w = static_cast<std::size_t>(out.cols);
  std::size_t index = 0;
  for (;;) {
    double u = rng.uniform();
    while (u <= 0.0) u = rng.uniform();
    const double gap = std::floor(std::log(u) / log_q);
    if (gap >= static_cast<double>(count - index)) return;
    index += static_cast<std::size_t>(gap);
    out.ptr<float>(static_cast<int>(index / w))[index % w] = 0.0f;
    if (++index >= count) return;
  }
}

// Clustered holes: a Poisson number of clusters per frame, centres uniform over the image; each
// cluster is 1 + Poisson(discs_mean - 1) discs whose centres scatter N(0, R) around the cluster
// centre (the first disc sits on it) with radii uniform in [R/2, R]. A pixel is a hole when its
// centre lies inside a disc.
void punch_clusters(const DepthNoiseParams& d, std::uint64_t seed, cv::Mat& out) {
  core::Rng rng(seed);
  const int clusters = rng.poisson(d.cluster_rate_per_frame);
  const double radius = d.cluster_radius_px;
  for (int c = 0; c < clusters; ++c) {
    const double cu = rng.uniform(0.0, out.cols), cv_ = rng.uniform(0.0, out.rows);
    const int discs = 1 + rng.poisson(std::max(0.0, d.cluster_discs_mean - 1.0));
    for (int k = 0; k < discs; ++k) {
      double du = 0.0, dv = 0.0;
      if (k > 0) {
        du = rng.normal(0.0, radius);
        dv = rng.normal(0.0, radius);
      }
      const double r = rng.uniform(0.5 * radius, radius);
      const double u0 = cu + du, v0 = cv_ + dv;
      // Pixel (u, v) has its centre at (u + 0.5, v + 0.5).
      const int v_lo = std::max(0, static_cast<int>(std::floor(v0 - r - 0.5)));
      const int v_hi = std::min(out.rows - 1, static_cast<int>(std::ceil(v0 + r - 0.5)));
      const int u_lo = std::max(0, static_cast<int>(std::floor(u0 - r - 0.5)));
      const int u_hi = std::min(out.cols - 1, static_cast<int>(std::ceil(u0 + r - 0.5)));
      for (int v = v_lo; v <= v_hi; ++v) {
        float* row = out.ptr<float>(v);
        const double dy = v + 0.5 - v0;
        for (int u = u_lo; u <= u_hi; ++u) {
          const double dx = u + 0.5 - u0;
          if (dx * dx + dy * dy <= r * r) row[u] = 0.0f;
        }
      }
    }
  }
}

}  // namespace

double incidence_factor(double cos_incidence) {
  const double c = std::clamp(std::isnan(cos_incidence) ? 0.0 : cos_incidence, 0.0, 1.0);
  const double theta = std::min(std::acos(c), kMaxAxialAngleRad);
  const double rest = std::numbers::pi / 2 - theta;
  return theta * theta / (rest * rest);
}

namespace {

// Texture streams of the pass (texture_offset's `stream`).
enum Stream : std::uint64_t { kAxialNormal = 0, kGrazingUniform = 1, kDarkUniform = 2, kLateralX = 3, kLateralY = 4 };

PixelConsts pixel_consts(const DepthNoiseParams& d) {
  PixelConsts k;
  k.axial = d.axial;
  k.grazing = d.grazing_dropout;
  k.dark = d.dark_dropout;
  k.bias = d.distance_bias;
  k.clip = d.range_clip;
  k.quantise = d.quantise_mm;
  k.a0 = static_cast<float>(d.axial_a0_mm * 1e-3 * d.axial_scale);
  k.a1 = static_cast<float>(d.axial_a1_mm * 1e-3 * d.axial_scale);
  k.a2 = static_cast<float>(d.axial_a2_mm * 1e-3 * d.axial_scale);
  k.a3 = static_cast<float>(d.axial_a3_mm * 1e-3 * d.axial_scale);
  k.theta_cap = static_cast<float>(kMaxAxialAngleRad);
  const double start_deg = std::max(0.0, d.grazing_angle_deg - d.grazing_ramp_deg);
  k.graze_start = static_cast<float>(start_deg * std::numbers::pi / 180.0);
  // Dropout probability (theta - start) / ramp: >= 1 beyond grazing_angle_deg. A zero ramp is a
  // step (a huge slope).
  k.graze_inv_ramp = d.grazing_ramp_deg > 0.0 ? static_cast<float>(180.0 / (std::numbers::pi * d.grazing_ramp_deg)) : 1e30f;
  // Dropout probability (soft - albedo / z^2) / (soft - threshold): >= 1 below the threshold.
  k.dark_soft = static_cast<float>(d.dark_albedo_threshold * (1.0 + d.dark_ramp));
  k.dark_inv_width = d.dark_albedo_threshold > 0.0 ? static_cast<float>(1.0 / (d.dark_albedo_threshold * d.dark_ramp)) : 0.0f;
  k.bias_k = static_cast<float>(d.bias_per_m);
  k.bias_ref = static_cast<float>(d.bias_ref_m);
  k.z_min = static_cast<float>(d.min_range_m);
  k.z_max = static_cast<float>(d.max_range_m);
  return k;
}

// Per-thread scratch, reused across frames so the pass allocates nothing in steady state.
std::vector<float>& scratch(int which, std::size_t size, float fill_value) {
  thread_local std::vector<float> buffers[2];
  auto& b = buffers[which];
  if (b.size() < size) b.assign(size, fill_value);
  return b;
}

void measure_pixels(const DepthNoiseParams& d, double fx_px, const render::DepthView& view, const DepthPassKeys& keys,
                    SimdPath path, cv::Mat& out);

}  // namespace

void measure_depth_pass(const DepthNoiseParams& d, double fx_px, const render::DepthView& view,
                        const DepthPassKeys& keys, cv::Mat& out, SimdPath path) {
  const int w = view.depth_m.cols, h = view.depth_m.rows;
  if (static_cast<std::size_t>(w) >= kTextureSize) throw std::invalid_argument("measure_depth: image too wide");
  if (w == 0 || h == 0) return;
  const std::size_t step = view.depth_m.step1();
  const float* z_base = view.depth_m.ptr<float>(0);
  // No per-pixel effect at all: the input with its invalid depths zeroed (NaN, inf, <= 0).
  if (!d.lateral && !d.flying_pixels && !d.axial && !d.grazing_dropout && !d.dark_dropout && !d.distance_bias &&
      !d.range_clip && !d.quantise_mm) {
    for (int v = 0; v < h; ++v) {
      const float* z_row = z_base + v * step;
      float* o = out.ptr<float>(v);
      for (int u = 0; u < w; ++u) o[u] = valid_depth(z_row[u]) ? z_row[u] : 0.0f;
    }
  } else {
    measure_pixels(d, fx_px, view, keys, resolve(path), out);
  }
  if (d.random_holes) punch_random_holes(d.hole_probability, keys.holes, out);
  if (d.clustered_holes) punch_clusters(d, keys.clusters, out);
}

namespace {
void measure_pixels(const DepthNoiseParams& d, double fx_px, const render::DepthView& view, const DepthPassKeys& keys,
                    SimdPath path, cv::Mat& out) {
  const int w = view.depth_m.cols, h = view.depth_m.rows;
  const bool need_cos = d.axial || d.grazing_dropout;
  const bool need_albedo = d.dark_dropout;
  const float* normal = normal_texture().data();
  const float* uniform = uniform_texture().data();
  const std::size_t step = view.depth_m.step1();  // floats per row
  const float* z_base = view.depth_m.ptr<float>(0);
  const std::size_t len = static_cast<std::size_t>(w);
  // Unused inputs read a row of ones (a facing, white surface) so that every path stays branch-free.
  const float* ones = scratch(0, len, 1.0f).data();

  PixelSweep sweep;
  sweep.k = pixel_consts(d);
  sweep.w = w;
  sweep.flying = d.flying_pixels;
  sweep.jump = static_cast<float>(d.flying_edge_jump_m);
  sweep.fly_p = d.flying_probability;
  sweep.flying_key = keys.flying;

  // With lateral noise the per-pixel model writes a full-frame buffer first, which the lateral
  // gather then samples; without it, straight into out.
  cv::Mat measured = out;
  if (d.lateral) measured = cv::Mat(h, w, CV_32FC1, scratch(1, len * static_cast<std::size_t>(h), 0.0f).data());

  for (int v = 0; v < h; ++v) {
    const float* z_row = z_base + v * step;
    PixelRow row;
    row.z = z_row;
    row.up = v > 0 ? z_row - step : z_row;  // outside the image: no jump
    row.down = v + 1 < h ? z_row + step : z_row;
    row.c = need_cos ? view.cos_incidence.ptr<float>(v) : ones;
    row.a = need_albedo ? view.albedo.ptr<float>(v) : ones;
    row.n = normal + texture_offset(keys.pixels, v, kAxialNormal, len);
    row.ug = uniform + texture_offset(keys.pixels, v, kGrazingUniform, len);
    row.ud = uniform + texture_offset(keys.pixels, v, kDarkUniform, len);
    row.out = measured.ptr<float>(v);
    row.v = v;
    measure_row(path, sweep, row);
  }

  if (d.lateral) {
    LateralSweep lateral;
    lateral.k = static_cast<float>(d.lateral_sigma_mm * 1e-3 * fx_px);
    lateral.jump = static_cast<float>(d.flying_edge_jump_m);
    lateral.w = w;
    lateral.h = h;
    lateral.measured = measured.ptr<float>(0);  // continuous (scratch)
    for (int v = 0; v < h; ++v) {
      LateralRow row;
      row.z = z_base + v * step;
      row.nx = normal + texture_offset(keys.pixels, v, kLateralX, len);
      row.ny = normal + texture_offset(keys.pixels, v, kLateralY, len);
      row.out = out.ptr<float>(v);
      row.v = v;
      lateral_row(path, lateral, row);
    }
  }
}
}  // namespace

}  // namespace mvskel::sim::sensor::detail
