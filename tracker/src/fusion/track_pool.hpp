#pragma once
// The track set of the fusion and its life cycle: a fixed pool of max_tracks slots allocated once
// (so the node's memory is flat however long it runs), ids handed out in creation order, and the
// removal of tracks unseen past their timeout (validated and unvalidated tracks have their own).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fusion/track_state.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

class TrackPool {
 public:
  explicit TrackPool(const FusionSettings& settings);

  // Slot indices of the live tracks, in creation order (= id order).
  const std::vector<int>& alive() const { return alive_; }
  TrackState& at(int slot) { return slots_[static_cast<std::size_t>(slot)]; }
  const TrackState& at(int slot) const { return slots_[static_cast<std::size_t>(slot)]; }

  // How long a track may stay unseen: life_cycle.timeout_validated_s or timeout_unvalidated_s.
  double timeout_s(const TrackState& track) const;
  // The track still exists at t: created by then and not timed out.
  bool alive_at(const TrackState& track, double t) const;

  // Removes the tracks whose last observation is more than their timeout before t, appending
  // their ids to `removed`.
  void remove_timed_out(double t, std::vector<std::uint64_t>& removed);

  // A free slot made a new, empty track created at t (next id, filters reset, every joint seen at
  // t) and added to alive(); null when all max_tracks slots are in use.
  TrackState* start(double t);

  std::size_t reserved_bytes() const;

 private:
  const LifeCycleSettings life_cycle_;
  std::uint64_t next_id_ = 1;
  std::vector<TrackState> slots_;
  std::vector<int> alive_;
};

}  // namespace mvskel::tracker::fusion
