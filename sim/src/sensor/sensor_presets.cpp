#include "mvskel/sim/sensor/sensor_presets.hpp"

namespace mvskel::sim::sensor {

std::optional<SensorModelParams> sensor_preset(std::string_view name) {
  SensorModelParams p;  // the struct's defaults are the kinect_v2 figures
  p.preset = std::string(name);
  if (name == "kinect_v2") return p;
  if (name == "ideal") {
    auto& d = p.depth;
    d.axial = d.lateral = d.quantise_mm = d.range_clip = false;
    d.grazing_dropout = d.dark_dropout = d.flying_pixels = false;
    d.random_holes = d.clustered_holes = d.distance_bias = false;
    p.colour.enabled = false;
    return p;
  }
  if (name == "kinect_v2_harsh") {
    auto& d = p.depth;
    d.axial_scale = 2.0;
    d.lateral_sigma_mm = 3.1;         // Fankhauser's shadow-variant lateral figure
    d.grazing_angle_deg = 70.0;
    d.flying_probability = 0.9;
    d.hole_probability = 0.01;
    d.cluster_rate_per_frame = 8.0;
    d.cluster_radius_px = 8.0;
    d.dark_albedo_threshold = 0.01;   // mid-grey (albedo 0.2) starts dropping beyond ~3.7 m
    d.distance_bias = true;           // a few cm at 2-3 m (InfiniTAM #33, anecdotal)
    d.bias_per_m = 0.015;
    p.colour.shot_noise_gain = 1.5;
    p.colour.read_noise_sigma = 4.0;
    return p;
  }
  return std::nullopt;
}

std::string_view sensor_preset_names() { return "ideal, kinect_v2, kinect_v2_harsh"; }

}  // namespace mvskel::sim::sensor
