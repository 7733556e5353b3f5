// Stamp screening of `mvskel fuse` (stamp_screen.hpp).
#include "stamp_screen.hpp"

#include <algorithm>
#include <stdexcept>

namespace mvskel::cli {

StampScreen::StampScreen(std::size_t window, double tolerance_s, std::function<void(const core::Detection&)> accept)
    : window_(window), tolerance_s_(tolerance_s), accept_(std::move(accept)) {
  if (window_ < 2 || !(tolerance_s_ >= 0.0)) throw std::invalid_argument("StampScreen: window >= 2, tolerance_s >= 0");
}

void StampScreen::push(core::Detection&& detection, const core::SourceMark& where) {
  held_.push_back({std::move(detection), where});
  if (held_.size() >= window_) judge_oldest();
}

void StampScreen::flush() {
  while (!held_.empty()) judge_oldest();
}

void StampScreen::judge_oldest() {
  const Held& oldest = held_.front();
  later_.clear();
  for (std::size_t i = 1; i < held_.size(); ++i) later_.push_back(held_[i].detection.stamp_s);
  bool quarantine = false;
  double median_s = oldest.detection.stamp_s;
  if (!later_.empty()) {
    // The lower median: with an even count, the earlier of the two middle stamps, so that a
    // detection needs a majority of what follows behind it to be quarantined.
    const auto mid = later_.begin() + static_cast<std::ptrdiff_t>((later_.size() - 1) / 2);
    std::nth_element(later_.begin(), mid, later_.end());
    median_s = *mid;
    quarantine = oldest.detection.stamp_s > median_s + tolerance_s_;
  }
  if (quarantine) {
    Quarantined& q = quarantined_[oldest.detection.camera_index];
    if (q.count++ == 0) {
      q.first = oldest.where;
      q.first_stamp_s = oldest.detection.stamp_s;
      q.stream_stamp_s = median_s;
    }
  } else {
    accept_(oldest.detection);
  }
  held_.pop_front();
}

std::uint64_t StampScreen::quarantined_total() const {
  std::uint64_t n = 0;
  for (const auto& [camera, q] : quarantined_) n += q.count;
  return n;
}

}  // namespace mvskel::cli
