#pragma once
// One row of the depth pass's two sweeps (depth_pass.cpp): the per-pixel model with flying pixels,
// and the lateral-noise gather. Each in a scalar, an SSE2 (4 lanes) and an AVX2 (8 lanes, chosen
// at run time) form; all compute the same float operations, so a frame is byte-identical whichever
// form ran (tests/sensor/pixel_model_test.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sensor/noise_tables.hpp"
#include "sensor/pixel_model.hpp"
#include "sensor/pixel_model_avx2.hpp"

namespace mvskel::sim::sensor::detail {

// Which instruction set the sweeps use. Best: AVX2 where the CPU has it, else SSE2 (x86-64's
// baseline), else scalar. The others exist for the identity tests.
enum class SimdPath { Best, Scalar, Sse2, Avx2 };

// Resolves Best (and a path this build or CPU lacks) to the one that will run.
SimdPath resolve(SimdPath requested);

inline bool valid_depth(float z) { return z > 0.0f && z < kMaxDepth_m; }

// Constants of the per-pixel sweep, for every row of a frame.
struct PixelSweep {
  PixelConsts k;
  int w = 0;
  bool flying = false;     // flying (mixed) pixels on
  float jump = 0.0f;       // flying_edge_jump_m
  double fly_p = 0.0;      // flying_probability
  std::uint64_t flying_key = 0;
};

// Inputs and output of one row. Rows outside the image are the row itself (no jump there); unused
// inputs (cos incidence, albedo) a row of ones, so that every path stays branch-free.
struct PixelRow {
  const float* z;
  const float* up;
  const float* down;
  const float* c;
  const float* a;
  const float* n;   // N(0, 1) texture run: axial noise
  const float* ug;  // U[0, 1) runs: grazing and dark dropout ramps
  const float* ud;
  float* out;
  int v;
};

// One pixel on the scalar path, flying pixels included: a pixel next to a depth discontinuity
// returns a depth between the two surfaces (the ToF phases of both mix; libfreenect2 filters these
// on real data). The decision and weight are hashed from the pixel's index (order-independent).
inline void measure_scalar_pixel(const PixelSweep& s, const PixelRow& r, int u) {
  float zs = r.z[u];
  if (s.flying && valid_depth(zs)) {
    float z_other = zs, best = s.jump;
    const float neighbours[4] = {u > 0 ? r.z[u - 1] : zs, u + 1 < s.w ? r.z[u + 1] : zs, r.up[u], r.down[u]};
    for (float zq : neighbours) {
      const float diff = std::fabs(zq - zs);
      if (diff > best && valid_depth(zq)) {
        best = diff;
        z_other = zq;
      }
    }
    if (z_other != zs) {
      const std::uint64_t fb = hash_bits(s.flying_key, static_cast<std::uint64_t>(r.v) * static_cast<std::uint64_t>(s.w) + u);
      if (uniform32(fb) < s.fly_p) zs += static_cast<float>(uniform32(fb >> 32)) * (z_other - zs);
    }
  }
  r.out[u] = measure_pixel(zs, r.c[u], r.a[u], r.n[u], r.ug[u], r.ud[u], s.k);
}

void measure_row(SimdPath path, const PixelSweep& s, const PixelRow& r);

// Lateral noise: the ray lands on a neighbour displaced by N(0, sigma_L / z * fx) pixels per axis
// (Fankhauser et al. 2015's lateral sigma, measured as the jitter of a depth edge). Where what
// the neighbour measured is within `jump` of what the pixel measured itself (the same surface),
// the pixel keeps its own measurement: on a continuous surface a lateral shift is only a depth
// change along the slope, which Fankhauser's axial sigma already contains (it was fitted on
// tilted targets), so shifting there would count that noise twice. A pixel that returned nothing
// (a dropout of its own surface) stays without a return. Where the two differ by more (a depth
// edge, or the neighbour returned nothing) the pixel returns what the neighbour measured (nearest
// neighbour: edges jitter instead of blurring into mixed depths). The displacement
// follows the depth the pixel's own ray meets. Comparing the measurements, not the true depths,
// keeps the sweep to one gather per moved block; the axial noise (millimetres) is far below the
// 10 cm edge threshold.
struct LateralSweep {
  float k = 0.0f;                   // sigma_px = k / z
  float jump = 0.0f;                // measured-depth difference that makes an edge (flying_edge_jump_m)
  int w = 0, h = 0;
  const float* measured = nullptr;  // the per-pixel sweep's output, w x h, continuous
};

struct LateralRow {
  const float* z;   // true depth of the row
  const float* nx;  // N(0, 1) texture runs
  const float* ny;
  float* out;
  int v;
};

// Round to nearest (ties to even, like the vector paths) after clamping to +-60 px, without a
// libm call (the lateral shifts are a few pixels).
inline int round_small(float x) {
  x = x < 60.0f ? x : 60.0f;  // minps / maxps order, NaN -> 60 then -60 as in the vector paths
  x = x > -60.0f ? x : -60.0f;
  return static_cast<int>((x + kRoundMagic) - kRoundMagic);
}

// The lateral stage's value for a pixel that measured `own` and whose displaced ray landed on a
// pixel that measured `other`. Written as the vector forms compute it.
inline float lateral_value(float own, float other, float jump) {
  return std::fabs(other - own) <= jump || own == 0.0f ? own : other;
}

inline void lateral_scalar_pixel(const LateralSweep& s, const LateralRow& r, int u) {
  const float z0 = r.z[u];
  if (!valid_depth(z0)) {
    r.out[u] = 0.0f;
    return;
  }
  const float sigma_px = s.k / z0;
  const int su = std::clamp(u + round_small(sigma_px * r.nx[u]), 0, s.w - 1);
  const int sv = std::clamp(r.v + round_small(sigma_px * r.ny[u]), 0, s.h - 1);
  const std::size_t w = static_cast<std::size_t>(s.w);
  const float own = s.measured[static_cast<std::size_t>(r.v) * w + static_cast<std::size_t>(u)];
  r.out[u] = lateral_value(own, s.measured[static_cast<std::size_t>(sv) * w + static_cast<std::size_t>(su)], s.jump);
}

void lateral_row(SimdPath path, const LateralSweep& s, const LateralRow& r);

}  // namespace mvskel::sim::sensor::detail
