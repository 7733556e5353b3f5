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

struct CameraNodeOptions {
  network::DomainSettings domain;
  std::string camera;            // the rig camera this node serves (required)
  std::string backend;           // overrides the scene's detector backend ("simulated", "movenet"...)
  bool lockstep = false;
  // Paced: a capture that waited longer than this (wall seconds since it was published) while a
  // newer one is complete is dropped; the default is one Kinect frame period.
  double max_queue_s = 1.0 / 30.0;
  int expect_readers = 1;        // Ready once the skeletons' writer has this many readers
  std::string source;            // a rendered folder (mvskel render) to play instead of subscribing
  double speed = 1.0;            // --source: scene seconds per wall second; 0: as fast as it can
  std::string name;              // default "camera-<camera>"
};

struct CameraNodeSummary {
  std::uint64_t captures = 0, detections = 0, dropped = 0, rejected = 0;
  double detect_ms_mean = 0.0;
};

// Runs until its input ends (the sim node's Done, or the end of --source) or a stop is requested.
// InputError for an unknown camera, a bad backend or malformed settings.
CameraNodeSummary run_camera_node(const sim::scene::Scene& scene, const CameraNodeOptions& options);

}  // namespace mvskel::pipeline::nodes
