#pragma once
// A camera's skeleton link with injected faults (CameraFaults): each message is lost with
// probability drop_probability, or held for extra_latency_s plus uniform [0, latency_jitter_s)
// and released when due, in due order, so that a jitter above the frame period reorders them.
// The losses and delays are drawn from the scene seed and the camera index: the same run loses
// the same messages.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/pipeline/nodes/camera_node.hpp"

namespace mvskel::pipeline::nodes {

class LinkFaults {
 public:
  using Clock = std::chrono::steady_clock;

  // `speed`: scene seconds per wall second (the delays are scene seconds). Throws InputError when
  // drop_probability is outside [0, 1], a delay is negative, or speed is not > 0.
  LinkFaults(const CameraFaults& faults, double speed, std::uint64_t seed, int camera_index);

  // Takes one message to send at `now`: false when the link loses it.
  bool send(core::Detection detection, double capture_wall_s, Clock::time_point now);

  // Hands every message due by `now` to write(detection, capture_wall_s), earliest due first.
  template <class Write>
  void release(Clock::time_point now, Write&& write) {
    while (!queue_.empty() && queue_.begin()->first.first <= now) {
      auto node = queue_.extract(queue_.begin());
      write(node.mapped().first, node.mapped().second);
    }
  }

  // When the next held message is due; nullopt when none is held.
  std::optional<Clock::time_point> next_due() const;
  std::size_t held() const { return queue_.size(); }
  std::uint64_t lost() const { return lost_; }

 private:
  CameraFaults faults_;
  double speed_;
  core::Rng rng_;
  std::uint64_t lost_ = 0, sent_ = 0;
  // (due, send order) -> (message, capture wall time)
  std::map<std::pair<Clock::time_point, std::uint64_t>, std::pair<core::Detection, double>> queue_;
};

}  // namespace mvskel::pipeline::nodes
