#pragma once
// The per-pixel part of the depth model (dropouts at grazing incidence and on dark surfaces,
// distance bias, axial noise, range clip, mm quantisation) as one branch-free function, in a
// scalar form and a 4-lane SSE2 form that compute the same float operations in the same order, so
// the two give bit-identical results and any pixel may take either path.
#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#define MVSKEL_SENSOR_SSE2 1
#endif

namespace mvskel::sim::sensor::detail {

struct PixelConsts {
  bool axial = false, grazing = false, dark = false, bias = false, clip = false, quantise = false;
  float a0 = 0, a1 = 0, a2 = 0, a3 = 0;           // Fankhauser coefficients in metres (scaled)
  float theta_cap = 0;                             // rad, 89 deg
  float graze_start = 0, graze_inv_ramp = 0;       // rad, 1/rad
  float dark_soft = 0, dark_inv_width = 0;         // albedo / z^2 where the dark ramp starts; 1 / width
  float bias_k = 0, bias_ref = 0;
  float z_min = 0, z_max = 0;
};

inline constexpr float kHalfPi = 1.57079632679f;
// Depths at or beyond this (1000 km) are no data, like NaN, infinity, zero and negative ones: it
// keeps z^1.5 and z^2 finite in float.
inline constexpr float kMaxDepth_m = 1e6f;
// Round to nearest (ties to even) by adding and subtracting 1.5 * 2^23: exact for |x| < 2^22.
inline constexpr float kRoundMagic = 12582912.0f;

// acos on [0, 1], Abramowitz & Stegun 4.4.45: |error| <= 6.7e-5 rad (the axial factor it feeds
// changes by < 0.1 % for incidence angles up to 80 deg).
inline float acos_unit(float c) {
  const float p = ((-0.0187293f * c + 0.0742610f) * c - 0.2121144f) * c + 1.5707288f;
  return std::sqrt(1.0f - c) * p;
}

// z: true depth (valid or not), c: cos incidence (any float), a: albedo, n: N(0,1) sample,
// ug, ud: U[0,1) samples for the grazing and dark dropout ramps. Returns the measured depth or 0.
inline float measure_pixel(float z, float c, float a, float n, float ug, float ud, const PixelConsts& k) {
  const bool valid = z > 0.0f && z < kMaxDepth_m;
  c = c > 0.0f ? c : 0.0f;  // NaN -> 0 (grazing), as maxps(c, 0)
  c = c < 1.0f ? c : 1.0f;  // as minps(c, 1)
  const float theta = acos_unit(c);
  bool drop = false;
  if (k.grazing) drop |= ug < (theta - k.graze_start) * k.graze_inv_ramp;
  if (k.dark) {
    const float amp = (a > 0.0f ? a : 0.0f) / (z * z);  // NaN albedo counts as black
    drop |= ud < (k.dark_soft - amp) * k.dark_inv_width;
  }
  float value = z;
  if (k.bias) value = value + k.bias_k * (z - k.bias_ref);
  if (k.axial) {
    const float th = std::min(theta, k.theta_cap);
    const float r = kHalfPi - th;
    const float g = (th * th) / (r * r);
    const float sigma = k.a0 + z * (k.a1 + k.a2 * z) + k.a3 * (z * std::sqrt(z)) * g;
    value = value + sigma * n;
  }
  bool keep = valid && !drop;
  if (k.clip) keep = keep && value >= k.z_min && value <= k.z_max;
  // (value < 1e6 ? value : 1e6) is minps's rule, NaN included.
  if (k.quantise) value = (((value < 1e6f ? value : 1e6f) * 1000.0f + kRoundMagic) - kRoundMagic) * 0.001f;
  return keep && value > 0.0f ? value : 0.0f;
}

#if MVSKEL_SENSOR_SSE2
// PixelConsts broadcast to 4 lanes once per frame (built in registers or on the stack, so the
// loop does not reload them after each store).
struct PixelConsts4 {
  bool axial, grazing, dark, bias, clip, quantise;
  __m128 a0, a1, a2, a3, theta_cap, graze_start, graze_inv_ramp, dark_soft, dark_inv_width, bias_k, bias_ref, z_min, z_max;
  explicit PixelConsts4(const PixelConsts& k)
      : axial(k.axial), grazing(k.grazing), dark(k.dark), bias(k.bias), clip(k.clip), quantise(k.quantise),
        a0(_mm_set1_ps(k.a0)), a1(_mm_set1_ps(k.a1)), a2(_mm_set1_ps(k.a2)), a3(_mm_set1_ps(k.a3)),
        theta_cap(_mm_set1_ps(k.theta_cap)), graze_start(_mm_set1_ps(k.graze_start)),
        graze_inv_ramp(_mm_set1_ps(k.graze_inv_ramp)), dark_soft(_mm_set1_ps(k.dark_soft)),
        dark_inv_width(_mm_set1_ps(k.dark_inv_width)), bias_k(_mm_set1_ps(k.bias_k)), bias_ref(_mm_set1_ps(k.bias_ref)),
        z_min(_mm_set1_ps(k.z_min)), z_max(_mm_set1_ps(k.z_max)) {}
};

// The same as measure_pixel on 4 pixels.
inline __m128 measure_pixel4(__m128 z, __m128 c, __m128 a, __m128 n, __m128 ug, __m128 ud, const PixelConsts4& k) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  __m128 keep = _mm_and_ps(_mm_cmpgt_ps(z, zero), _mm_cmplt_ps(z, _mm_set1_ps(kMaxDepth_m)));
  c = _mm_min_ps(_mm_max_ps(c, zero), one);  // maxps returns the second operand for NaN: NaN -> 0
  __m128 theta = zero;
  if (k.grazing || k.axial) {
    __m128 p = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(-0.0187293f), c), _mm_set1_ps(0.0742610f));
    p = _mm_add_ps(_mm_mul_ps(p, c), _mm_set1_ps(-0.2121144f));
    p = _mm_add_ps(_mm_mul_ps(p, c), _mm_set1_ps(1.5707288f));
    theta = _mm_mul_ps(_mm_sqrt_ps(_mm_sub_ps(one, c)), p);
  }
  if (k.grazing) {
    const __m128 pg = _mm_mul_ps(_mm_sub_ps(theta, k.graze_start), k.graze_inv_ramp);
    keep = _mm_andnot_ps(_mm_cmplt_ps(ug, pg), keep);
  }
  if (k.dark) {
    const __m128 amp = _mm_div_ps(_mm_max_ps(a, zero), _mm_mul_ps(z, z));
    const __m128 pd = _mm_mul_ps(_mm_sub_ps(k.dark_soft, amp), k.dark_inv_width);
    keep = _mm_andnot_ps(_mm_cmplt_ps(ud, pd), keep);
  }
  __m128 value = z;
  if (k.bias) value = _mm_add_ps(value, _mm_mul_ps(k.bias_k, _mm_sub_ps(z, k.bias_ref)));
  if (k.axial) {
    const __m128 th = _mm_min_ps(theta, k.theta_cap);
    const __m128 r = _mm_sub_ps(_mm_set1_ps(kHalfPi), th);
    const __m128 g = _mm_div_ps(_mm_mul_ps(th, th), _mm_mul_ps(r, r));
    const __m128 poly = _mm_add_ps(k.a0, _mm_mul_ps(z, _mm_add_ps(k.a1, _mm_mul_ps(k.a2, z))));
    const __m128 sigma = _mm_add_ps(poly, _mm_mul_ps(_mm_mul_ps(k.a3, _mm_mul_ps(z, _mm_sqrt_ps(z))), g));
    value = _mm_add_ps(value, _mm_mul_ps(sigma, n));
  }
  if (k.clip) keep = _mm_and_ps(keep, _mm_and_ps(_mm_cmpge_ps(value, k.z_min), _mm_cmple_ps(value, k.z_max)));
  if (k.quantise) {
    const __m128 magic = _mm_set1_ps(kRoundMagic);
    const __m128 mm = _mm_add_ps(_mm_mul_ps(_mm_min_ps(value, _mm_set1_ps(1e6f)), _mm_set1_ps(1000.0f)), magic);
    value = _mm_mul_ps(_mm_sub_ps(mm, magic), _mm_set1_ps(0.001f));
  }
  keep = _mm_and_ps(keep, _mm_cmpgt_ps(value, zero));
  return _mm_and_ps(keep, value);
}
#endif

}  // namespace mvskel::sim::sensor::detail
