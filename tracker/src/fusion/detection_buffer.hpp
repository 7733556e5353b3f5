#pragma once
// The fusion's answer to asynchrony (fusion.hpp): detections are held in capture-stamp order
// (ties: camera index, then frame index, then arrival) and released once the horizon, the newest
// instant known to have passed (the newest stamp seen, or a later time the caller was told), is
// late_window_s past them, so any arrival order within the window gives exactly the result of the
// sorted order. A detection older than the window on arrival is refused.
//
// The held detections live in a pool that is reused: once it has grown to the window's worth of
// detections, pushing and draining allocate nothing.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "mvskel/core/detection.hpp"

namespace mvskel::tracker::fusion {

class DetectionBuffer {
 public:
  explicit DetectionBuffer(double late_window_s);

  // Takes a copy of `d`. Returns false, keeping nothing, when d's stamp is more than the window
  // before the horizon.
  bool push(const core::Detection& d);

  // Moves the horizon to now_s (on the stamps' clock) if that is later; an earlier now_s changes
  // nothing. The caller then drains up to watermark().
  void advance_to(double now_s) { horizon_s_ = std::max(horizon_s_, now_s); }

  // Calls apply(d) for every held detection with a stamp strictly before `until`, in order, then
  // forgets them. (One at exactly the watermark may still be joined by a later arrival with the
  // same stamp.)
  template <class Apply>
  void drain(double until, Apply&& apply);

  // The horizon minus the window: what push() and advance_to() have made final.
  double watermark() const { return horizon_s_ - late_window_s_; }
  // The oldest held stamp (+infinity when nothing is held).
  double oldest_s() const;
  std::size_t size() const { return queue_.size(); }
  std::size_t reserved_bytes() const;

 private:
  double late_window_s_;
  double horizon_s_ = -std::numeric_limits<double>::infinity();
  std::vector<core::Detection> pool_;  // held detections, reused
  std::vector<int> free_;              // pool slots not in use
  std::vector<int> queue_;             // pool slots in release order
};

template <class Apply>
void DetectionBuffer::drain(double until, Apply&& apply) {
  std::size_t n = 0;
  while (n < queue_.size() && pool_[static_cast<std::size_t>(queue_[n])].stamp_s < until) {
    apply(pool_[static_cast<std::size_t>(queue_[n])]);
    free_.push_back(queue_[n]);
    ++n;
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace mvskel::tracker::fusion
