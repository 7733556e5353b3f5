#pragma once
// What one Kinect delivers at one capture: the simulator's sensor model produces it, the detector
// consumes it. Nothing in here is ground truth.
#include <cstdint>
#include <string>

#include <opencv2/core/mat.hpp>

namespace mvskel::core {

struct RgbdFrame {
  int camera_index = -1;          // index into the CameraRig
  std::string camera_name;
  std::uint64_t frame_index = 0;  // per camera, counts captures including dropped ones
  double stamp_s = 0.0;           // depth capture time on the scene clock (seconds from start)
  double colour_stamp_s = 0.0;    // colour capture time (Kinect v2 colour and depth are not triggered together)
  cv::Mat colour_bgr;             // CV_8UC3 at the colour camera's resolution
  cv::Mat depth_m;                // CV_32FC1 at the depth camera's resolution; 0 = no return
  cv::Mat registered_depth_m;     // CV_32FC1 depth resampled into the colour camera; 0 = none
};

}  // namespace mvskel::core
