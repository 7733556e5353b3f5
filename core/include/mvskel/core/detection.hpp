#pragma once
// The single-view detector's output (section III-B): 3D skeletons in the camera frame, stamped
// with the capture time (never the processing time: the original stamped at publish time).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/joints.hpp"

namespace mvskel::core {

struct DetectedJoint {
  Eigen::Vector3d p_camera_m = Eigen::Vector3d::Zero();  // lifted point, colour camera frame
  Eigen::Vector2d uv_px = Eigen::Vector2d::Zero();       // 2D detection in the colour image
  float confidence = 0.0f;                               // 2D detector's confidence in [0, 1]
  bool valid = false;                                    // passed the lifting validity rules
};

struct DetectedSkeleton {
  JointArray<DetectedJoint> joints{};
  float confidence = 0.0f;  // the person's score from the 2D backend
  int valid_joints() const;
};

struct Detection {
  int camera_index = -1;
  std::string camera_name;
  std::uint64_t frame_index = 0;
  double stamp_s = 0.0;  // capture time of the colour image the skeletons were found in
  std::vector<DetectedSkeleton> skeletons;
};

}  // namespace mvskel::core
