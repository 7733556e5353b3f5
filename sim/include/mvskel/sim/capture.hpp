#pragma once
// One simulated capture: what the Kinect delivered, the exact truth behind it, and the depth
// view's label images (for files and studies; the tracker never sees them).
#include "mvskel/core/frame.hpp"
#include "mvskel/core/ground_truth.hpp"

namespace mvskel::sim {

struct SimulatedCapture {
  core::RgbdFrame frame;
  core::FrameTruth truth;
  cv::Mat depth_instance;  // CV_16UC1 person id + 1 in the depth image (0 = room)
  cv::Mat depth_part;      // CV_8UC1 BodyPart in the depth image
};

}  // namespace mvskel::sim
