#pragma once
// Screening the stamps of a detections file before `mvskel fuse` hands them to the fusion node.
//
// The node applies detections in stamp order once the newest stamp it has seen is late_window_s
// past them, and drops as late whatever arrives older than that (tracker/fusion/fusion.hpp). So a
// single detection stamped far ahead of the stream (a camera's clock jumping, a corrupt line)
// would make the node drop the detections of every camera that follow it. The screen holds the
// last `window` detections of the file and judges the oldest against the ones after it: when its
// stamp is more than `tolerance_s` ahead of their median, at least half of them would be dropped
// because of it, so it is quarantined instead (counted per camera and reported with its
// file:line) and never reaches the node. A whole stream that jumps ahead (a pause in a recording)
// passes: the lines after the jump are where it is. A stamp far behind the stream costs only its
// own detection, which the node drops as late and counts.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <string>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::cli {

// Quarantined detections of one camera.
struct Quarantined {
  std::uint64_t count = 0;
  core::SourceMark first;          // where the first one was
  double first_stamp_s = 0.0;      // its stamp ...
  double stream_stamp_s = 0.0;     // ... and the median of the detections after it
};

class StampScreen {
 public:
  // `accept` receives the detections that pass, in file order. window >= 2, tolerance_s >= 0.
  StampScreen(std::size_t window, double tolerance_s, std::function<void(const core::Detection&)> accept);

  void push(core::Detection&& detection, const core::SourceMark& where);
  // Judges what is still held (the end of the file).
  void flush();

  // Per camera index, only cameras with a quarantined detection.
  const std::map<int, Quarantined>& quarantined() const { return quarantined_; }
  std::uint64_t quarantined_total() const;

 private:
  struct Held {
    core::Detection detection;
    core::SourceMark where;
  };
  void judge_oldest();

  std::size_t window_;
  double tolerance_s_;
  std::function<void(const core::Detection&)> accept_;
  std::deque<Held> held_;
  std::vector<double> later_;  // scratch: the stamps after the oldest
  std::map<int, Quarantined> quarantined_;
};

}  // namespace mvskel::cli
