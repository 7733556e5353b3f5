#pragma once
// Every node's latest status as one node sees it (rt/mvskel/status): who is ready, who failed or
// finished, and which inputs the fusion node has acknowledged (lockstep).
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <string>
#include <utility>

#include "mvskel/network/dds.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/pipeline/nodes/node.hpp"

namespace mvskel::pipeline::nodes {

class StatusBoard {
 public:
  explicit StatusBoard(const network::Participant& participant);

  // Takes the statuses that arrived, waiting up to `wait` for the first.
  void poll(std::chrono::milliseconds wait);

  // A node of `who` is Ready or Running: who is a role ("fusion", "monitor") or role:camera
  // ("camera:C0").
  bool ready(const std::string& who) const;
  // A node of `who` has said Done.
  bool done(const std::string& who) const;
  // Some node has said Failed (the first such).
  std::optional<NodeStatus> failed() const;
  // A node of `role` has reported (camera_index, frame_index) as the last input it handled.
  bool acknowledged(const std::string& role, int camera_index, std::uint64_t frame_index) const;

  const std::map<std::string, NodeStatus>& latest() const { return latest_; }

 private:
  bool matches(const NodeStatus& s, const std::string& who) const;

  network::Reader<network::msg::NodeStatus> reader_;
  network::WaitSet waitset_;
  std::map<std::string, NodeStatus> latest_;  // by node name
  std::set<std::tuple<std::string, int, std::uint64_t>> acks_;  // (role, camera, frame)
};

}  // namespace mvskel::pipeline::nodes
