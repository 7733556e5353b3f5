#pragma once
// Between core's types and the network's messages (messages.hpp), both ways, exactly: a
// detection, a track set or a frame's truth read back from its message equals the one written,
// bit for bit, so a run over the network gives the tracks of the in-process run.
//
// Outgoing messages are built by small builders that own the buffers the C message points into
// and reuse them from one message to the next (no allocation in steady state); a message is valid
// until its builder's next build() and is meant to be written at once. Images are not copied:
// the message points at the cv::Mat's pixels, which must stay alive and unchanged until written.
//
// Incoming messages become core types (copies). A message that no sensor and no mvskel node can
// produce (a non-finite stamp or coordinate, an image whose size does not match its data, joints
// out of range) is an InputError naming the topic's field, so a node can count and drop it.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/core/track.hpp"
#include "mvskel/network/messages.hpp"

namespace mvskel::network {

// ROS time (whole nanoseconds) of a stamp in seconds, rounded to the nearest nanosecond, and back.
msg::Time ros_time(double stamp_s);
double seconds(const msg::Time& t);

// Seconds since the epoch on this machine's clock (what the *_wall_s fields hold).
double wall_clock_s();

// ---- outgoing -------------------------------------------------------------------------------

// A camera image: bgr8 (CV_8UC3), 32FC1, 16UC1 or mono8 (CV_8UC1).
class ImageOut {
 public:
  const msg::Image& build(const cv::Mat& image, double stamp_s, const std::string& frame_id);

 private:
  msg::Image m_{};
  std::string frame_id_, encoding_;
};

// The intrinsics of the camera an image was taken with (plumb_bob: k1, k2, p1, p2, k3).
class CameraInfoOut {
 public:
  const msg::CameraInfo& build(const core::PinholeCamera& camera, double stamp_s, const std::string& frame_id);

 private:
  msg::CameraInfo m_{};
  std::string frame_id_;
  double d_[5] = {0, 0, 0, 0, 0};
};

struct CaptureMeta {
  std::string camera_name;
  int camera_index = -1;
  std::uint64_t frame_index = 0;
  double stamp_s = 0.0;         // depth capture
  double colour_stamp_s = 0.0;  // colour capture
  std::uint64_t capture_sequence = 0;
  double published_wall_s = 0.0;
};

class CaptureInfoOut {
 public:
  const msg::CaptureInfo& build(const CaptureMeta& meta);

 private:
  msg::CaptureInfo m_{};
  std::string name_, frame_id_;
};

// A camera's detection. `covariance`, when given, is each valid joint's measurement covariance in
// the camera frame (m^2) from its lifted point; otherwise the field is zero.
using JointCovariance = std::function<Eigen::Matrix3d(const Eigen::Vector3d& p_camera_m)>;

class SkeletonArrayOut {
 public:
  const msg::SkeletonArray& build(const core::Detection& detection, double capture_wall_s,
                                  const JointCovariance& covariance = {});

 private:
  msg::SkeletonArray m_{};
  std::vector<msg::Skeleton> skeletons_;
  std::string name_, frame_id_;
};

// The tracks at one instant; frame.camera_index -1 for an output on the fusion node's timer.
class SkeletonTrackArrayOut {
 public:
  const msg::SkeletonTrackArray& build(const core::io::TrackFrame& frame, double capture_wall_s);

 private:
  msg::SkeletonTrackArray m_{};
  std::vector<msg::SkeletonTrack> tracks_;
  std::vector<std::vector<msg::Baseline>> baselines_;
};

// The tracks for viewers: per track the joints as spheres, the 15-joint skeleton's bones as
// lines and the id as text, coloured per id, in the world frame; a DELETEALL first, so that
// tracks that ended disappear.
class MarkerArrayOut {
 public:
  const msg::MarkerArray& build(const std::vector<core::TrackEstimate>& tracks, double stamp_s);

 private:
  msg::MarkerArray m_{};
  std::vector<msg::Marker> markers_;
  std::vector<std::vector<msg::Point>> points_;
  std::vector<std::string> texts_;
  std::string ns_ = "tracks", frame_id_ = "world";
};

class GroundTruthOut {
 public:
  const msg::GroundTruth& build(const CaptureMeta& capture, const std::vector<core::PersonPose>& people);

 private:
  msg::GroundTruth m_{};
  std::vector<msg::PersonPose> people_;
  std::string name_, frame_id_ = "world";
};

class FrameTruthOut {
 public:
  const msg::FrameTruth& build(const core::FrameTruth& truth, const std::string& frame_id);

 private:
  msg::FrameTruth m_{};
  std::vector<msg::PersonView> people_;
  std::string frame_id_;
  ImageOut instance_, part_;
};

// The cameras' colour optical frames in the world (T_world_colour), for tf_static.
class TfStaticOut {
 public:
  const msg::TFMessage& build(const core::CameraRig& rig, double stamp_s);

 private:
  msg::TFMessage m_{};
  std::vector<msg::TransformStamped> transforms_;
  std::vector<std::string> child_frames_;
  std::string world_ = "world";
};

// ---- incoming -------------------------------------------------------------------------------

// The pixels of an image message as a cv::Mat of its encoding (bgr8 and rgb8 -> CV_8UC3 BGR,
// 32FC1, 16UC1, mono8), copied. InputError naming `topic` for an unknown encoding or a size that
// does not match the data.
cv::Mat image_of(const msg::Image& image, const std::string& topic);

// InputError naming `topic` for a non-finite stamp, coordinate or confidence.
core::Detection detection_of(const msg::SkeletonArray& m, const std::string& topic);
core::io::TrackFrame track_frame_of(const msg::SkeletonTrackArray& m, const std::string& topic);
CaptureMeta capture_of(const msg::CaptureInfo& m);
std::vector<core::PersonPose> people_of(const msg::GroundTruth& m);
core::FrameTruth frame_truth_of(const msg::FrameTruth& m, const std::string& topic);
core::PinholeCamera camera_of(const msg::CameraInfo& m);

}  // namespace mvskel::network
