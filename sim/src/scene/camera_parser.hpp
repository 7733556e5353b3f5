#pragma once
// One entry of `cameras:` and the `camera_defaults:` section (docs/scene-format.md).
#include <filesystem>

#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {

// What a camera gets for the sections it leaves out.
struct CameraDefaults {
  core::KinectCalibration calib;  // kinect_v2 preset, QHD colour
  sensor::CameraClockParams clock;
  sensor::SensorModelParams sensor;  // kinect_v2 preset
  sensor::CalibrationErrorParams calibration_error;
  CameraDefaults();
};

CameraDefaults parse_camera_defaults(const core::yaml::Value& value, const std::filesystem::path& base_dir);
// `room` is used for the position check (camera inside the room, not in a wall).
SceneCamera parse_camera(const core::yaml::Value& value, const CameraDefaults& defaults, const Room& room,
                         const std::filesystem::path& base_dir);
// Names end up in file names and in `--cameras a,b` lists: core::io::name_problem's rule (1 to 64
// letters, digits, '_', '-', '.'); a name it refuses is an InputError at `value`.
void check_name(const core::yaml::Value& value, const std::string& name);

}  // namespace mvskel::sim::scene
