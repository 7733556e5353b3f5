#pragma once
// A calibrated RGB-D camera network: per Kinect its colour and depth cameras, the depth->colour
// extrinsic, and the pose of the colour camera in the world (the paper's T_C^W).
#include <optional>
#include <string>
#include <vector>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/transform.hpp"

namespace mvskel::core {

// One Kinect-class unit, as iai_kinect2 calibrates it.
struct KinectCalibration {
  PinholeCamera colour;
  PinholeCamera depth;                                      // the IR / depth camera
  Isometry3 T_colour_depth = Isometry3::Identity();        // p_colour = T_colour_depth * p_depth
  double depth_shift_m = 0.0;                              // calib_depth.yaml depthShift (mm there)
};

struct RigCamera {
  std::string name;
  KinectCalibration calib;
  Isometry3 T_world_colour = Isometry3::Identity();

  Isometry3 T_world_depth() const { return T_world_colour * calib.T_colour_depth; }
};

struct CameraRig {
  std::vector<RigCamera> cameras;

  // Index of the camera with this name, if any.
  std::optional<int> find(const std::string& name) const;
};

// Kinect v2 nominal parameters (see docs/kinect-v2.md; values from shared notes: widely copied
// defaults for the intrinsics, iai_kinect2 calib_pose for the IR->colour translation).
enum class ColourResolution { Full1080p, QHD540p };
KinectCalibration kinect_v2_preset(ColourResolution resolution = ColourResolution::QHD540p);

}  // namespace mvskel::core
