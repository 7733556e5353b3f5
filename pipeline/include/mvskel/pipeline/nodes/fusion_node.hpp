#pragma once
// The central fusion node (`mvskel fusion-node`): every rig camera's skeletons in, the paper's
// fusion (tracker::fusion::Fusion: the late window applied per arrival, association, per-joint
// UKF, life cycle) in between, tracks and markers out.
//
// A detection is applied once the late window has passed it. Paced or live, that is decided by
// the reference clock (the simulated rt/clock while a simulator publishes it, else the wall
// clock; Fusion::advance_to), so a detection waits the window and no longer; the clock is used
// only while it agrees with the cameras' stamps (ClockGuard::agrees_within), and until then, and
// always in lockstep, by the newest stamp seen, as `mvskel bench` does.
//
// Tracks are published right after each applied detection, at that detection's stamp (what `mvskel
// bench` scores), and with --rate-hz also on a timer, predicted to the current scene time (what a
// live user wants; camera_index -1 in the message). The rig's cameras go out on rt/tf_static.
//
// A message that names a camera outside the rig, or whose stamp or joints are not finite, is
// counted and dropped with one log line per camera, never fused. A node whose status names a
// different set of cameras is reported. A camera whose clock runs ahead of the fusion node's is
// re-stamped (clock_guard.hpp), so that it cannot make the other cameras' detections late. The
// status' detail has, per camera, what came, what was applied, refused as late, reordered and
// re-stamped, and the camera's apparent clock offset; and where a detection's latency goes on the
// wall clock (input: capture publish to arrival; hold: arrival to release; handling: the node's
// own time to publish its tracks).
#include <optional>
#include <string>

#include "mvskel/core/rig.hpp"
#include "mvskel/network/dds.hpp"
#include "mvskel/pipeline/nodes/clock_guard.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"

namespace mvskel::pipeline::nodes {

struct FusionNodeOptions {
  network::DomainSettings domain;
  bool lockstep = false;      // acknowledge every detection taken in a status (the sim node waits for it)
  double rate_hz = 0.0;       // timed track outputs per wall second; 0: after each detection only
  int expect_readers = 0;     // Ready once the tracks' writer has this many readers
  // Finish when the sim node says it is done and every camera node has (or after `idle_s` without
  // input once the sim is done); a network without a simulator runs until stopped.
  double idle_s = 2.0;
  std::string name = "fusion";
  // Cameras whose clocks run ahead (clock_guard.hpp): the tolerance defaults to half the late
  // window, which leaves the other cameras at least the other half for their latency.
  std::optional<double> clock_tolerance_s;
  double clock_window_s = ClockGuardSettings{}.window_s;
};

struct FusionNodeSummary {
  tracker::fusion::FusionStats stats;
  std::uint64_t rejected = 0, outputs = 0;
};

// Runs until the run ends or a stop is requested. std::runtime_error when DDS fails.
FusionNodeSummary run_fusion_node(const core::CameraRig& rig, const tracker::fusion::FusionSettings& settings,
                                  const FusionNodeOptions& options);

// The fusion's counters as JSON (the Done status' detail; the report's fusion figures).
std::string fusion_stats_json(const tracker::fusion::FusionStats& stats);

}  // namespace mvskel::pipeline::nodes
