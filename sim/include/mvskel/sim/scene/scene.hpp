#pragma once
// A scene: the simulator's main input (docs/scene-format.md describes the YAML field by field).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "mvskel/core/error.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/humans/person.hpp"
#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/sensor/sensor_params.hpp"

namespace mvskel::sim::scene {

struct Box {  // furniture: an axis-aligned box standing on the floor, rotated about z
  Eigen::Vector2d centre_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();
  double heading_deg = 0.0;
  Rgb8 colour{120, 100, 80};
};

struct Room {
  // The floor spans [-size_x/2, size_x/2] x [-size_y/2, size_y/2] at z = 0; walls stand on its edges.
  Eigen::Vector2d size_m{6.0, 6.0};
  double wall_height_m = 3.0;
  bool walls = true;
  Rgb8 floor_colour{150, 140, 125};
  Rgb8 wall_colour{200, 200, 195};
  std::vector<Box> furniture;
};

struct SceneCamera {
  std::string name;
  core::KinectCalibration calib;                      // true calibration (rendering uses it)
  core::Isometry3 T_world_colour = core::Isometry3::Identity();
  sensor::CameraClockParams clock;
  sensor::SensorModelParams sensor;
  sensor::CalibrationErrorParams calibration_error;     // what the tracker is handed differs by this
  core::SourceMark mark;
};

// One hour: scenes are simulated frame by frame, and longer runs belong in several scenes. The
// loader holds `duration_s` to it and the command line's --duration options too.
inline constexpr double kMaxSceneDuration_s = 3600.0;
// A room of people; the detections format holds at most 512 skeletons a line (core/io/jsonl.hpp),
// which leaves room for the simulated detector's false positives.
inline constexpr std::size_t kMaxScenePeople = 256;

struct Scene {
  std::filesystem::path path;  // the file it was loaded from (empty when built in code)
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  Room room;
  std::vector<SceneCamera> cameras;
  std::vector<humans::PersonSpec> people;
  // The detector and tracker sections, validated by the tracker's own parsers
  // (tracker/detector_settings.hpp, tracker/fusion_settings.hpp). Kept as YAML with their marks so
  // errors there still point at the scene file's line and column.
  YAML::Node detector;
  YAML::Node tracker;

  // The true rig (what renders) and the rig handed to the tracker (with calibration error).
  core::CameraRig true_rig() const;
  core::CameraRig tracker_rig() const;
};

}  // namespace mvskel::sim::scene
