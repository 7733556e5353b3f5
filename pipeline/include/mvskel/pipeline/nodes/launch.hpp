#pragma once
// A whole camera network on this machine (`mvskel launch`): the sim node, one camera node per
// camera and the fusion node as child processes of the mvskel program, supervised (a child that
// dies is reported with its exit status and the run stops; SIGINT/SIGTERM stop them all), with
// the monitor (monitor.hpp) scoring the run in this process.
#include <filesystem>
#include <string>
#include <vector>

#include "mvskel/network/dds.hpp"
#include "mvskel/pipeline/bench.hpp"
#include "mvskel/pipeline/nodes/faults.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::pipeline::nodes {

struct LaunchOptions {
  BenchOptions bench;                 // duration, camera subset, backend, MOT gate
  network::DomainSettings domain{0, true};
  bool lockstep = false;              // deterministic: the network gives bench's tracks
  double speed = 1.0;                 // paced: scene seconds per wall second
  double fusion_rate_hz = 0.0;        // timed track outputs besides the per-detection ones
  std::filesystem::path log_dir;      // each node's stdout and stderr: <log_dir>/<node>.log
  double start_timeout_s = 60.0;      // for every node to come up
  double ack_timeout_s = 120.0;       // lockstep: for one capture to go through (a CNN's first frame)
  FaultPlan faults;                   // injected into the run (faults.hpp)
  // The sim node publishes every camera's skeletons from the truth (sim_node.hpp); no camera
  // nodes, no rendering: for runs with many cameras.
  bool detections_only = false;
  // Record every topic of the run into this MCAP file (network/record_replay.hpp), written
  // atomically once the nodes have exited; empty: no recording.
  std::filesystem::path record_path;
};

// Runs the network on `scene` (loaded from `scene_file`, which the children load too) with the
// nodes started from `program` (the mvskel executable). Returns the run's figures in the bench's
// form, the network's in info["network"]. A node that a kill fault kills is started again with
// the same options (its log continues in <node>.restart<N>.log). InputError when a node fails or
// does not come up (its log named), or when the faults name a camera the run does not use or
// need a paced run in lockstep; std::runtime_error when a child cannot be started.
BenchResult run_launch(const sim::scene::Scene& scene, const std::filesystem::path& scene_file,
                       const LaunchOptions& options, const std::filesystem::path& program);

}  // namespace mvskel::pipeline::nodes
