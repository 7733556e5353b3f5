// The scalar, SSE2 and AVX2 forms of the per-pixel depth model must agree bit for bit: the pass
// sends interior pixels through a vector form and borders, tails and edge pixels through the
// scalar one, picks AVX2 or SSE2 by the CPU, and a frame must not depend on which path a pixel took.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <utility>

#include "analytic_views.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "sensor/depth_pass.hpp"
#include "sensor/pixel_model.hpp"
#include "sensor/pixel_model_avx2.hpp"

namespace mvskel::sim::sensor::detail {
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

// Inputs of 8 lanes: mostly ordinary values, sometimes a special one (NaN, inf, 0, -0, ...).
struct Lanes {
  float z[8], c[8], a[8], n[8], ug[8], ud[8];
};

Lanes random_lanes(core::Rng& rng) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float specials[] = {nan, inf, -inf, 0.0f, -0.0f, -1.0f, 0.5f, 4.5f, 1e30f, 1e-30f};
  auto pick = [&](double lo, double hi) {
    if (rng.uniform() < 0.05) return specials[rng.below(10)];
    return static_cast<float>(rng.uniform(lo, hi));
  };
  Lanes x;
  for (int l = 0; l < 8; ++l) {
    x.z[l] = pick(0.0, 6.0);
    x.c[l] = pick(-0.1, 1.1);
    x.a[l] = pick(-0.1, 1.0);
    x.n[l] = pick(-4.0, 4.0);
    x.ug[l] = static_cast<float>(rng.uniform());
    x.ud[l] = static_cast<float>(rng.uniform());
  }
  return x;
}

// `vector_form(lanes, k, out)` fills out[0..8) with the vector form's results; each must equal
// the scalar form's bit for bit, for the preset with and without clip and quantisation.
template <class VectorForm>
void expect_same_as_scalar(const char* name, std::uint64_t seed, VectorForm vector_form) {
  core::Rng rng(seed);
  for (bool all : {false, true}) {
    DepthNoiseParams d = sensor_preset("kinect_v2")->depth;
    if (!all) d.quantise_mm = d.range_clip = false;
    const PixelConsts k = consts_for(d);
    for (int i = 0; i < 25000; ++i) {
      const Lanes x = random_lanes(rng);
      float out[8];
      vector_form(x, k, out);
      for (int l = 0; l < 8; ++l) {
        const float s = measure_pixel(x.z[l], x.c[l], x.a[l], x.n[l], x.ug[l], x.ud[l], k);
        ASSERT_EQ(std::memcmp(&s, &out[l], sizeof(float)), 0)
            << "z " << x.z[l] << " c " << x.c[l] << " a " << x.a[l] << " n " << x.n[l] << ": scalar " << s << " "
            << name << " " << out[l];
        ASSERT_TRUE(s >= 0.0f) << s;  // never NaN, never negative
      }
    }
  }
}

#if MVSKEL_SENSOR_SSE2
TEST(PixelModel, ScalarAndSse2FormsAreBitIdentical) {
  expect_same_as_scalar("sse2", 99, [](const Lanes& x, const PixelConsts& k, float* out) {
    const PixelConsts4 k4(k);
    for (int h = 0; h < 8; h += 4)
      _mm_storeu_ps(out + h, measure_pixel4(_mm_loadu_ps(x.z + h), _mm_loadu_ps(x.c + h), _mm_loadu_ps(x.a + h),
                                            _mm_loadu_ps(x.n + h), _mm_loadu_ps(x.ug + h), _mm_loadu_ps(x.ud + h), k4));
  });
}
#endif

#if MVSKEL_SENSOR_AVX2
MVSKEL_TARGET_AVX2 void measure8(const Lanes& x, const PixelConsts& k, float* out) {
  _mm256_storeu_ps(out, measure_pixel8(_mm256_loadu_ps(x.z), _mm256_loadu_ps(x.c), _mm256_loadu_ps(x.a),
                                       _mm256_loadu_ps(x.n), x.ug, x.ud, broadcast8(k)));
}

TEST(PixelModel, ScalarAndAvx2FormsAreBitIdentical) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2";
  expect_same_as_scalar("avx2", 98, measure8);
}
#endif

// Whole frames (flying pixels, lateral gather, borders, odd widths, invalid pixels) are
// byte-identical on the scalar, SSE2 and AVX2 paths, for every preset.
TEST(DepthPass, FrameIsTheSameOnEveryInstructionSetPath) {
  for (int width : {512, 37}) {
    core::PinholeCamera cam = core::kinect_v2_preset().depth;
    cam.width_px = width;
    cam.cx_px = std::min(cam.cx_px, width - 1.0);
    render::DepthView view = testing::room_view(cam);
    // Some no-data pixels, inside runs and at edges, to exercise the invalid lanes.
    for (int v = 0; v < view.depth_m.rows; v += 7)
      view.depth_m.at<float>(v, (v * 13) % width) = v % 2 ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
    // The presets (compile-time effect sets on the AVX2 path) and one other set (run-time switches).
    DepthNoiseParams other_set = sensor_preset("kinect_v2")->depth;
    other_set.flying_pixels = other_set.range_clip = false;
    const std::pair<const char*, DepthNoiseParams> sets[] = {{"kinect_v2", sensor_preset("kinect_v2")->depth},
                                                             {"kinect_v2_harsh", sensor_preset("kinect_v2_harsh")->depth},
                                                             {"kinect_v2 without flying pixels and clip", other_set}};
    for (const auto& [preset, d] : sets) {
      const DepthPassKeys keys{11, 12, 13, 14};
      cv::Mat scalar(view.depth_m.size(), CV_32FC1), other(view.depth_m.size(), CV_32FC1);
      measure_depth_pass(d, cam.fx_px, view, keys, scalar, SimdPath::Scalar);
      for (SimdPath path : {SimdPath::Sse2, SimdPath::Avx2, SimdPath::Best}) {
        other.setTo(-1.0f);
        measure_depth_pass(d, cam.fx_px, view, keys, other, path);
        ASSERT_EQ(std::memcmp(scalar.data, other.data, scalar.total() * sizeof(float)), 0)
            << preset << " width " << width << " path " << static_cast<int>(resolve(path));
      }
    }
  }
}

TEST(PixelModel, AcosApproximationWithinAbramowitzStegunBound) {
  for (int i = 0; i <= 1000; ++i) {
    const float c = static_cast<float>(i) / 1000.0f;
    ASSERT_NEAR(acos_unit(c), std::acos(static_cast<double>(c)), 1e-4) << c;
  }
}

}  // namespace
}  // namespace mvskel::sim::sensor::detail
