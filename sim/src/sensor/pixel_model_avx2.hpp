#pragma once
// The per-pixel depth model of pixel_model.hpp on 8 lanes (AVX2), for CPUs that have it (chosen at
// run time: the library itself is built for baseline x86-64). Same float operations in the same
// order as measure_pixel and measure_pixel4 (no FMA: the target is "avx2" alone, so nothing is
// contracted), hence bit-identical results (tests/sensor/pixel_model_test.cpp).
#include "sensor/pixel_model.hpp"

#if MVSKEL_SENSOR_SSE2 && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define MVSKEL_SENSOR_AVX2 1
#define MVSKEL_TARGET_AVX2 __attribute__((target("avx2")))

namespace mvskel::sim::sensor::detail {

inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

struct PixelConsts8 {
  bool axial, grazing, dark, bias, clip, quantise;
  __m256 a0, a1, a2, a3, theta_cap, graze_start, graze_inv_ramp, dark_soft, dark_inv_width, bias_k, bias_ref, z_min, z_max;
};

MVSKEL_TARGET_AVX2 inline PixelConsts8 broadcast8(const PixelConsts& k) {
  PixelConsts8 k8;
  k8.axial = k.axial, k8.grazing = k.grazing, k8.dark = k.dark, k8.bias = k.bias, k8.clip = k.clip;
  k8.quantise = k.quantise;
  k8.a0 = _mm256_set1_ps(k.a0), k8.a1 = _mm256_set1_ps(k.a1), k8.a2 = _mm256_set1_ps(k.a2);
  k8.a3 = _mm256_set1_ps(k.a3), k8.theta_cap = _mm256_set1_ps(k.theta_cap);
  k8.graze_start = _mm256_set1_ps(k.graze_start), k8.graze_inv_ramp = _mm256_set1_ps(k.graze_inv_ramp);
  k8.dark_soft = _mm256_set1_ps(k.dark_soft), k8.dark_inv_width = _mm256_set1_ps(k.dark_inv_width);
  k8.bias_k = _mm256_set1_ps(k.bias_k), k8.bias_ref = _mm256_set1_ps(k.bias_ref);
  k8.z_min = _mm256_set1_ps(k.z_min), k8.z_max = _mm256_set1_ps(k.z_max);
  return k8;
}

// The effect switches of measure_pixel8: read from PixelConsts8 at run time (kRuntimeEffects), or
// fixed at compile time for the presets' combinations, so that the row loop carries no switch
// tests (the compiler does not unswitch a loop this large by itself).
enum EffectBits : unsigned {
  kAxialBit = 1, kGrazingBit = 2, kDarkBit = 4, kBiasBit = 8, kClipBit = 16, kQuantiseBit = 32, kFlyingBit = 64,
  kRuntimeEffects = 1u << 31
};

// measure_pixel4 on 8 pixels. The comparisons are the ordered ones SSE2's cmpltps & co. are
// (false on NaN); min/max return the second operand on NaN, as minps / maxps.
// The dropout uniforms are read only when some lane's dropout probability is above 0: a
// U[0, 1) sample is never below a probability <= 0 (or NaN), so skipping them changes nothing,
// and away from grazing and dark surfaces (most of a frame) their texture runs are not touched,
// which saves most of the pass's memory traffic for them.
template <unsigned E = kRuntimeEffects>
MVSKEL_TARGET_AVX2 inline __m256 measure_pixel8(__m256 z, __m256 c, __m256 a, __m256 n, const float* ug,
                                                const float* ud, const PixelConsts8& k) {
  constexpr bool rt = E == kRuntimeEffects;
  const bool axial = rt ? k.axial : (E & kAxialBit) != 0, grazing = rt ? k.grazing : (E & kGrazingBit) != 0;
  const bool dark = rt ? k.dark : (E & kDarkBit) != 0, bias = rt ? k.bias : (E & kBiasBit) != 0;
  const bool clip = rt ? k.clip : (E & kClipBit) != 0, quantise = rt ? k.quantise : (E & kQuantiseBit) != 0;
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  __m256 keep = _mm256_and_ps(_mm256_cmp_ps(z, zero, _CMP_GT_OS), _mm256_cmp_ps(z, _mm256_set1_ps(kMaxDepth_m), _CMP_LT_OS));
  c = _mm256_min_ps(_mm256_max_ps(c, zero), one);
  __m256 theta = zero;
  if (grazing || axial) {
    __m256 p = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(-0.0187293f), c), _mm256_set1_ps(0.0742610f));
    p = _mm256_add_ps(_mm256_mul_ps(p, c), _mm256_set1_ps(-0.2121144f));
    p = _mm256_add_ps(_mm256_mul_ps(p, c), _mm256_set1_ps(1.5707288f));
    theta = _mm256_mul_ps(_mm256_sqrt_ps(_mm256_sub_ps(one, c)), p);
  }
  if (grazing) {
    const __m256 pg = _mm256_mul_ps(_mm256_sub_ps(theta, k.graze_start), k.graze_inv_ramp);
    if (_mm256_movemask_ps(_mm256_cmp_ps(pg, zero, _CMP_GT_OS)) != 0)
      keep = _mm256_andnot_ps(_mm256_cmp_ps(_mm256_loadu_ps(ug), pg, _CMP_LT_OS), keep);
  }
  if (dark) {
    const __m256 amp = _mm256_div_ps(_mm256_max_ps(a, zero), _mm256_mul_ps(z, z));
    const __m256 pd = _mm256_mul_ps(_mm256_sub_ps(k.dark_soft, amp), k.dark_inv_width);
    if (_mm256_movemask_ps(_mm256_cmp_ps(pd, zero, _CMP_GT_OS)) != 0)
      keep = _mm256_andnot_ps(_mm256_cmp_ps(_mm256_loadu_ps(ud), pd, _CMP_LT_OS), keep);
  }
  __m256 value = z;
  if (bias) value = _mm256_add_ps(value, _mm256_mul_ps(k.bias_k, _mm256_sub_ps(z, k.bias_ref)));
  if (axial) {
    const __m256 th = _mm256_min_ps(theta, k.theta_cap);
    const __m256 r = _mm256_sub_ps(_mm256_set1_ps(kHalfPi), th);
    const __m256 g = _mm256_div_ps(_mm256_mul_ps(th, th), _mm256_mul_ps(r, r));
    const __m256 poly = _mm256_add_ps(k.a0, _mm256_mul_ps(z, _mm256_add_ps(k.a1, _mm256_mul_ps(k.a2, z))));
    const __m256 sigma = _mm256_add_ps(poly, _mm256_mul_ps(_mm256_mul_ps(k.a3, _mm256_mul_ps(z, _mm256_sqrt_ps(z))), g));
    value = _mm256_add_ps(value, _mm256_mul_ps(sigma, n));
  }
  if (clip)
    keep = _mm256_and_ps(keep, _mm256_and_ps(_mm256_cmp_ps(value, k.z_min, _CMP_GE_OS), _mm256_cmp_ps(value, k.z_max, _CMP_LE_OS)));
  if (quantise) {
    const __m256 magic = _mm256_set1_ps(kRoundMagic);
    const __m256 mm = _mm256_add_ps(_mm256_mul_ps(_mm256_min_ps(value, _mm256_set1_ps(1e6f)), _mm256_set1_ps(1000.0f)), magic);
    value = _mm256_mul_ps(_mm256_sub_ps(mm, magic), _mm256_set1_ps(0.001f));
  }
  keep = _mm256_and_ps(keep, _mm256_cmp_ps(value, zero, _CMP_GT_OS));
  return _mm256_and_ps(keep, value);
}

}  // namespace mvskel::sim::sensor::detail
#endif
