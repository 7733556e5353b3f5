// The depth measurement pass: one sweep over the pixels for the per-pixel effects, then the sparse
// effects (random and clustered holes) drawn with mvskel::Rng. docs/noise-model.md gives the model
// of each effect and its sources.
#include "sensor/depth_pass.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "mvskel/core/random.hpp"
#include "sensor/noise_tables.hpp"
#include "sensor/pixel_model.hpp"

namespace mvskel::sim::detail {

namespace {

constexpr double kMaxAxialAngleRad = 89.0 * std::numbers::pi / 180.0;


inline bool valid_depth(float z) { return z > 0.0f && z < kMaxDepth_m; }

// Round to nearest (ties to even, like the SSE2 path) after clamping to +-60 px, without a libm
// call (the lateral shifts are a few pixels).
inline int round_small(float x) {
  x = x < 60.0f ? x : 60.0f;  // minps / maxps order, NaN -> 60 then -60 as in the SSE2 path
  x = x > -60.0f ? x : -60.0f;
  return static_cast<int>((x + kRoundMagic) - kRoundMagic);
}

// Zero each pixel with probability p: geometric gaps between holes (the number of non-holes
// before the next hole is Geometric(p)), so the cost is per hole, not per pixel. Row-major pixel
// index, whatever the Mat's row stride.
void punch_random_holes(double p, std::uint64_t seed, cv::Mat& out) {
  if (p <= 0.0) return;
  if (p >= 1.0) {
    out.setTo(0.0f);
    return;
  }
  Rng rng(seed);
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
  Rng rng(seed);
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

void measure_pixels(const DepthNoiseParams& d, double fx_px, const DepthView& view, const DepthPassKeys& keys,
                    cv::Mat& out);

}  // namespace

void measure_depth_pass(const DepthNoiseParams& d, double fx_px, const DepthView& view,
                        const DepthPassKeys& keys, cv::Mat& out) {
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
    measure_pixels(d, fx_px, view, keys, out);
  }
  if (d.random_holes) punch_random_holes(d.hole_probability, keys.holes, out);
  if (d.clustered_holes) punch_clusters(d, keys.clusters, out);
}

namespace {
void measure_pixels(const DepthNoiseParams& d, double fx_px, const DepthView& view, const DepthPassKeys& keys,
                    cv::Mat& out) {
  const int w = view.depth_m.cols, h = view.depth_m.rows;
  const PixelConsts k = pixel_consts(d);
  const bool need_cos = d.axial || d.grazing_dropout;
  const bool need_albedo = d.dark_dropout;
  const float* normal = normal_texture().data();
  const float* uniform = uniform_texture().data();
  const float jump = static_cast<float>(d.flying_edge_jump_m);
  const double fly_p = d.flying_probability;
  const std::size_t step = view.depth_m.step1();  // floats per row
  const float* z_base = view.depth_m.ptr<float>(0);
  // Unused inputs read a row of ones (a facing, white surface) so that both paths stay branch-free.
  const float* ones = scratch(0, static_cast<std::size_t>(w), 1.0f).data();

  // With lateral noise the per-pixel model writes a full-frame buffer first, which the lateral
  // gather then samples; without it, straight into out.
  cv::Mat measured = out;
  if (d.lateral) measured = cv::Mat(h, w, CV_32FC1, scratch(1, static_cast<std::size_t>(w) * h, 0.0f).data());

  for (int v = 0; v < h; ++v) {
    const float* z_row = z_base + v * step;
    const float* up = v > 0 ? z_row - step : z_row;          // outside the image: no jump
    const float* down = v + 1 < h ? z_row + step : z_row;
    const float* c_row = need_cos ? view.cos_incidence.ptr<float>(v) : ones;
    const float* a_row = need_albedo ? view.albedo.ptr<float>(v) : ones;
    const std::size_t len = static_cast<std::size_t>(w);
    const float* n_row = normal + texture_offset(keys.pixels, v, kAxialNormal, len);
    const float* ug_row = uniform + texture_offset(keys.pixels, v, kGrazingUniform, len);
    const float* ud_row = uniform + texture_offset(keys.pixels, v, kDarkUniform, len);
    float* o = measured.ptr<float>(v);

    // One pixel on the scalar path, flying pixels included: a pixel next to a depth
    // discontinuity returns a depth between the two surfaces (the ToF phases of both mix;
    // libfreenect2 filters these on real data).
    auto scalar_pixel = [&](int u) {
      float zs = z_row[u];
      if (d.flying_pixels && valid_depth(zs)) {
        float z_other = zs, best = jump;
        const float neighbours[4] = {u > 0 ? z_row[u - 1] : zs, u + 1 < w ? z_row[u + 1] : zs, up[u], down[u]};
        for (float zq : neighbours) {
          const float diff = std::fabs(zq - zs);
          if (diff > best && valid_depth(zq)) {
            best = diff;
            z_other = zq;
          }
        }
        if (z_other != zs) {
          const std::uint64_t fb = hash_bits(keys.flying, static_cast<std::uint64_t>(v) * w + u);
          if (uniform32(fb) < fly_p) zs += static_cast<float>(uniform32(fb >> 32)) * (z_other - zs);
        }
      }
      o[u] = measure_pixel(zs, c_row[u], a_row[u], n_row[u], ug_row[u], ud_row[u], k);
    };

    int u = 0;
#if MVSKEL_SENSOR_SSE2
    // Interior pixels 4 at a time; a block with an edge pixel redoes those lanes on the scalar path.
    scalar_pixel(u++);
    const __m128 zero = _mm_setzero_ps(), inf = _mm_set1_ps(kMaxDepth_m), jump4 = _mm_set1_ps(jump);
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const PixelConsts4 k4(k);
    for (; u + 4 <= w - 1; u += 4) {
      const __m128 z = _mm_loadu_ps(z_row + u);
      _mm_storeu_ps(o + u, measure_pixel4(z, _mm_loadu_ps(c_row + u), _mm_loadu_ps(a_row + u), _mm_loadu_ps(n_row + u),
                                          _mm_loadu_ps(ug_row + u), _mm_loadu_ps(ud_row + u), k4));
      if (!d.flying_pixels) continue;
      // A cheap superset of the edge test (a missing neighbour, 0, also counts as a jump here);
      // the scalar path applies the exact one to the few lanes flagged.
      const __m128 z_ok = _mm_and_ps(_mm_cmpgt_ps(z, zero), _mm_cmplt_ps(z, inf));
      __m128 edge = zero;
      for (const float* q : {z_row + u - 1, z_row + u + 1, up + u, down + u})
        edge = _mm_or_ps(edge, _mm_cmpgt_ps(_mm_and_ps(_mm_sub_ps(_mm_loadu_ps(q), z), abs_mask), jump4));
      for (int lanes = _mm_movemask_ps(_mm_and_ps(edge, z_ok)); lanes != 0; lanes &= lanes - 1)
        scalar_pixel(u + std::countr_zero(static_cast<unsigned>(lanes)));
    }
#endif
    for (; u < w; ++u) scalar_pixel(u);
  }

  if (d.lateral) {
    // Lateral noise: the ray lands on a neighbour displaced by N(0, sigma_L / z * fx) pixels per
    // axis, and returns what that neighbour measures (nearest neighbour: edges jitter instead of
    // blurring into mixed depths). The displacement follows the depth the pixel's own ray meets.
    const float lateral_k = static_cast<float>(d.lateral_sigma_mm * 1e-3 * fx_px);  // sigma_px = k / z
    const float* m = measured.ptr<float>(0);  // continuous (scratch)
    auto source_index = [&](int u, int v, float z0, const float* nx, const float* ny) {
      const float sigma_px = lateral_k / z0;
      const int su = std::clamp(u + round_small(sigma_px * nx[u]), 0, w - 1);
      const int sv = std::clamp(v + round_small(sigma_px * ny[u]), 0, h - 1);
      return static_cast<std::size_t>(sv) * w + su;
    };
    for (int v = 0; v < h; ++v) {
      const float* z_row = z_base + v * step;
      const std::size_t len = static_cast<std::size_t>(w);
      const float* nx = normal + texture_offset(keys.pixels, v, kLateralX, len);
      const float* ny = normal + texture_offset(keys.pixels, v, kLateralY, len);
      float* o = out.ptr<float>(v);
      int u = 0;
#if MVSKEL_SENSOR_SSE2
      // Source indices 4 at a time in float arithmetic (exact below 2^24 pixels), then 4 loads.
      const __m128 k4 = _mm_set1_ps(lateral_k), zero = _mm_setzero_ps(), inf = _mm_set1_ps(kMaxDepth_m);
      const __m128 w_max = _mm_set1_ps(static_cast<float>(w - 1)), h_max = _mm_set1_ps(static_cast<float>(h - 1));
      const __m128 width = _mm_set1_ps(static_cast<float>(w)), v4 = _mm_set1_ps(static_cast<float>(v));
      const __m128 magic = _mm_set1_ps(kRoundMagic), lim = _mm_set1_ps(60.0f), neg_lim = _mm_set1_ps(-60.0f);
      const __m128 lane = _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f);
      auto round4 = [&](__m128 x) {  // as round_small: clamp to +-60, then nearest
        x = _mm_max_ps(_mm_min_ps(x, lim), neg_lim);
        return _mm_sub_ps(_mm_add_ps(x, magic), magic);
      };
      for (; u + 4 <= w; u += 4) {
        const __m128 z0 = _mm_loadu_ps(z_row + u);
        const int valid = _mm_movemask_ps(_mm_and_ps(_mm_cmpgt_ps(z0, zero), _mm_cmplt_ps(z0, inf)));
        const __m128 sigma = _mm_div_ps(k4, z0);
        const __m128 uf = _mm_add_ps(_mm_set1_ps(static_cast<float>(u)), lane);
        const __m128 su = _mm_max_ps(_mm_min_ps(_mm_add_ps(uf, round4(_mm_mul_ps(sigma, _mm_loadu_ps(nx + u)))), w_max), zero);
        const __m128 sv = _mm_max_ps(_mm_min_ps(_mm_add_ps(v4, round4(_mm_mul_ps(sigma, _mm_loadu_ps(ny + u)))), h_max), zero);
        // Most rays stay on their own pixel beyond ~1.5 m (sigma_px < 0.4): one vector copy then.
        const int unshifted = _mm_movemask_ps(_mm_and_ps(_mm_cmpeq_ps(su, uf), _mm_cmpeq_ps(sv, v4)));
        if ((valid & unshifted) == 0xF) {
          _mm_storeu_ps(o + u, _mm_loadu_ps(m + static_cast<std::size_t>(v) * w + u));
          continue;
        }
        alignas(16) std::int32_t idx[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(idx), _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(sv, width), su)));
        for (int l = 0; l < 4; ++l) o[u + l] = (valid >> l) & 1 ? m[idx[l]] : 0.0f;
      }
#endif
      for (; u < w; ++u) {
        const float z0 = z_row[u];
        o[u] = valid_depth(z0) ? m[source_index(u, v, z0, nx, ny)] : 0.0f;
      }
    }
  }

}
}  // namespace

}  // namespace mvskel::sim::detail
