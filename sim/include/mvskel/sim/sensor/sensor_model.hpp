#pragma once
// The Kinect v2 sensor model: turns what the renderer saw (DepthView, ColourView) into what the
// sensor delivers (measured depth with its noise, dropouts and artefacts; a noisy colour image).
// Every effect is a switch with parameters (sensor_params.hpp); docs/noise-model.md explains each
// effect, its sources and the presets' values.
//
// Deterministic: the noise of a frame is a pure function of (scene seed, camera index, frame
// index) and the input, so any frame can be regenerated alone, byte-identical.
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include <string>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/frame.hpp"
#include "mvskel/sim/render/rendered_view.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"
#include "mvskel/sim/sensor/registration.hpp"
#include "mvskel/sim/sensor/sensor_params.hpp"

namespace mvskel::sim::sensor {

// Which frame's noise to draw: seeds Rng::stream(scene_seed, camera_index, frame_index, <effect>).
struct FrameSeed {
  std::uint64_t scene_seed = 1;
  int camera_index = 0;
  std::uint64_t frame_index = 0;
};

// Axial noise standard deviation of Fankhauser et al. 2015 in metres, for a surface at depth z_m
// seen at incidence angle acos(cos_incidence): the exact formula (the sensor model evaluates it
// with a polynomial acos, within 0.1 % up to 80 deg). The angle is capped at 89 deg, where the formula diverges.
double axial_sigma_m(const DepthNoiseParams& params, double z_m, double cos_incidence);

// Lateral noise in depth pixels at depth z_m: sigma_L / z * fx.
double lateral_sigma_px(const DepthNoiseParams& params, double z_m, double fx_px);

// Standard deviation of colour noise at 8-bit level `level`: sqrt(gain * level + read^2).
double colour_sigma(const ColourNoiseParams& params, double level);

class SensorModel {
 public:
  // depth_camera: the intrinsics of the depth camera whose views this model measures (its fx
  // converts lateral noise from millimetres to pixels). Throws InputError on a parameter out of
  // range (negative sigma, probability outside [0, 1], min_range_m >= max_range_m...).
  SensorModel(const SensorModelParams& params, const core::PinholeCamera& depth_camera);

  // Measured depth, CV_32FC1 metres at the view's size, 0 = no return. A NaN, infinite, zero,
  // negative (or >= 1e6 m) input depth is no data and never yields a return. view.cos_incidence and view.albedo
  // must have depth_m's size when an effect needs them (axial, grazing, dark dropouts); otherwise
  // they may be empty. `out` is reallocated only when its size or type differs; it must not
  // share data with the view.
  void measure_depth(const render::DepthView& view, const FrameSeed& seed, cv::Mat& depth_m_out) const;
  cv::Mat measure_depth(const render::DepthView& view, const FrameSeed& seed) const;

  // Shot + read noise on an 8-bit BGR image (CV_8UC3), rounded and clamped to [0, 255]. With
  // colour noise disabled, a copy of the input. `out` may be the input itself (in place).
  void add_colour_noise(const cv::Mat& bgr, const FrameSeed& seed, cv::Mat& bgr_out) const;
  cv::Mat add_colour_noise(const cv::Mat& bgr, const FrameSeed& seed) const;

  const SensorModelParams& params() const { return params_; }
  const core::PinholeCamera& depth_camera() const { return depth_camera_; }

 private:
  SensorModelParams params_;
  core::PinholeCamera depth_camera_;
};

// Everything a Kinect delivers for one capture: measured depth (seeded by the capture's camera and
// frame index), noisy colour, and the measured depth registered into the colour camera. `depth`
// is the view rendered at capture.stamp_s, `colour` the one rendered at capture.colour_stamp_s.
core::RgbdFrame measure_frame(const SensorModel& model, const Registration& registration,
                              const render::DepthView& depth, const render::ColourView& colour, const Capture& capture,
                              const std::string& camera_name, std::uint64_t scene_seed);

// Throws InputError naming the first field out of range ("sensor.depth.hole_probability: ...").
void validate(const SensorModelParams& params);

}  // namespace mvskel::sim::sensor
