#pragma once
// The fusion node's defence against a camera whose clock is wrong. The fusion orders detections
// by their capture stamps and refuses those older than the late window (fusion.hpp), so one
// camera whose clock runs ahead by 5 s would push the window 5 s into the future and make every
// other camera's detections "late". The guard compares each detection's stamp with the fusion
// node's own clock at arrival (the simulated clock, rt/clock, when a simulator runs; the wall
// clock otherwise):
//
//   e = arrival - stamp     the camera's latency minus its clock error.
//
// A detection cannot arrive before it was captured, so e < -tolerance_s means the camera's clock
// is ahead. Such a detection is re-stamped onto the fusion node's clock with the camera's offset
// estimate, the smallest e over the last window_s of its arrivals (the least delayed one, as
// NTP's clock filter takes the minimum-delay sample), less the typical latency of the cameras
// whose clocks agree (the median of their offsets), so it keeps its own capture timing and
// arrives as late as the others' do. A camera ahead by less than the tolerance is left alone: it
// moves the window forward by less than the tolerance, which the default (half the late window)
// leaves to the other cameras' latency.
//
// A camera whose clock is behind cannot be told from one whose detections are slow (both have a
// large e), so its stamps are kept: its detections are refused as late by the fusion when they
// are older than the window, and counted, and they can never make the other cameras' late. Its
// offset is reported, so an operator sees which PC to fix (chrony, linuxptp: docs/network.md).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace mvskel::pipeline::nodes {

struct ClockGuardSettings {
  double tolerance_s = 0.075;  // how far ahead a camera may be before it is corrected (the fusion
                               // node's default: half the late window)
  double window_s = 2.0;       // the span of arrivals an offset is estimated from
};

// One camera's clock as the guard sees it.
struct CameraClockState {
  bool seen = false;
  double offset_s = 0.0;           // min over the window of (arrival - stamp): latency - clock error
  std::uint64_t corrected = 0;     // detections re-stamped
  double last_correction_s = 0.0;  // what the last re-stamped detection's stamp moved by (<= 0)
  double max_correction_s = 0.0;   // the largest move so far (most negative)
};

class ClockGuard {
 public:
  // Throws std::invalid_argument when tolerance_s < 0 or window_s <= 0.
  ClockGuard(std::size_t cameras, const ClockGuardSettings& settings);

  // The stamp to fuse a detection of `camera` (an index below the count given) stamped `stamp_s`
  // that arrived at `arrival_s` on the fusion node's clock: stamp_s itself unless the camera's
  // clock is ahead by more than the tolerance (see above). Arrivals must not go back in time by
  // more than the window; stamps may be anything finite.
  double stamp_to_fuse(std::size_t camera, double stamp_s, double arrival_s);

  const CameraClockState& camera(std::size_t camera) const { return state_.at(camera); }
  std::size_t cameras() const { return state_.size(); }
  // The lower median offset of the cameras whose clocks are not ahead, clamped at 0: how late a
  // detection of a camera with a good clock typically arrives. The lower one, so that a minority
  // of cameras behind (or on slow links) does not move it: of two cameras, the earlier.
  double typical_latency_s() const;
  // Whether the reference clock and the cameras' stamps are on one time base: a camera whose
  // clock is not ahead has been seen, and the typical latency is at most within_s. The fusion
  // node releases detections by its clock only then, since a clock on another base (the wall
  // clock while scene-time stamps are replayed, or before the first rt/clock) is far past every
  // stamp and would release everything at once and refuse the rest as late.
  bool agrees_within(double within_s) const;

 private:
  std::vector<double> offsets_not_ahead() const;

  ClockGuardSettings settings_;
  std::vector<CameraClockState> state_;
  // Per camera, (arrival, e) of the window's arrivals with e increasing: the front is the minimum
  // (a monotonic queue: each arrival enters and leaves once).
  std::vector<std::deque<std::pair<double, double>>> minima_;
};

}  // namespace mvskel::pipeline::nodes
