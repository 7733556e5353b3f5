#pragma once
// Parameters of the Kinect v2 sensor model and of a camera's clock. Every effect is a switch with
// its parameters; the presets `ideal`, `kinect_v2`, `kinect_v2_harsh` fill them (sensor_model.hpp).
// Sources of the numbers: shared/notes/kinect-v2.md (docs/noise-model.md explains each).
#include <string>

namespace mvskel::sim::sensor {

struct DepthNoiseParams {
  // Axial noise, Fankhauser et al. 2015:
  // sigma_z[mm] = a0 + a1 z + a2 z^2 + a3 z^1.5 theta^2 / (pi/2 - theta)^2 (z in m).
  bool axial = true;
  double axial_a0_mm = 1.5, axial_a1_mm = -0.5, axial_a2_mm = 0.3, axial_a3_mm = 0.1;
  double axial_scale = 1.0;  // multiplies sigma_z (noise-model studies)
  // Lateral noise: a ray displaced by N(0, sigma_L) that crosses a depth edge (measured depths
  // differing by more than flying_edge_jump_m) returns the neighbour's depth; on a continuous
  // surface the pixel keeps its own (the axial sigma already holds the slope's share,
  // docs/noise-model.md).
  bool lateral = true;
  double lateral_sigma_mm = 1.6;
  bool quantise_mm = true;            // 16-bit millimetre output
  bool range_clip = true;
  double min_range_m = 0.5, max_range_m = 4.5;  // libfreenect2 defaults
  bool grazing_dropout = true;        // no return beyond this incidence angle...
  double grazing_angle_deg = 80.0;    // ...ramping up from grazing_ramp_deg below it
  double grazing_ramp_deg = 10.0;
  bool dark_dropout = true;           // low-amplitude invalidation on dark surfaces
  // albedo (0..1) / z[m]^2 below which: no return. 0.004: black cloth (albedo 0.03) starts
  // dropping beyond ~2.2 m, a white wall (0.8) returns over the whole range (docs/noise-model.md).
  double dark_albedo_threshold = 0.004;
  double dark_ramp = 0.5;             // added: dropout probability falls from 1 at the threshold to 0
                                      // at threshold * (1 + dark_ramp) (soft edge, docs/noise-model.md)
  bool flying_pixels = true;          // mixed depths at discontinuities
  double flying_edge_jump_m = 0.10;   // neighbour depth jump that makes an edge (flying and lateral)
  double flying_probability = 0.5;    // share of edge pixels that become mixed
  bool random_holes = true;
  double hole_probability = 0.002;    // per pixel
  bool clustered_holes = true;
  double cluster_rate_per_frame = 2.0;  // Poisson mean of hole clusters per frame
  double cluster_radius_px = 4.0;
  double cluster_discs_mean = 3.0;    // added: mean number of discs per cluster (1 + Poisson)
  bool distance_bias = false;         // systematic ToF bias: bias_m = bias_per_m * (z - bias_ref_m)
  double bias_per_m = 0.01, bias_ref_m = 1.0;
};

struct ColourNoiseParams {
  bool enabled = true;
  double shot_noise_gain = 0.6;  // variance of shot noise per unit of signal (8-bit levels)
  double read_noise_sigma = 1.5; // 8-bit levels
};

struct SensorModelParams {
  std::string preset = "kinect_v2";
  DepthNoiseParams depth;
  ColourNoiseParams colour;
};

struct CameraClockParams {
  double rate_hz = 30.0;
  double offset_s = 0.0;            // phase of the first capture after scene start
  double jitter_s = 0.0;            // std of capture-time jitter (Gaussian, truncated at 3 sigma)
  double drop_probability = 0.0;    // per frame
  double colour_depth_offset_s = 0.0;  // colour capture time minus depth capture time
};

// Calibration error injection: the tracker is handed this perturbed calibration, the renderer
// uses the true one.
struct CalibrationErrorParams {
  double rotation_deg = 0.0;        // angle of a rotation about a seeded random axis
  double translation_m = 0.0;       // length of a translation in a seeded random direction
  double focal_scale = 1.0;         // multiplies fx, fy of the colour camera handed to the tracker
};

}  // namespace mvskel::sim::sensor
