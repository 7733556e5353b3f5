#pragma once
// The message types of the camera network, generated from idl/*.idl by Cyclone's idlc (C
// structs, see idl/ for every field's meaning), and their DDS type support. The ROS 2 types keep
// ROS's names on the wire (sensor_msgs::msg::dds_::Image_): ROS 2 tools decode them as their own.
#include "builtin_interfaces.h"
#include "geometry_msgs.h"
#include "mvskel/network/dds.hpp"
#include "mvskel_msgs.h"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "visualization_msgs.h"

namespace mvskel::network {

namespace msg {
using Time = builtin_interfaces_msg_dds__Time_;
using Header = std_msgs_msg_dds__Header_;
using ColorRGBA = std_msgs_msg_dds__ColorRGBA_;
using Point = geometry_msgs_msg_dds__Point_;
using TransformStamped = geometry_msgs_msg_dds__TransformStamped_;
using TFMessage = tf2_msgs_msg_dds__TFMessage_;
using Image = sensor_msgs_msg_dds__Image_;
using CameraInfo = sensor_msgs_msg_dds__CameraInfo_;
using Clock = rosgraph_msgs_msg_dds__Clock_;
using Marker = visualization_msgs_msg_dds__Marker_;
using MarkerArray = visualization_msgs_msg_dds__MarkerArray_;
using Joint3D = mvskel_msgs_msg_dds__Joint3D_;
using Skeleton = mvskel_msgs_msg_dds__Skeleton_;
using SkeletonArray = mvskel_msgs_msg_dds__SkeletonArray_;
using CaptureInfo = mvskel_msgs_msg_dds__CaptureInfo_;
using JointTrack = mvskel_msgs_msg_dds__JointTrack_;
using Baseline = mvskel_msgs_msg_dds__Baseline_;
using SkeletonTrack = mvskel_msgs_msg_dds__SkeletonTrack_;
using SkeletonTrackArray = mvskel_msgs_msg_dds__SkeletonTrackArray_;
using PersonPose = mvskel_msgs_msg_dds__PersonPose_;
using GroundTruth = mvskel_msgs_msg_dds__GroundTruth_;
using PersonView = mvskel_msgs_msg_dds__PersonView_;
using FrameTruth = mvskel_msgs_msg_dds__FrameTruth_;
using NodeStatus = mvskel_msgs_msg_dds__NodeStatus_;
}  // namespace msg

#define MVSKEL_NETWORK_TYPE(T, c_name)                                                 \
  template <>                                                                        \
  struct TypeSupport<T> {                                                            \
    static const dds_topic_descriptor_t* descriptor() { return &c_name##_desc; }     \
  }

MVSKEL_NETWORK_TYPE(msg::TFMessage, tf2_msgs_msg_dds__TFMessage_);
MVSKEL_NETWORK_TYPE(msg::Image, sensor_msgs_msg_dds__Image_);
MVSKEL_NETWORK_TYPE(msg::CameraInfo, sensor_msgs_msg_dds__CameraInfo_);
MVSKEL_NETWORK_TYPE(msg::Clock, rosgraph_msgs_msg_dds__Clock_);
MVSKEL_NETWORK_TYPE(msg::MarkerArray, visualization_msgs_msg_dds__MarkerArray_);
MVSKEL_NETWORK_TYPE(msg::SkeletonArray, mvskel_msgs_msg_dds__SkeletonArray_);
MVSKEL_NETWORK_TYPE(msg::CaptureInfo, mvskel_msgs_msg_dds__CaptureInfo_);
MVSKEL_NETWORK_TYPE(msg::SkeletonTrackArray, mvskel_msgs_msg_dds__SkeletonTrackArray_);
MVSKEL_NETWORK_TYPE(msg::GroundTruth, mvskel_msgs_msg_dds__GroundTruth_);
MVSKEL_NETWORK_TYPE(msg::FrameTruth, mvskel_msgs_msg_dds__FrameTruth_);
MVSKEL_NETWORK_TYPE(msg::NodeStatus, mvskel_msgs_msg_dds__NodeStatus_);

#undef MVSKEL_NETWORK_TYPE

}  // namespace mvskel::network
