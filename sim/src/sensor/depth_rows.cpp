// The row sweeps of the depth pass in their scalar, SSE2 and AVX2 forms (depth_rows.hpp).
#include "sensor/depth_rows.hpp"

#include <bit>

namespace mvskel::sim::sensor::detail {

SimdPath resolve(SimdPath requested) {
#if MVSKEL_SENSOR_AVX2
  const bool avx2 = cpu_has_avx2();
#else
  const bool avx2 = false;
#endif
#if MVSKEL_SENSOR_SSE2
  const bool sse2 = true;
#else
  const bool sse2 = false;
#endif
  switch (requested) {
    case SimdPath::Scalar: return SimdPath::Scalar;
    case SimdPath::Sse2: return sse2 ? SimdPath::Sse2 : SimdPath::Scalar;
    case SimdPath::Avx2:
    case SimdPath::Best: return avx2 ? SimdPath::Avx2 : sse2 ? SimdPath::Sse2 : SimdPath::Scalar;
  }
  return SimdPath::Scalar;
}

namespace {

#if MVSKEL_SENSOR_SSE2
// Interior pixels 4 at a time; a block with an edge pixel redoes those lanes on the scalar path.
void measure_row_sse2(const PixelSweep& s, const PixelRow& r) {
  const int w = s.w;
  int u = 0;
  measure_scalar_pixel(s, r, u++);
  const __m128 zero = _mm_setzero_ps(), inf = _mm_set1_ps(kMaxDepth_m), jump4 = _mm_set1_ps(s.jump);
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  const PixelConsts4 k4(s.k);
  for (; u + 4 <= w - 1; u += 4) {
    const __m128 z = _mm_loadu_ps(r.z + u);
    _mm_storeu_ps(r.out + u, measure_pixel4(z, _mm_loadu_ps(r.c + u), _mm_loadu_ps(r.a + u), _mm_loadu_ps(r.n + u),
                                            _mm_loadu_ps(r.ug + u), _mm_loadu_ps(r.ud + u), k4));
    if (!s.flying) continue;
    // A cheap superset of the edge test (a missing neighbour, 0, also counts as a jump here);
    // the scalar path applies the exact one to the few lanes flagged.
    const __m128 z_ok = _mm_and_ps(_mm_cmpgt_ps(z, zero), _mm_cmplt_ps(z, inf));
    __m128 edge = zero;
    for (const float* q : {r.z + u - 1, r.z + u + 1, r.up + u, r.down + u})
      edge = _mm_or_ps(edge, _mm_cmpgt_ps(_mm_and_ps(_mm_sub_ps(_mm_loadu_ps(q), z), abs_mask), jump4));
    for (int lanes = _mm_movemask_ps(_mm_and_ps(edge, z_ok)); lanes != 0; lanes &= lanes - 1)
      measure_scalar_pixel(s, r, u + std::countr_zero(static_cast<unsigned>(lanes)));
  }
  for (; u < w; ++u) measure_scalar_pixel(s, r, u);
}

// Source pixels 4 at a time; a block where some ray moved redoes its lanes on the scalar path.
void lateral_row_sse2(const LateralSweep& s, const LateralRow& r) {
  const int w = s.w;
  const float* m = s.measured;
  const std::size_t row = static_cast<std::size_t>(r.v) * static_cast<std::size_t>(w);
  const __m128 k4 = _mm_set1_ps(s.k), zero = _mm_setzero_ps(), inf = _mm_set1_ps(kMaxDepth_m);
  const __m128 magic = _mm_set1_ps(kRoundMagic), lim = _mm_set1_ps(60.0f), neg_lim = _mm_set1_ps(-60.0f);
  int u = 0;
  for (; u + 4 <= w; u += 4) {
    const __m128 z0 = _mm_loadu_ps(r.z + u);
    const int valid = _mm_movemask_ps(_mm_and_ps(_mm_cmpgt_ps(z0, zero), _mm_cmplt_ps(z0, inf)));
    const __m128 sigma = _mm_div_ps(k4, z0);
    // as round_small: clamp to +-60, then nearest; a ray stays on its pixel when both rounded
    // displacements are 0, i.e. |d| < 0.5 or d = +-0.5 (ties to even). Image borders clamp a
    // displacement to the pixel itself as well, which the scalar redo handles.
    const __m128 du = _mm_max_ps(_mm_min_ps(_mm_mul_ps(sigma, _mm_loadu_ps(r.nx + u)), lim), neg_lim);
    const __m128 dv = _mm_max_ps(_mm_min_ps(_mm_mul_ps(sigma, _mm_loadu_ps(r.ny + u)), lim), neg_lim);
    const __m128 du_r = _mm_sub_ps(_mm_add_ps(du, magic), magic), dv_r = _mm_sub_ps(_mm_add_ps(dv, magic), magic);
    // Most rays stay on their own pixel beyond ~1.5 m (sigma_px < 0.4): one vector copy then.
    const int unshifted = _mm_movemask_ps(_mm_and_ps(_mm_cmpeq_ps(du_r, zero), _mm_cmpeq_ps(dv_r, zero)));
    if ((valid & unshifted) == 0xF) {
      _mm_storeu_ps(r.out + u, _mm_loadu_ps(m + row + u));
      continue;
    }
    for (int l = 0; l < 4; ++l) lateral_scalar_pixel(s, r, u + l);
  }
  for (; u < w; ++u) lateral_scalar_pixel(s, r, u);
}
#endif

#if MVSKEL_SENSOR_AVX2
// As measure_row_sse2, 8 lanes.
// The row's pointers and flags are copied to locals: vector stores may alias anything, and the
// loop would reload them from the structs after every store.
// E: the effects fixed at compile time (kRuntimeEffects: read from s at run time).
template <unsigned E>
MVSKEL_TARGET_AVX2 void measure_row_avx2(const PixelSweep& s, const PixelRow& r) {
  const int w = s.w;
  const bool flying = E == kRuntimeEffects ? s.flying : (E & kFlyingBit) != 0;
  const float *zr = r.z, *up = r.up, *down = r.down, *c = r.c, *a = r.a, *n = r.n, *ug = r.ug, *ud = r.ud;
  float* out = r.out;
  int u = 0;
  measure_scalar_pixel(s, r, u++);
  const __m256 zero = _mm256_setzero_ps(), inf = _mm256_set1_ps(kMaxDepth_m), jump8 = _mm256_set1_ps(s.jump);
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const PixelConsts8 k8 = broadcast8(s.k);
  for (; u + 8 <= w - 1; u += 8) {
    const __m256 z = _mm256_loadu_ps(zr + u);
    _mm256_storeu_ps(out + u, measure_pixel8<E>(z, _mm256_loadu_ps(c + u), _mm256_loadu_ps(a + u), _mm256_loadu_ps(n + u),
                                             ug + u, ud + u, k8));
    if (!flying) continue;
    const __m256 z_ok = _mm256_and_ps(_mm256_cmp_ps(z, zero, _CMP_GT_OS), _mm256_cmp_ps(z, inf, _CMP_LT_OS));
    // The SSE2 form's superset of the edge test (or-ed, so that a NaN neighbour hides no other).
    __m256 edge = zero;
    for (const float* q : {zr + u - 1, zr + u + 1, up + u, down + u})
      edge = _mm256_or_ps(edge, _mm256_cmp_ps(_mm256_and_ps(_mm256_sub_ps(_mm256_loadu_ps(q), z), abs_mask), jump8, _CMP_GT_OS));
    for (int lanes = _mm256_movemask_ps(_mm256_and_ps(edge, z_ok)); lanes != 0; lanes &= lanes - 1)
      measure_scalar_pixel(s, r, u + std::countr_zero(static_cast<unsigned>(lanes)));
  }
  for (; u < w; ++u) measure_scalar_pixel(s, r, u);
}

// As lateral_row_sse2, 8 lanes: the moved rays' neighbours are read with a masked gather
// (integer indices, exact for any image size).
MVSKEL_TARGET_AVX2 void lateral_row_avx2(const LateralSweep& s, const LateralRow& r) {
  const int w = s.w;
  const float* m = s.measured;
  const float *zr = r.z, *nx = r.nx, *ny = r.ny;
  float* out = r.out;
  const std::size_t row = static_cast<std::size_t>(r.v) * static_cast<std::size_t>(w);
  const __m256 k8 = _mm256_set1_ps(s.k), zero = _mm256_setzero_ps(), inf = _mm256_set1_ps(kMaxDepth_m);
  const __m256 jump8 = _mm256_set1_ps(s.jump);
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 w_max = _mm256_set1_ps(static_cast<float>(w - 1)), h_max = _mm256_set1_ps(static_cast<float>(s.h - 1));
  const __m256i width = _mm256_set1_epi32(w);
  const __m256 v8 = _mm256_set1_ps(static_cast<float>(r.v));
  const __m256 magic = _mm256_set1_ps(kRoundMagic), lim = _mm256_set1_ps(60.0f), neg_lim = _mm256_set1_ps(-60.0f);
  const __m256 lane = _mm256_set_ps(7.0f, 6.0f, 5.0f, 4.0f, 3.0f, 2.0f, 1.0f, 0.0f);
  int u = 0;
  for (; u + 8 <= w; u += 8) {
    const __m256 z0 = _mm256_loadu_ps(zr + u);
    const __m256 valid = _mm256_and_ps(_mm256_cmp_ps(z0, zero, _CMP_GT_OS), _mm256_cmp_ps(z0, inf, _CMP_LT_OS));
    const __m256 sigma = _mm256_div_ps(k8, z0);
    const __m256 uf = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(u)), lane);
    const __m256 du = _mm256_max_ps(_mm256_min_ps(_mm256_mul_ps(sigma, _mm256_loadu_ps(nx + u)), lim), neg_lim);
    const __m256 dv = _mm256_max_ps(_mm256_min_ps(_mm256_mul_ps(sigma, _mm256_loadu_ps(ny + u)), lim), neg_lim);
    const __m256 su =
        _mm256_max_ps(_mm256_min_ps(_mm256_add_ps(uf, _mm256_sub_ps(_mm256_add_ps(du, magic), magic)), w_max), zero);
    const __m256 sv =
        _mm256_max_ps(_mm256_min_ps(_mm256_add_ps(v8, _mm256_sub_ps(_mm256_add_ps(dv, magic), magic)), h_max), zero);
    const __m256 own = _mm256_and_ps(_mm256_loadu_ps(m + row + u), valid);
    const __m256 unshifted = _mm256_and_ps(_mm256_cmp_ps(su, uf, _CMP_EQ_OQ), _mm256_cmp_ps(sv, v8, _CMP_EQ_OQ));
    if (_mm256_movemask_ps(_mm256_and_ps(valid, unshifted)) == 0xFF) {
      _mm256_storeu_ps(out + u, own);
      continue;
    }
    const __m256i idx = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_cvttps_epi32(sv), width), _mm256_cvttps_epi32(su));
    const __m256 other = _mm256_mask_i32gather_ps(zero, m, idx, valid, 4);
    // as lateral_value: own where |other - own| <= jump or own is 0 (also the invalid lanes), else other
    const __m256 same = _mm256_or_ps(_mm256_cmp_ps(_mm256_and_ps(_mm256_sub_ps(other, own), abs_mask), jump8, _CMP_LE_OS),
                                     _mm256_cmp_ps(own, zero, _CMP_EQ_OQ));
    _mm256_storeu_ps(out + u, _mm256_blendv_ps(other, own, same));
  }
  for (; u < w; ++u) lateral_scalar_pixel(s, r, u);
}
#endif

#if MVSKEL_SENSOR_AVX2
unsigned effect_bits(const PixelSweep& s) {
  const PixelConsts& k = s.k;
  return (k.axial ? kAxialBit : 0u) | (k.grazing ? kGrazingBit : 0u) | (k.dark ? kDarkBit : 0u) |
         (k.bias ? kBiasBit : 0u) | (k.clip ? kClipBit : 0u) | (k.quantise ? kQuantiseBit : 0u) |
         (s.flying ? kFlyingBit : 0u);
}

// The kinect_v2 preset's effects; kinect_v2_harsh adds the distance bias.
constexpr unsigned kKinectV2Bits = kAxialBit | kGrazingBit | kDarkBit | kClipBit | kQuantiseBit | kFlyingBit;
#endif

}  // namespace

void measure_row(SimdPath path, const PixelSweep& s, const PixelRow& r) {
#if MVSKEL_SENSOR_AVX2
  if (path == SimdPath::Avx2) {
    switch (effect_bits(s)) {
      case kKinectV2Bits: return measure_row_avx2<kKinectV2Bits>(s, r);
      case kKinectV2Bits | kBiasBit: return measure_row_avx2<kKinectV2Bits | kBiasBit>(s, r);
      default: return measure_row_avx2<kRuntimeEffects>(s, r);
    }
  }
#endif
#if MVSKEL_SENSOR_SSE2
  if (path == SimdPath::Sse2) return measure_row_sse2(s, r);
#endif
  for (int u = 0; u < s.w; ++u) measure_scalar_pixel(s, r, u);
}

void lateral_row(SimdPath path, const LateralSweep& s, const LateralRow& r) {
#if MVSKEL_SENSOR_AVX2
  if (path == SimdPath::Avx2) return lateral_row_avx2(s, r);
#endif
#if MVSKEL_SENSOR_SSE2
  if (path == SimdPath::Sse2) return lateral_row_sse2(s, r);
#endif
  for (int u = 0; u < s.w; ++u) lateral_scalar_pixel(s, r, u);
}

}  // namespace mvskel::sim::sensor::detail
