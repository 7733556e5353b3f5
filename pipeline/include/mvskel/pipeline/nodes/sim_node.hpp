#pragma once
// The simulator as a set of live Kinects (`mvskel sim-node`): every capture of the scene is
// rendered and published on its camera's topics (colour, registered depth, their camera infos,
// the capture's exact stamps), with the exact people at its instant on rt/mvskel/ground_truth
// (for scoring only) and the scene time on rt/clock.
//
// Two ways to run. Paced (the default): capture stamps are played at `speed` x wall time from
// the start; when rendering falls behind, captures go out late, and the node says by how much
// (NodeCounters::lag_s, and the summary), never by changing a stamp. rt/clock is then a clock,
// published every kPacedClockPeriod_s of wall time (a node waiting for scene time, such as the
// fusion's late window, sees it pass within milliseconds), which never runs past the capture
// still to be published: when rendering falls behind, scene time waits for it, as a simulator's
// clock does. After the last capture it runs on until the fusion node is done (at most
// kClockAfterDone_s), so that the last captures are released by it like the others. Lockstep: after each capture
// the node waits until the fusion node has taken the detection of it (its status acknowledges the
// camera and frame), so the network sees the captures one at a time in the order `mvskel bench`
// does, and gives its tracks exactly.
//
// With detections_only, the node plays every camera's clock and detector at once and publishes
// skeletons, not images (for load tests of the fusion node: `--detections-only`).
#include <string>
#include <vector>

#include "mvskel/network/dds.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::pipeline::nodes {

// How often a paced sim node publishes rt/clock, in wall time.
inline constexpr double kPacedClockPeriod_s = 0.002;
// How long, at most, a paced sim node keeps rt/clock running after it is done, in wall time.
inline constexpr double kClockAfterDone_s = 5.0;

struct SimNodeOptions {
  network::DomainSettings domain;
  bool lockstep = false;
  double speed = 1.0;                 // scene seconds per wall second (paced)
  std::vector<std::string> cameras;   // a subset by name; empty: all
  double duration_s = 0.0;            // 0: the scene's
  // Publish each camera's FrameTruth with its label images (what the simulated 2D detector
  // reads). Heavy (1.5 MB per QHD capture): only when some camera node runs that backend.
  bool frame_truth = false;
  // Publish each camera's skeletons (rt/<camera>/skeletons) made straight from the exact truth
  // (truth_detections.hpp) instead of images: no renderer and no camera nodes, so a fusion node
  // can be driven by dozens of cameras on one machine. Lockstep then waits for the fusion node.
  bool detections_only = false;
  // The nodes to wait for before the first capture, as role or role:camera ("camera:C0",
  // "fusion", "monitor"). Lockstep needs at least each camera's node and the fusion node.
  std::vector<std::string> wait_for;
  double wait_s = 60.0;               // how long to wait for them (InputError naming the missing)
  double ack_timeout_s = 60.0;        // lockstep: how long a capture may wait for its acknowledgement
  std::string name = "sim";
};

// What the node did, for its caller and the terminal.
struct SimNodeSummary {
  std::size_t captures = 0;
  double wall_s = 0.0;
  double max_lag_s = 0.0;   // paced: the most a capture went out behind its stamp (scene seconds)
  double mean_lag_s = 0.0;
  double achieved_speed = 0.0;  // scene seconds simulated per wall second
};

// Runs until the scene ends or a stop is requested (SIGINT/SIGTERM). Throws InputError for a bad
// option or a node that never came; std::runtime_error when DDS fails.
SimNodeSummary run_sim_node(const sim::scene::Scene& scene, const SimNodeOptions& options);

}  // namespace mvskel::pipeline::nodes
