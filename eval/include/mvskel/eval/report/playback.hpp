#pragma once
// The 3D playback of one run for report.html (docs/report.md): the room, the cameras, and, at a
// fixed period of scene time, the ground-truth people and each method's estimates as they were
// output. Plain data; the page draws it. Sampled, not every output instant, so that the page
// stays a few megabytes for a scene of tens of seconds.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "mvskel/core/rig.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"

namespace mvskel::eval::report {

// One playback instant. truth: the people at stamp_s (every joint valid). methods: "UKF",
// "MAF_30", ... and "raw <camera name>" (that camera's latest detection, lifted to the world).
struct PlaybackFrame {
  double stamp_s = 0.0;
  std::vector<metrics::EstimatedPerson> truth;
  std::map<std::string, std::vector<metrics::EstimatedPerson>> methods;
};

struct Playback {
  // The floor spans [-x/2, x/2] x [-y/2, y/2] at z = 0 (sim::scene::Room); zero: unknown, the page
  // draws a floor around the cameras.
  Eigen::Vector2d room_size_m = Eigen::Vector2d::Zero();
  double wall_height_m = 0.0;
  std::vector<core::RigCamera> cameras;  // drawn as frustums of their colour cameras
  std::vector<PlaybackFrame> frames;     // in time order
};

// The period at which the bench and the monitor sample playback frames: 15 Hz, half the Kinect v2's
// 30 Hz colour rate, smooth enough to follow walking people.
inline constexpr double kPlaybackPeriod_s = 1.0 / 15.0;

// The page's JSON: cameras as {name, T (3x4 row-major, m), fx, fy, cx, cy, w, h}, joints in
// integer millimetres (a flat [x, y, z, ...] per person, null where a joint is not valid) to keep
// the file small. Never fails.
nlohmann::json to_json(const Playback& playback);

}  // namespace mvskel::eval::report
