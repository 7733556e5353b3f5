#pragma once
// What every node of the camera network shares (docs/network.md): how it joins the DDS domain,
// its state and counters on rt/mvskel/status, and how it is asked to stop. A node is one process:
// `mvskel sim-node`, `camera-node`, `fusion-node`, or the monitor inside `mvskel launch`.
//
// States: a node is Starting until its inputs and outputs are matched with the nodes it needs,
// then Ready; Running once data flows; Done when its input has ended and its output is flushed;
// Failed with the error in `detail`. Statuses go out at every change and once a second, so a
// node that stops reporting for a few seconds is gone.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mvskel/core/rig.hpp"
#include "mvskel/network/dds.hpp"
#include "mvskel/network/messages.hpp"

namespace mvskel::pipeline::nodes {

enum class NodeState : std::uint8_t { Starting = 0, Ready = 1, Running = 2, Done = 3, Failed = 4 };
const char* state_name(NodeState s);

// What a node has done so far.
struct NodeCounters {
  std::uint64_t received = 0;   // input messages taken
  std::uint64_t processed = 0;  // of which handled
  std::uint64_t published = 0;  // output messages written
  std::uint64_t dropped = 0;    // inputs skipped (too late, superseded, lost)
  std::uint64_t rejected = 0;   // inputs refused as malformed
  int last_camera_index = -1;   // the last input handled: the lockstep acknowledgement
  std::uint64_t last_frame_index = 0;
  double lag_s = 0.0;           // how far behind its schedule (sim-node: scene seconds)
};

// A status as plain data (an incoming NodeStatus, copied).
struct NodeStatus {
  std::string node, role, camera, rig, detail;
  NodeState state = NodeState::Starting;
  NodeCounters counters;
  double cpu_s = 0.0, rss_mb = 0.0;
  double received_wall_s = 0.0;  // when this process took it
};
NodeStatus status_of(const network::msg::NodeStatus& m);

// The camera names of a rig, comma-separated: what NodeStatus::rig carries, so that nodes started
// with different rigs can tell.
std::string rig_names(const core::CameraRig& rig);

// Publishes one node's status on rt/mvskel/status.
class StatusPublisher {
 public:
  StatusPublisher(const network::Participant& participant, std::string node, std::string role, std::string camera,
                  std::string rig);

  // Now, whatever the time since the last.
  void publish(NodeState state, const NodeCounters& counters, const std::string& detail = "");
  // When the state changed or a second has passed since the last publish.
  void tick(NodeState state, const NodeCounters& counters, const std::string& detail = "");
  // Whether tick() would publish now (to build a costly detail only then).
  bool due(NodeState state) const;
  // Waits (bounded) until every matched reader has acknowledged what was published.
  void flush(std::chrono::milliseconds limit);

 private:
  network::Writer<network::msg::NodeStatus> writer_;
  std::string node_, role_, camera_, rig_, detail_;
  NodeState last_state_ = NodeState::Starting;
  std::chrono::steady_clock::time_point last_{};
  bool published_once_ = false;
};

// Stop requests: SIGINT and SIGTERM set the flag (install once per process, before the loop).
void install_stop_handlers();
bool stop_requested();

// This process's CPU time (user + system) and resident memory.
double process_cpu_s();
double process_rss_mb();

}  // namespace mvskel::pipeline::nodes
