#pragma once
// One entry of `cameras:` and the `camera_defaults:` section (docs/scene-format.md).
#include <filesystem>

#include "mvskel/core/yaml_reader.hpp"
#include "mvskel/sim/scene.hpp"

namespace mvskel::sim::scene {

// What a camera gets for the sections it leaves out.
struct CameraDefaults {
  KinectCalibration calib;  // kinect_v2 preset, QHD colour
  CameraClockParams clock;
  SensorModelParams sensor;  // kinect_v2 preset
  CalibrationErrorParams calibration_error;
  CameraDefaults();
};

CameraDefaults parse_camera_defaults(const yaml::Value& value, const std::filesystem::path& base_dir);
// `room` is used for the position check (camera inside the room, not in a wall).
SceneCamera parse_camera(const yaml::Value& value, const CameraDefaults& defaults, const Room& room,
                         const std::filesystem::path& base_dir);
// Names end up in file names and in `--cameras a,b` lists: letters, digits, '_', '-', '.'.
void check_name(const yaml::Value& value, const std::string& name);

}  // namespace mvskel::sim::scene
