#pragma once
// Named sensor-model presets: `ideal` (exact depth, no effects), `kinect_v2` (the published
// Kinect v2 figures of shared/notes/kinect-v2.md), `kinect_v2_harsh` (the same, worse: for
// robustness studies).
#include <optional>
#include <string_view>

#include "mvskel/sim/sensor/sensor_params.hpp"

namespace mvskel::sim::sensor {

std::optional<SensorModelParams> sensor_preset(std::string_view name);
std::string_view sensor_preset_names();  // "ideal, kinect_v2, kinect_v2_harsh"

}  // namespace mvskel::sim::sensor
