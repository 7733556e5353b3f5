#pragma once
// The topics of the camera network in one place: names, types and QoS (docs/network.md lists
// them). ROS 2's mapping: the DDS topic of ROS name /x/y is "rt/x/y". Per camera (its scene or
// rig name, which must be a valid ROS name component):
//   rt/<cam>/color/image_raw, rt/<cam>/color/camera_info                 sensor_msgs/Image, CameraInfo
//   rt/<cam>/depth_registered/image_raw, rt/<cam>/depth_registered/camera_info
//   rt/mvskel/<cam>/capture       mvskel_msgs/CaptureInfo      exact stamps, frame index, order
//   rt/mvskel/<cam>/frame_truth   mvskel_msgs/FrameTruth       for the simulated 2D detector only
//   rt/mvskel/<cam>/skeletons     mvskel_msgs/SkeletonArray    the camera node's detections
// and for the network:
//   rt/mvskel/tracks              mvskel_msgs/SkeletonTrackArray   the fusion node's tracks
//   rt/mvskel/markers             visualization_msgs/MarkerArray   the tracks, for viewers
//   rt/mvskel/ground_truth        mvskel_msgs/GroundTruth          for scoring only
//   rt/mvskel/status              mvskel_msgs/NodeStatus           every node's state and counters
//   rt/clock                      rosgraph_msgs/Clock              the simulated time
//   rt/tf_static                  tf2_msgs/TFMessage               the cameras' poses in "world"
#include <string>
#include <string_view>
#include <vector>

#include "mvskel/network/dds.hpp"

namespace mvskel::network::topics {

std::string colour_image(std::string_view camera);
std::string colour_info(std::string_view camera);
std::string depth_image(std::string_view camera);
std::string depth_info(std::string_view camera);
std::string capture(std::string_view camera);
std::string frame_truth(std::string_view camera);
std::string skeletons(std::string_view camera);
inline constexpr const char* kTracks = "rt/mvskel/tracks";
inline constexpr const char* kMarkers = "rt/mvskel/markers";
inline constexpr const char* kGroundTruth = "rt/mvskel/ground_truth";
inline constexpr const char* kStatus = "rt/mvskel/status";
inline constexpr const char* kClock = "rt/clock";
inline constexpr const char* kTfStatic = "rt/tf_static";

// The frame ids of the messages: a camera's colour optical frame (as in tf_static), the world.
std::string colour_frame(std::string_view camera);
inline constexpr const char* kWorldFrame = "world";

// QoS. Images and their camera infos: reliable keep-last, so that multi-megabyte images survive
// the loss of a fragment, and a reader that falls behind gets the newest (ROS 2's best-effort
// sensor_data readers match a reliable writer). Captures, skeletons and tracks: reliable with a
// bounded history (a few seconds at 30 Hz per camera). Status: reliable, a history per node.
// tf_static: transient local, so that late joiners get the cameras.
Qos image_qos();
Qos stream_qos();
Qos status_qos();
Qos latched_qos();

// Throws InputError when `camera` cannot be a ROS name component ([A-Za-z][A-Za-z0-9_]*), which
// every topic of the camera needs.
void check_camera_name(std::string_view camera);

}  // namespace mvskel::network::topics
