#include "link_faults.hpp"

#include <string>

#include "mvskel/core/error.hpp"

namespace mvskel::pipeline::nodes {
namespace {

// The sub-stream tag of the link's draws ("link" in ASCII), apart from the simulator's streams.
constexpr std::uint64_t kLinkStream = 0x6c696e6bULL;

}  // namespace

LinkFaults::LinkFaults(const CameraFaults& f, double speed, std::uint64_t seed, int camera_index)
    : faults_(f), speed_(speed), rng_(core::Rng::stream(seed, kLinkStream, static_cast<std::uint64_t>(camera_index))) {
  if (!(f.drop_probability >= 0.0 && f.drop_probability <= 1.0))
    throw core::InputError("link fault: drop probability must be in [0, 1], got " + std::to_string(f.drop_probability));
  if (!(f.extra_latency_s >= 0.0) || !(f.latency_jitter_s >= 0.0))
    throw core::InputError("link fault: latency and jitter must be >= 0 s, got " + std::to_string(f.extra_latency_s) +
                           " and " + std::to_string(f.latency_jitter_s));
  if (!(speed > 0.0)) throw core::InputError("link fault: speed must be > 0, got " + std::to_string(speed));
}

bool LinkFaults::send(core::Detection d, double capture_wall_s, Clock::time_point now) {
  // Both draws are made for every message, so a message's delay does not depend on earlier losses.
  const bool lose = rng_.bernoulli(faults_.drop_probability);
  const double delay_s = faults_.extra_latency_s + faults_.latency_jitter_s * rng_.uniform();
  if (lose) {
    ++lost_;
    return false;
  }
  const auto due = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s / speed_));
  queue_.emplace(std::make_pair(due, sent_++), std::make_pair(std::move(d), capture_wall_s));
  return true;
}

std::optional<LinkFaults::Clock::time_point> LinkFaults::next_due() const {
  if (queue_.empty()) return std::nullopt;
  return queue_.begin()->first.first;
}

}  // namespace mvskel::pipeline::nodes
