#pragma once
// The faults `mvskel launch --fault SPEC` injects into a run of the camera network, to test what
// survives them (docs/network.md, "Faults"). A SPEC is one of
//   clock:CAM=OFFSET_S        camera CAM's clock is off by OFFSET_S (+: ahead)
//   clock:CAM=JUMP_S@T_S      its clock jumps by JUMP_S at scene time T_S
//   loss:CAM=P                its skeleton messages are lost with probability P
//   delay:CAM=S               ... delayed by S
//   jitter:CAM=S              ... delayed by a further uniform [0, S) (reorders above a frame period)
//   slow:CAM=S                its detector takes S per capture (a slower PC)
//   kill:NODE@T_S[+R_S]       NODE (fusion, or camera-CAM) is killed (SIGKILL) at scene time T_S and
//                             started again R_S wall seconds later (default 0.5)
// Times are scene seconds unless said otherwise. The camera faults become camera-node options
// (CameraFaults); the kills are the supervisor's.
#include <map>
#include <string>
#include <vector>

#include "mvskel/pipeline/nodes/camera_node.hpp"

namespace mvskel::pipeline::nodes {

struct NodeKill {
  std::string node;              // "fusion" or "camera-<CAM>"
  double at_s = 0.0;             // scene time
  double restart_after_s = 0.5;  // wall seconds
};

struct FaultPlan {
  std::map<std::string, CameraFaults> cameras;  // by camera name
  std::vector<NodeKill> kills;

  bool empty() const { return cameras.empty() && kills.empty(); }
  // Faults that only make sense in a paced run (kills, link faults, a slow detector).
  bool needs_pacing() const;
};

// Adds one SPEC (above) to `plan`. InputError naming the SPEC when it does not parse or a value
// is out of range (a probability outside [0, 1], a negative delay or time).
void add_fault(FaultPlan& plan, const std::string& spec);

// The camera-node options that inject `faults`.
std::vector<std::string> camera_node_args(const CameraFaults& faults);

}  // namespace mvskel::pipeline::nodes
