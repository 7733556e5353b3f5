#pragma once
// The `sensor:` section of a camera: a preset name (sensor_presets.hpp) or a mapping with an
// optional preset and per-field overrides of SensorModelParams (docs/scene-format.md lists them).
#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/sim/sensor/sensor_params.hpp"

namespace mvskel::sim::scene {

// `base` is what the camera gets without a preset key (the camera defaults' sensor).
sensor::SensorModelParams parse_sensor(const core::yaml::Value& value, const sensor::SensorModelParams& base);

}  // namespace mvskel::sim::scene
