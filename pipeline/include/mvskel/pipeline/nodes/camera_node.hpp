#pragma once
// One camera's single-view detector as a network node (`mvskel camera-node --camera NAME`): it
// takes that camera's colour and registered-depth images, runs the detector of the scene's
// `detector:` section (a CNN, or the simulated backend, which then also takes the camera's frame
// truth), and publishes the skeletons on rt/mvskel/<camera>/skeletons, stamped with the colour
// capture time, never the processing time.
//
// A capture is the images with the same colour stamp, plus its capture info (exact stamps, frame
// index) when a simulator or player publishes one; from a real driver, frames are counted. In
// lockstep every capture is processed in order; paced, a detector slower than the camera skips
// captures that have waited more than a frame period while a newer one is complete, and counts
// them as dropped.
#include <string>

#include "mvskel/network/dds.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::pipeline::nodes {

// Faults of this camera's PC and link, injected to test the network (docs/network.md, "Faults").
// Times are scene seconds; paced, they take scene/speed wall seconds. The link faults and a slow
// detector need a paced run: in lockstep the simulator would wait for a skeleton that never comes.
struct CameraFaults {
  double clock_offset_s = 0.0;    // added to every capture stamp: a clock that is off
  double clock_jump_s = 0.0;      // added to the stamps of captures from clock_jump_at_s on
  double clock_jump_at_s = 0.0;
  double drop_probability = 0.0;  // skeleton messages lost on the way
  double extra_latency_s = 0.0;   // every skeleton message delayed by this
  double latency_jitter_s = 0.0;  // plus uniform [0, jitter): messages reorder when it exceeds a frame period
  double processing_s = 0.0;      // the detector takes at least this long per capture (a slower PC)

  bool any_link_fault() const { return drop_probability > 0.0 || extra_latency_s > 0.0 || latency_jitter_s > 0.0; }
  // The stamp this camera's clock gives a capture at `true_stamp_s`.
  double clock_stamp_s(double true_stamp_s) const {
    return true_stamp_s + clock_offset_s + (true_stamp_s >= clock_jump_at_s ? clock_jump_s : 0.0);
  }
};

struct CameraNodeOptions {
  network::DomainSettings domain;
  std::string camera;            // the rig camera this node serves (required)
  std::string backend;           // overrides the scene's detector backend ("simulated", "movenet"...)
  bool lockstep = false;
  // Paced: a capture that waited longer than this (wall seconds since it was published) while a
  // newer one is complete is dropped; the default is one Kinect frame period.
  double max_queue_s = 1.0 / 30.0;
  int expect_readers = 1;        // Ready once the skeletons' writer has this many readers
  // Play instead of subscribing: a rendered folder (mvskel render), or an MCAP recording (a path
  // ending in .mcap: mvskel record, launch --record) of this camera's images.
  std::string source;
  // Scene seconds per wall second: the pace of --source (0: as fast as it can; a recording is
  // played at its log times over speed), and of a paced
  // simulator, to time the faults.
  double speed = 1.0;
  std::string name;              // default "camera-<camera>"
  CameraFaults faults;
};

struct CameraNodeSummary {
  std::uint64_t captures = 0, detections = 0, dropped = 0, rejected = 0;
  std::uint64_t link_lost = 0;  // skeleton messages the injected link fault lost
  double detect_ms_mean = 0.0;
};

// Runs until its input ends (the sim node's Done, or the end of --source) or a stop is requested.
// InputError for an unknown camera, a bad backend, malformed settings, or faults that need a
// paced run given with lockstep or a probability outside [0, 1].
CameraNodeSummary run_camera_node(const sim::scene::Scene& scene, const CameraNodeOptions& options);

}  // namespace mvskel::pipeline::nodes
