#include "fusion/detection_buffer.hpp"

#include <algorithm>

namespace mvskel::tracker::fusion {
namespace {

// Release order: capture stamp, then camera, then frame; equal keys keep arrival order.
bool before(const core::Detection& a, const core::Detection& b) {
  if (a.stamp_s != b.stamp_s) return a.stamp_s < b.stamp_s;
  if (a.camera_index != b.camera_index) return a.camera_index < b.camera_index;
  return a.frame_index < b.frame_index;
}

// A window's worth of detections (window x rate x cameras) and of people per detection, reserved
// up front so memory stays flat from the start.
constexpr std::size_t kReservedDetections = 64;
constexpr std::size_t kReservedSkeletons = 16;

}  // namespace

DetectionBuffer::DetectionBuffer(double late_window_s) : late_window_s_(late_window_s) {
  queue_.reserve(kReservedDetections);
  free_.reserve(kReservedDetections);
  pool_.reserve(kReservedDetections);
}

bool DetectionBuffer::push(const core::Detection& d) {
  if (d.stamp_s < watermark()) return false;
  int slot;
  if (free_.empty()) {
    slot = static_cast<int>(pool_.size());
    pool_.emplace_back();
    pool_.back().skeletons.reserve(kReservedSkeletons);
    pool_.back() = d;
  } else {
    slot = free_.back();
    free_.pop_back();
    pool_[static_cast<std::size_t>(slot)] = d;  // copy-assignment reuses the skeleton vector
  }
  const auto pos = std::upper_bound(queue_.begin(), queue_.end(), slot,
                                    [&](int a, int b) { return before(pool_[a], pool_[b]); });
  queue_.insert(pos, slot);
  horizon_s_ = std::max(horizon_s_, d.stamp_s);
  return true;
}

double DetectionBuffer::oldest_s() const {
  return queue_.empty() ? std::numeric_limits<double>::infinity() : pool_[static_cast<std::size_t>(queue_.front())].stamp_s;
}

std::size_t DetectionBuffer::reserved_bytes() const {
  std::size_t b = pool_.capacity() * sizeof(core::Detection);
  for (const core::Detection& d : pool_)
    b += d.skeletons.capacity() * sizeof(core::DetectedSkeleton) + d.camera_name.capacity();
  b += (free_.capacity() + queue_.capacity()) * sizeof(int);
  return b;
}

}  // namespace mvskel::tracker::fusion
