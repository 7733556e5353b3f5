#pragma once
// The `sensor:` section of a camera: a preset name (sensor_presets.hpp) or a mapping with an
// optional preset and per-field overrides of SensorModelParams (docs/scene-format.md lists them).
#include "mvskel/core/yaml_reader.hpp"
#include "mvskel/sim/sensor_params.hpp"

namespace mvskel::sim::scene {

// `base` is what the camera gets without a preset key (the camera defaults' sensor).
SensorModelParams parse_sensor(const yaml::Value& value, const SensorModelParams& base);

}  // namespace mvskel::sim::scene
