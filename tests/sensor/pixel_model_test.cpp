// The scalar and SSE2 forms of the per-pixel depth model must agree bit for bit: the pass sends
// interior pixels through the vector form and borders, tails and edge pixels through the scalar
// one, and a frame must not depend on which path a pixel took.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "mvskel/core/random.hpp"
#include "mvskel/sim/sensor_presets.hpp"
#include "sensor/pixel_model.hpp"

namespace mvskel::sim::detail {
namespace {

PixelConsts consts_for(const DepthNoiseParams& d) {
  PixelConsts k;
  k.axial = d.axial;
  k.grazing = d.grazing_dropout;
  k.dark = d.dark_dropout;
  k.bias = true;
  k.clip = d.range_clip;
  k.quantise = d.quantise_mm;
  k.a0 = 1.5e-3f, k.a1 = -0.5e-3f, k.a2 = 0.3e-3f, k.a3 = 0.1e-3f;
  k.theta_cap = 1.5533f;
  k.graze_start = 1.2217f, k.graze_inv_ramp = 5.7296f;
  k.dark_soft = 0.006f, k.dark_inv_width = 500.0f;
  k.bias_k = 0.01f, k.bias_ref = 1.0f;
  k.z_min = 0.5f, k.z_max = 4.5f;
  return k;
}

#if MVSKEL_SENSOR_SSE2
TEST(PixelModel, ScalarAndSse2FormsAreBitIdentical) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float specials[] = {nan, inf, -inf, 0.0f, -0.0f, -1.0f, 0.5f, 4.5f, 1e30f, 1e-30f};
  Rng rng(99);
  auto pick = [&](double lo, double hi) {
    // Mostly ordinary values, sometimes a special one.
    if (rng.uniform() < 0.05) return specials[rng.below(10)];
    return static_cast<float>(rng.uniform(lo, hi));
  };
  for (bool all : {false, true}) {
    DepthNoiseParams d = sensor_preset("kinect_v2")->depth;
    if (!all) d.quantise_mm = d.range_clip = false;
    const PixelConsts k = consts_for(d);
    const PixelConsts4 k4(k);
    for (int i = 0; i < 50000; ++i) {
      alignas(16) float z[4], c[4], a[4], n[4], ug[4], ud[4], out[4];
      for (int l = 0; l < 4; ++l) {
        z[l] = pick(0.0, 6.0);
        c[l] = pick(-0.1, 1.1);
        a[l] = pick(-0.1, 1.0);
        n[l] = pick(-4.0, 4.0);
        ug[l] = static_cast<float>(rng.uniform());
        ud[l] = static_cast<float>(rng.uniform());
      }
      _mm_store_ps(out, measure_pixel4(_mm_load_ps(z), _mm_load_ps(c), _mm_load_ps(a), _mm_load_ps(n),
                                       _mm_load_ps(ug), _mm_load_ps(ud), k4));
      for (int l = 0; l < 4; ++l) {
        const float s = measure_pixel(z[l], c[l], a[l], n[l], ug[l], ud[l], k);
        ASSERT_EQ(std::memcmp(&s, &out[l], sizeof(float)), 0)
            << "z " << z[l] << " c " << c[l] << " a " << a[l] << " n " << n[l] << ": scalar " << s << " sse2 " << out[l];
        ASSERT_TRUE(s >= 0.0f) << s;  // never NaN, never negative
      }
    }
  }
}
#endif

TEST(PixelModel, AcosApproximationWithinAbramowitzStegunBound) {
  for (int i = 0; i <= 1000; ++i) {
    const float c = static_cast<float>(i) / 1000.0f;
    ASSERT_NEAR(acos_unit(c), std::acos(static_cast<double>(c)), 1e-4) << c;
  }
}

}  // namespace
}  // namespace mvskel::sim::detail
