// The depth measurement pass: one sweep over the pixels for the per-pixel effects, then the sparse
// effects (random and clustered holes) drawn with mvskel::Rng. docs/noise-model.md gives the model
// of each effect and its sources.
#include "sensor/depth_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "mvskel/core/random.hpp"
#include "sensor/noise_tables.hpp"

namespace mvskel::sim::detail {

namespace {

constexpr double kMaxAxialAngleRad = 89.0 * std::numbers::pi / 180.0;

// incidence_factor sampled at cos = i / kFactorSteps, linearly interpolated by the pass. The
// factor is smooth in cos except near cos -> 0 where it is capped; the interpolation error is
// < 0.1 % for incidence angles up to 80 deg.
constexpr int kFactorSteps = 1024;

std::array<float, kFactorSteps + 2> build_factor_table() {
  std::array<float, kFactorSteps + 2> t{};
  for (int i = 0; i <= kFactorSteps; ++i) t[i] = static_cast<float>(incidence_factor(double(i) / kFactorSteps));
  t[kFactorSteps + 1] = t[kFactorSteps];  // guard for the interpolation at cos = 1
  return t;
}

const std::array<float, kFactorSteps + 2>& factor_table() {
  static const std::array<float, kFactorSteps + 2> t = build_factor_table();
  return t;
}

inline bool valid_depth(float z) { return z > 0.0f && z < std::numeric_limits<float>::infinity(); }

// Round to nearest for |x| < 60 without a libm call (the lateral shifts are a few pixels).
inline int round_small(float x) {
  x = std::clamp(x, -60.0f, 60.0f);
  return static_cast<int>(x + 64.5f) - 64;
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

void measure_depth_pass(const DepthNoiseParams& d, double fx_px, const DepthView& view,
                        const DepthPassKeys& keys, cv::Mat& out) {
  const int w = view.depth_m.cols, h = view.depth_m.rows;
  const auto& normal = normal_table();
  const auto& factor = factor_table();
  const bool need_cos = d.axial || d.grazing_dropout;
  const bool need_albedo = d.dark_dropout;

  // Constants of the per-pixel model, in float: metres.
  const float lateral_k = static_cast<float>(d.lateral_sigma_mm * 1e-3 * fx_px);  // sigma_px = k / z
  const float a0 = static_cast<float>(d.axial_a0_mm * 1e-3 * d.axial_scale);
  const float a1 = static_cast<float>(d.axial_a1_mm * 1e-3 * d.axial_scale);
  const float a2 = static_cast<float>(d.axial_a2_mm * 1e-3 * d.axial_scale);
  const float a3 = static_cast<float>(d.axial_a3_mm * 1e-3 * d.axial_scale);
  const double graze_cut_rad = d.grazing_angle_deg * std::numbers::pi / 180.0;
  const double graze_start_rad = std::max(0.0, d.grazing_angle_deg - d.grazing_ramp_deg) * std::numbers::pi / 180.0;
  const float cos_cut = static_cast<float>(std::cos(graze_cut_rad));
  const float cos_start = static_cast<float>(std::cos(graze_start_rad));
  const float ramp_rad = static_cast<float>(graze_cut_rad - graze_start_rad);
  const float dark_thr = static_cast<float>(d.dark_albedo_threshold);
  const float dark_soft = static_cast<float>(d.dark_albedo_threshold * (1.0 + d.dark_ramp));
  const float dark_width = dark_soft - dark_thr;
  const float jump = static_cast<float>(d.flying_edge_jump_m);
  const double fly_p = d.flying_probability;
  const float bias_k = static_cast<float>(d.bias_per_m), bias_ref = static_cast<float>(d.bias_ref_m);
  const float z_min = static_cast<float>(d.min_range_m), z_max = static_cast<float>(d.max_range_m);

  for (int v = 0; v < h; ++v) {
    const float* z_row = view.depth_m.ptr<float>(v);
    float* out_row = out.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const float z0 = z_row[u];
      if (!valid_depth(z0)) {
        out_row[u] = 0.0f;
        continue;
      }
      const std::uint64_t pixel = static_cast<std::uint64_t>(v) * w + u;
      const std::uint64_t bits = hash_bits(keys.pixels, pixel);

      // Lateral noise: the ray lands on a neighbour displaced by N(0, sigma_L / z * fx) pixels
      // per axis (nearest neighbour, so edges jitter instead of blurring into mixed depths).
      int su = u, sv = v;
      if (d.lateral) {
        const float sigma_px = lateral_k / z0;
        su = std::clamp(u + round_small(sigma_px * normal[bits & kNormalMask]), 0, w - 1);
        sv = std::clamp(v + round_small(sigma_px * normal[(bits >> 12) & kNormalMask]), 0, h - 1);
      }
      const float* src_row = view.depth_m.ptr<float>(sv);
      float zs = src_row[su];
      if (!valid_depth(zs)) {
        out_row[u] = 0.0f;
        continue;
      }

      // Flying (mixed) pixels: a pixel next to a depth discontinuity returns a depth between the
      // two surfaces (the ToF phase of both mixes); libfreenect2 filters these on real data.
      if (d.flying_pixels) {
        float best = 0.0f, z_other = zs;
        auto consider = [&](float zq) {
          const float diff = std::fabs(zq - zs);
          if (valid_depth(zq) && diff > best) {
            best = diff;
            z_other = zq;
          }
        };
        if (su > 0) consider(src_row[su - 1]);
        if (su + 1 < w) consider(src_row[su + 1]);
        if (sv > 0) consider(view.depth_m.ptr<float>(sv - 1)[su]);
        if (sv + 1 < h) consider(view.depth_m.ptr<float>(sv + 1)[su]);
        if (best > jump) {
          const std::uint64_t fb = hash_bits(keys.flying, static_cast<std::uint64_t>(sv) * w + su);
          if (uniform32(fb) < fly_p) zs += static_cast<float>(uniform32(fb >> 32)) * (z_other - zs);
        }
      }

      float c = 1.0f;
      if (need_cos) {
        c = view.cos_incidence.ptr<float>(sv)[su];
        c = c > 0.0f ? std::min(c, 1.0f) : 0.0f;  // NaN -> 0 (grazing)
      }
      // Grazing incidence: the returned amplitude vanishes; no return beyond grazing_angle_deg,
      // a linear ramp of dropout probability over the grazing_ramp_deg below it.
      if (d.grazing_dropout && c < cos_start) {
        if (c <= cos_cut) {
          out_row[u] = 0.0f;
          continue;
        }
        const float p = (std::acos(c) - static_cast<float>(graze_start_rad)) / ramp_rad;
        if (uniform12(bits >> 36) < p) {
          out_row[u] = 0.0f;
          continue;
        }
      }
      // Dark surfaces: amplitude ~ albedo / z^2 (z in metres); below the threshold libfreenect2's
      // amplitude test invalidates the pixel; a soft ramp above it.
      if (need_albedo) {
        const float a = view.albedo.ptr<float>(sv)[su];
        const float amp = (a > 0.0f ? a : 0.0f) / (zs * zs);
        if (amp < dark_soft) {
          if (amp < dark_thr || uniform12(bits >> 48) < (dark_soft - amp) / dark_width) {
            out_row[u] = 0.0f;
            continue;
          }
        }
      }

      float z = zs;
      if (d.distance_bias) z += bias_k * (zs - bias_ref);
      if (d.axial) {
        const float x = c * kFactorSteps;
        const int i = static_cast<int>(x);
        const float g = factor[i] + (x - i) * (factor[i + 1] - factor[i]);
        const float sigma = a0 + zs * (a1 + a2 * zs) + a3 * zs * std::sqrt(zs) * g;
        z += sigma * normal[(bits >> 24) & kNormalMask];
      }
      if (d.range_clip && !(z >= z_min && z <= z_max)) z = 0.0f;
      if (d.quantise_mm && z > 0.0f) z = static_cast<float>(static_cast<std::int64_t>(z * 1000.0f + 0.5f)) / 1000.0f;
      out_row[u] = z > 0.0f ? z : 0.0f;
    }
  }

  if (d.random_holes) punch_random_holes(d.hole_probability, keys.holes, out);
  if (d.clustered_holes) punch_clusters(d, keys.clusters, out);
}

}  // namespace mvskel::sim::detail
