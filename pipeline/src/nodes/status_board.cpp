#include "mvskel/pipeline/nodes/status_board.hpp"

#include "mvskel/network/topics.hpp"

namespace mvskel::pipeline::nodes {

StatusBoard::StatusBoard(const network::Participant& participant)
    : reader_(participant, network::topics::kStatus, network::topics::status_qos()), waitset_(participant) {
  waitset_.attach(reader_);
}

void StatusBoard::poll(std::chrono::milliseconds wait) {
  if (wait.count() > 0) waitset_.wait(wait);
  reader_.take([&](const network::msg::NodeStatus& m) {
    NodeStatus s = status_of(m);
    if (s.counters.last_camera_index >= 0)
      acks_.insert({s.role, s.counters.last_camera_index, s.counters.last_frame_index});
    latest_[s.node] = std::move(s);
  });
}

bool StatusBoard::matches(const NodeStatus& s, const std::string& who) const {
  const auto colon = who.find(':');
  if (colon == std::string::npos) return s.role == who;
  return s.role == who.substr(0, colon) && s.camera == who.substr(colon + 1);
}

bool StatusBoard::ready(const std::string& who) const {
  for (const auto& [name, s] : latest_)
    if (matches(s, who) && (s.state == NodeState::Ready || s.state == NodeState::Running)) return true;
  return false;
}

bool StatusBoard::done(const std::string& who) const {
  for (const auto& [name, s] : latest_)
    if (matches(s, who) && s.state == NodeState::Done) return true;
  return false;
}

std::optional<NodeStatus> StatusBoard::failed() const {
  for (const auto& [name, s] : latest_)
    if (s.state == NodeState::Failed) return s;
  return std::nullopt;
}

bool StatusBoard::acknowledged(const std::string& role, int camera_index, std::uint64_t frame_index) const {
  return acks_.count({role, camera_index, frame_index}) > 0;
}

}  // namespace mvskel::pipeline::nodes
