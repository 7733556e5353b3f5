// The Kinect v2 sensor model, effect by effect, on analytic views.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "analytic_views.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/sensor/sensor_model.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "sim/image_bytes.hpp"

namespace mvskel::sim::sensor {
namespace {

using testing::small_camera;
using testing::step_view;
using testing::wall_view;

// Every effect off: each test switches on the one it pins.
SensorModelParams only() {
  SensorModelParams p = *sensor_preset("ideal");
  return p;
}

using sim::test::same_bytes;

double return_rate(const cv::Mat& depth) {
  return static_cast<double>(cv::countNonZero(depth)) / static_cast<double>(depth.total());
}

// --- axial noise --------------------------------------------------------------------------------

TEST(SensorModelAxial, PerPixelStdMatchesFankhauserWithin10Percent) {
  SensorModelParams p = only();
  p.depth.axial = true;
  const core::PinholeCamera cam = small_camera(24);
  const SensorModel model(p, cam);
  const int frames = 300;
  for (double z : {1.0, 2.0, 3.0, 4.0}) {
    for (double theta : {0.0, 30.0, 60.0}) {
      const render::DepthView view = wall_view(cam, z, theta);
      const int n = cam.width_px * cam.height_px;
      std::vector<double> sum(n, 0.0), sum2(n, 0.0);
      for (int f = 0; f < frames; ++f) {
        const cv::Mat m = model.measure_depth(view, {11, 2, static_cast<std::uint64_t>(f)});
        for (int i = 0; i < n; ++i) {
          const double r = double(m.at<float>(i)) - double(view.depth_m.at<float>(i));
          sum[i] += r;
          sum2[i] += r * r;
        }
      }
      // Per pixel: temporal std over the frames against the model at that pixel's z and incidence.
      double ratio_sum = 0.0;
      for (int i = 0; i < n; ++i) {
        const double mean = sum[i] / frames;
        const double sd = std::sqrt((sum2[i] - frames * mean * mean) / (frames - 1));
        const double model_sd = axial_sigma_m(p.depth, view.depth_m.at<float>(i), view.cos_incidence.at<float>(i));
        const double ratio = sd / model_sd;
        ratio_sum += ratio;
        if (i == n / 2 + cam.width_px / 2) {  // the centre pixel alone, 300 samples: std error ~4 %
          EXPECT_NEAR(ratio, 1.0, 0.10) << "z " << z << " theta " << theta;
        }
      }
      EXPECT_NEAR(ratio_sum / n, 1.0, 0.02) << "z " << z << " theta " << theta;
    }
  }
}

TEST(SensorModelAxial, FormulaIsFankhauser2015) {
  const DepthNoiseParams d;
  // theta = 0: 1.5 - 0.5 z + 0.3 z^2 mm.
  EXPECT_NEAR(axial_sigma_m(d, 2.0, 1.0), (1.5 - 1.0 + 1.2) * 1e-3, 1e-12);
  // theta = 60 deg: theta^2 / (pi/2 - theta)^2 = 4.
  EXPECT_NEAR(axial_sigma_m(d, 4.0, 0.5), (1.5 - 2.0 + 4.8 + 0.1 * 8.0 * 4.0) * 1e-3, 1e-9);
}

// --- ideal, invalid input -----------------------------------------------------------------------

TEST(SensorModelIdeal, ReturnsExactlyTheInput) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  const SensorModel model(*sensor_preset("ideal"), k.depth);
  const render::DepthView view = testing::room_view(k.depth);
  const cv::Mat m = model.measure_depth(view, {1, 0, 0});
  EXPECT_TRUE(same_bytes(m, view.depth_m));
}

TEST(SensorModelInput, NanInfZeroOrNegativeDepthNeverReturns) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  render::DepthView view = testing::room_view(k.depth);
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), -1.0f, -0.0f, 0.0f,
                       std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  cv::Mat is_bad = cv::Mat::zeros(view.depth_m.size(), CV_8UC1);
  for (int r = 0; r < view.depth_m.rows; ++r)
    for (int u = 0; u < view.depth_m.cols; ++u)
      if ((r * 7 + u * 13) % 5 == 0) {
        view.depth_m.at<float>(r, u) = bad[(r + u) % 6];
        is_bad.at<std::uint8_t>(r, u) = 1;
      }
  // NaN incidence and albedo must not leak either.
  view.cos_incidence.at<float>(10, 10) = std::numeric_limits<float>::quiet_NaN();
  view.albedo.at<float>(11, 11) = std::numeric_limits<float>::quiet_NaN();
  for (const char* preset : {"ideal", "kinect_v2", "kinect_v2_harsh"}) {
    const SensorModel model(*sensor_preset(preset), k.depth);
    for (std::uint64_t f = 0; f < 3; ++f) {
      const cv::Mat m = model.measure_depth(view, {5, 1, f});
      for (int r = 0; r < m.rows; ++r)
        for (int u = 0; u < m.cols; ++u) {
          const float z = m.at<float>(r, u);
          ASSERT_TRUE(std::isfinite(z) && z >= 0.0f) << preset << " at " << u << "," << r;
          if (is_bad.at<std::uint8_t>(r, u)) {
            ASSERT_EQ(z, 0.0f) << preset << " at " << u << "," << r;
          }
        }
    }
  }
}

TEST(SensorModelInput, EmptyAndOnePixelViews) {
  for (int size : {0, 1, 5}) {
    core::PinholeCamera cam = small_camera(std::max(size, 1));
    cam.width_px = cam.height_px = size;
    const render::DepthView view = size > 0 ? wall_view(cam, 2.0, 10.0) : testing::empty_view(cam);
    const cv::Mat m = SensorModel(*sensor_preset("kinect_v2_harsh"), small_camera()).measure_depth(view, {1, 0, 0});
    EXPECT_EQ(m.rows, size);
    EXPECT_EQ(m.cols, size);
  }
}

// --- quantisation, range, bias ------------------------------------------------------------------

TEST(SensorModelQuantise, OutputIsWholeMillimetres) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  const SensorModel model(*sensor_preset("kinect_v2"), k.depth);
  const cv::Mat m = model.measure_depth(testing::room_view(k.depth), {3, 0, 4});
  int valid = 0;
  for (int i = 0; i < static_cast<int>(m.total()); ++i) {
    const double mm = double(m.at<float>(i)) * 1000.0;
    if (mm == 0.0) continue;
    ++valid;
    ASSERT_NEAR(mm, std::round(mm), 1e-3);
  }
  EXPECT_GT(valid, static_cast<int>(m.total() / 2));
}

TEST(SensorModelRange, ClipsOutsideHalfToFourAndAHalfMetres) {
  SensorModelParams p = only();
  p.depth.range_clip = true;
  const core::PinholeCamera cam = small_camera();
  const SensorModel model(p, cam);
  for (double z : {0.2, 0.45, 4.6, 6.0}) EXPECT_EQ(return_rate(model.measure_depth(wall_view(cam, z, 0), {})), 0.0) << z;
  for (double z : {0.55, 2.0, 4.4}) EXPECT_EQ(return_rate(model.measure_depth(wall_view(cam, z, 0), {})), 1.0) << z;
  // With noise the clip applies to the measured value: nothing outside the range survives.
  p.depth.axial = true;
  p.depth.axial_scale = 20.0;
  const SensorModel noisy(p, cam);
  for (double z : {0.52, 4.48}) {
    const cv::Mat m = noisy.measure_depth(wall_view(cam, z, 0), {1, 0, 9});
    for (int i = 0; i < static_cast<int>(m.total()); ++i) {
      const float v = m.at<float>(i);
      if (v != 0.0f) {
        ASSERT_TRUE(v >= 0.5f && v <= 4.5f) << v;
      }
    }
    const double rate = return_rate(m);
    EXPECT_GT(rate, 0.2);
    EXPECT_LT(rate, 0.8);
  }
}

TEST(SensorModelBias, AddsBiasPerMetreFromReference) {
  SensorModelParams p = only();
  p.depth.distance_bias = true;
  p.depth.bias_per_m = 0.01;
  p.depth.bias_ref_m = 1.0;
  const core::PinholeCamera cam = small_camera();
  const SensorModel model(p, cam);
  for (double z : {1.0, 3.0}) {
    const cv::Mat m = model.measure_depth(wall_view(cam, z, 0), {});
    EXPECT_NEAR(m.at<float>(0), z + 0.01 * (z - 1.0), 1e-6);
  }
}

// --- dropouts -----------------------------------------------------------------------------------

TEST(SensorModelGrazing, DropoutRateRisesWithIncidence) {
  SensorModelParams p = only();
  p.depth.grazing_dropout = true;  // kinect_v2: none below 70 deg, all beyond 80 deg
  const core::PinholeCamera cam = small_camera(64);
  const SensorModel model(p, cam);
  double previous = -1.0;
  for (double theta : {0.0, 40.0, 60.0, 68.0, 72.0, 75.0, 78.0, 82.0, 86.0}) {
    double drop = 0.0;
    for (std::uint64_t f = 0; f < 8; ++f) drop += 1.0 - return_rate(model.measure_depth(wall_view(cam, 2.0, theta), {2, 0, f}));
    drop /= 8;
    EXPECT_GE(drop, previous) << theta;
    previous = drop;
    if (theta <= 60.0) {
      EXPECT_EQ(drop, 0.0) << theta;
    }
    if (theta >= 86.0) {
      EXPECT_EQ(drop, 1.0) << theta;
    }
    if (theta == 75.0) {
      EXPECT_NEAR(drop, 0.5, 0.08);  // the middle of the 70-80 deg ramp
    }
  }
}

TEST(SensorModelDark, DarkSurfacesDropWithDistance) {
  SensorModelParams p = only();
  p.depth.dark_dropout = true;
  const core::PinholeCamera cam = small_camera(64);
  const SensorModel model(p, cam);
  auto drop = [&](double z, float albedo) {
    return 1.0 - return_rate(model.measure_depth(wall_view(cam, z, 0, albedo), {4, 0, 1}));
  };
  // albedo / z^2 against 0.004 (ramp to 0.006).
  EXPECT_EQ(drop(1.0, 0.03f), 0.0);
  EXPECT_EQ(drop(3.0, 0.03f), 1.0);
  const double mid = drop(std::sqrt(0.03 / 0.005), 0.03f);  // amplitude 0.005: half way up the ramp
  EXPECT_NEAR(mid, 0.5, 0.06);
  EXPECT_EQ(drop(4.4, 0.8f), 0.0);  // a white wall at the far end of the range always returns
  EXPECT_GT(drop(2.6, 0.02f), drop(2.6, 0.04f));
  EXPECT_GT(drop(2.6, 0.03f), drop(2.0, 0.03f));
}

// --- flying and lateral -------------------------------------------------------------------------

TEST(SensorModelFlying, MixedPixelsOnlyAtEdgesAndBetweenTheDepths) {
  SensorModelParams p = only();
  p.depth.flying_pixels = true;
  p.depth.flying_probability = 0.5;
  const core::PinholeCamera cam = small_camera(64);
  const int edge = 30;
  const render::DepthView view = step_view(cam, edge, 1.5f, 3.0f);
  const SensorModel model(p, cam);
  int mixed = 0, edge_pixels = 0;
  for (std::uint64_t f = 0; f < 10; ++f) {
    const cv::Mat m = model.measure_depth(view, {6, 0, f});
    for (int r = 0; r < m.rows; ++r)
      for (int u = 0; u < m.cols; ++u) {
        const float z = m.at<float>(r, u), z_in = view.depth_m.at<float>(r, u);
        const bool at_edge = u == edge - 1 || u == edge;
        edge_pixels += at_edge;
        if (z == z_in) continue;
        ASSERT_TRUE(at_edge) << "mixed pixel away from the edge at " << u << "," << r;
        ASSERT_GT(z, 1.5f);
        ASSERT_LT(z, 3.0f);
        ++mixed;
      }
  }
  EXPECT_NEAR(static_cast<double>(mixed) / edge_pixels, 0.5, 0.05);
}

TEST(SensorModelFlying, NoMixingAcrossSmallSteps) {
  SensorModelParams p = only();
  p.depth.flying_pixels = true;
  p.depth.flying_probability = 1.0;
  const core::PinholeCamera cam = small_camera();
  const render::DepthView view = step_view(cam, 16, 2.0f, 2.05f);  // 5 cm < flying_edge_jump_m
  const cv::Mat m = SensorModel(p, cam).measure_depth(view, {});
  EXPECT_TRUE(same_bytes(m, view.depth_m));
}

TEST(SensorModelLateral, EdgeJittersWithSigmaL) {
  SensorModelParams p = only();
  p.depth.lateral = true;
  const core::PinholeCamera cam = small_camera(64);
  const int edge = 30;
  const render::DepthView view = step_view(cam, edge, 1.0f, 2.0f);
  const SensorModel model(p, cam);
  const double s = lateral_sigma_px(p.depth, 1.0, cam.fx_px);  // ~0.58 px at 1 m
  // The near pixel next to the edge reads the far surface when its ray shifts by >= 1 px right.
  const double expected = 0.5 * std::erfc(0.5 / s / std::numbers::sqrt2);
  int crossed = 0, samples = 0;
  for (std::uint64_t f = 0; f < 80; ++f) {
    const cv::Mat m = model.measure_depth(view, {7, 0, f});
    for (int r = 2; r < m.rows - 2; ++r) {
      crossed += m.at<float>(r, edge - 1) == 2.0f;
      ++samples;
      for (int u = 0; u < edge - 4; ++u) ASSERT_EQ(m.at<float>(r, u), 1.0f);  // far from the edge: untouched
    }
  }
  EXPECT_NEAR(static_cast<double>(crossed) / samples, expected, 0.1 * expected);
}

// --- holes --------------------------------------------------------------------------------------

TEST(SensorModelHoles, RandomHoleRateMatchesProbability) {
  SensorModelParams p = only();
  p.depth.random_holes = true;
  p.depth.hole_probability = 0.01;
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = wall_view(k.depth, 2.0, 0);
  const SensorModel model(p, k.depth);
  double holes = 0;
  const int frames = 10;
  for (std::uint64_t f = 0; f < frames; ++f) holes += 1.0 - return_rate(model.measure_depth(view, {8, 0, f}));
  EXPECT_NEAR(holes / frames, 0.01, 0.0005);
}

TEST(SensorModelHoles, ClusteredHoleAreaMatchesPoissonDiscs) {
  SensorModelParams p = only();
  p.depth.clustered_holes = true;
  p.depth.cluster_rate_per_frame = 5.0;
  p.depth.cluster_radius_px = 4.0;
  p.depth.cluster_discs_mean = 1.0;
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = wall_view(k.depth, 2.0, 0);
  const SensorModel model(p, k.depth);
  const int frames = 200;
  double hole_px = 0;
  for (std::uint64_t f = 0; f < frames; ++f)
    hole_px += static_cast<double>(view.depth_m.total()) * (1.0 - return_rate(model.measure_depth(view, {9, 0, f})));
  // E[area] = rate * pi * E[r^2], r ~ U(R/2, R): E[r^2] = 7 R^2 / 12 (borders and overlaps ~2 %).
  const double expected = 5.0 * std::numbers::pi * 7.0 * 16.0 / 12.0;
  EXPECT_NEAR(hole_px / frames, expected, 0.1 * expected);
  // More discs per cluster: more holes.
  p.depth.cluster_discs_mean = 3.0;
  const SensorModel clustered(p, k.depth);
  double hole_px3 = 0;
  for (std::uint64_t f = 0; f < 50; ++f)
    hole_px3 += static_cast<double>(view.depth_m.total()) * (1.0 - return_rate(clustered.measure_depth(view, {9, 0, f})));
  EXPECT_GT(hole_px3 / 50, 2.0 * expected);
}

// --- determinism --------------------------------------------------------------------------------

TEST(SensorModelSeed, SameSeedByteIdenticalOtherFrameDiffers) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = testing::room_view(k.depth);
  for (const char* preset : {"kinect_v2", "kinect_v2_harsh"}) {
    const SensorModel a(*sensor_preset(preset), k.depth), b(*sensor_preset(preset), k.depth);
    const cv::Mat m1 = a.measure_depth(view, {42, 1, 17});
    // Frame 17 regenerated alone, by another model object, after other frames: identical.
    b.measure_depth(view, {42, 1, 3});
    EXPECT_TRUE(same_bytes(m1, b.measure_depth(view, {42, 1, 17}))) << preset;
    EXPECT_FALSE(same_bytes(m1, a.measure_depth(view, {42, 1, 18}))) << preset;
    EXPECT_FALSE(same_bytes(m1, a.measure_depth(view, {42, 2, 17}))) << preset;
    EXPECT_FALSE(same_bytes(m1, a.measure_depth(view, {43, 1, 17}))) << preset;
  }
}

// --- colour -------------------------------------------------------------------------------------

TEST(SensorModelColour, ShotPlusReadNoiseStdAndMean) {
  const SensorModelParams p = *sensor_preset("kinect_v2");
  const SensorModel model(p, small_camera());
  for (int level : {20, 100, 200}) {
    const cv::Mat grey(270, 480, CV_8UC3, cv::Scalar(level, level, level));
    const cv::Mat noisy = model.add_colour_noise(grey, {1, 0, 2});
    cv::Scalar mean, sd;
    cv::meanStdDev(noisy.reshape(1), mean, sd);
    const double expected = colour_sigma(p.colour, level);
    EXPECT_NEAR(mean[0], level, 0.1) << level;
    // Rounding to 8 bits adds 1/12 level^2 of variance.
    EXPECT_NEAR(sd[0], std::sqrt(expected * expected + 1.0 / 12.0), 0.05 * expected) << level;
  }
}

TEST(SensorModelColour, ClampsInsteadOfWrapping) {
  SensorModelParams p = *sensor_preset("kinect_v2_harsh");
  const SensorModel model(p, small_camera());
  const cv::Mat bright(100, 100, CV_8UC3, cv::Scalar(253, 253, 253)), dark(100, 100, CV_8UC3, cv::Scalar(2, 2, 2));
  double lo, hi;
  cv::minMaxLoc(model.add_colour_noise(bright, {}).reshape(1), &lo, &hi);
  EXPECT_GT(lo, 150);  // sigma ~20 levels at 253 in the harsh preset; a wrap would give < 20
  EXPECT_EQ(hi, 255);
  cv::minMaxLoc(model.add_colour_noise(dark, {}).reshape(1), &lo, &hi);
  EXPECT_EQ(lo, 0);
  EXPECT_LT(hi, 50);
}

TEST(SensorModelColour, DeterministicInPlaceAndOffWhenDisabled) {
  const SensorModel model(*sensor_preset("kinect_v2"), small_camera());
  cv::Mat img(54, 96, CV_8UC3);
  cv::randu(img, 0, 255);
  const cv::Mat a = model.add_colour_noise(img, {3, 1, 5});
  cv::Mat in_place = img.clone();
  model.add_colour_noise(in_place, {3, 1, 5}, in_place);
  EXPECT_TRUE(same_bytes(a, in_place));
  EXPECT_FALSE(same_bytes(a, model.add_colour_noise(img, {3, 1, 6})));
  const SensorModel ideal(*sensor_preset("ideal"), small_camera());
  EXPECT_TRUE(same_bytes(img, ideal.add_colour_noise(img, {3, 1, 5})));
}

// --- presets and validation ---------------------------------------------------------------------

TEST(SensorModelPresets, KinectV2ReturnsMostOfAWallAndHarshFewer) {
  const core::KinectCalibration k = core::kinect_v2_preset();
  const render::DepthView view = wall_view(k.depth, 2.5, 20.0);
  const double normal = return_rate(SensorModel(*sensor_preset("kinect_v2"), k.depth).measure_depth(view, {1, 0, 0}));
  const double harsh = return_rate(SensorModel(*sensor_preset("kinect_v2_harsh"), k.depth).measure_depth(view, {1, 0, 0}));
  EXPECT_GT(normal, 0.97);
  EXPECT_LT(harsh, normal);
}

TEST(SensorModelValidation, RejectsOutOfRangeParameters) {
  const core::PinholeCamera cam = small_camera();
  SensorModelParams p;
  p.depth.hole_probability = -0.1;
  EXPECT_THROW(SensorModel(p, cam), core::InputError);
  p = SensorModelParams{};
  p.depth.min_range_m = 5.0;
  EXPECT_THROW(SensorModel(p, cam), core::InputError);
  p = SensorModelParams{};
  p.colour.read_noise_sigma = -1;
  EXPECT_THROW(SensorModel(p, cam), core::InputError);
  // A missing incidence image when axial noise needs it is a programming error.
  render::DepthView v = wall_view(cam, 2.0, 0);
  v.cos_incidence.release();
  EXPECT_THROW(SensorModel(SensorModelParams{}, cam).measure_depth(v, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mvskel::sim::sensor
