#include "mvskel/network/topics.hpp"

#include <cctype>

#include "mvskel/core/error.hpp"

namespace mvskel::network::topics {

std::string colour_image(std::string_view c) { return "rt/" + std::string(c) + "/color/image_raw"; }
std::string colour_info(std::string_view c) { return "rt/" + std::string(c) + "/color/camera_info"; }
std::string depth_image(std::string_view c) { return "rt/" + std::string(c) + "/depth_registered/image_raw"; }
std::string depth_info(std::string_view c) { return "rt/" + std::string(c) + "/depth_registered/camera_info"; }
std::string capture(std::string_view c) { return "rt/mvskel/" + std::string(c) + "/capture"; }
std::string frame_truth(std::string_view c) { return "rt/mvskel/" + std::string(c) + "/frame_truth"; }
std::string skeletons(std::string_view c) { return "rt/mvskel/" + std::string(c) + "/skeletons"; }
std::string colour_frame(std::string_view c) { return std::string(c) + "_color_optical_frame"; }

Qos image_qos() { return {true, 2, false}; }
Qos stream_qos() { return {true, 256, false}; }
Qos status_qos() { return {true, 64, false}; }
Qos latched_qos() { return {true, 1, true}; }

void check_camera_name(std::string_view camera) {
  bool ok = !camera.empty() && std::isalpha(static_cast<unsigned char>(camera.front()));
  for (char ch : camera) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
  if (!ok)
    throw core::InputError("camera name '" + std::string(camera) +
                           "' cannot name a ROS 2 topic: use letters, digits and '_', starting with a letter");
}

}  // namespace mvskel::network::topics
