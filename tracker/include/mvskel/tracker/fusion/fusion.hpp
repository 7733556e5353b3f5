#pragma once
// The central fusion node (section III-C, Algorithm 1): detections from N cameras in any order ->
// tracks with per-joint UKF states. See docs/fusion.md for the algorithm and its parameters.
//
// Asynchrony: detections are buffered and applied in capture-stamp order (ties: camera index,
// then frame index), each once the horizon is more than late_window_s past it. The horizon is the
// newest stamp seen (the data alone: what `bench` and lockstep runs use) or, when the caller keeps
// the fusion told the time with advance_to(), the latest time told if that is later (a live node:
// a detection then waits the window and no longer, whether or not a newer one comes). A detection
// older than the window behind the horizon on arrival is dropped and counted. Hence any arrival
// order within the window gives exactly the result of the sorted order.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/core/track.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

struct FusionStats {
  std::uint64_t detections_received = 0;
  std::uint64_t detections_applied = 0;
  std::uint64_t detections_dropped_late = 0;
  std::uint64_t skeletons_received = 0;    // in applied detections
  std::uint64_t skeletons_associated = 0;  // to an existing track
  std::uint64_t skeletons_unusable = 0;    // no valid joint to place a centroid
  std::uint64_t skeletons_rejected = 0;    // unassociated, failed the confidence / joint check
  std::uint64_t skeletons_duplicate = 0;   // unassociated, too close to an existing track
  std::uint64_t tracks_created = 0;
  std::uint64_t tracks_removed = 0;
  std::uint64_t tracks_refused_full = 0;   // max_tracks reached
  std::uint64_t joints_gated_out = 0;      // observations refused by the per-joint outlier gate
  std::uint64_t joints_reset_by_gate = 0;  // filters re-initialised after outlier_reset_after refusals
  std::uint64_t joints_started = 0;        // joint filters (re)started at an observation
  std::uint64_t chains_mirrored = 0;       // limb chains of detections relabelled left <-> right
  std::uint64_t track_chains_flipped = 0;  // limb chains of tracks relabelled after repeated mirrors
  // The bearing model (docs/fusion.md section 4): lifted depths applied after their joint's bearing,
  // and those refused because they disagree with the track; bearings applied without a depth.
  std::uint64_t depths_applied = 0;
  std::uint64_t depths_rejected = 0;
  std::uint64_t bearings_alone = 0;
  // Filters re-initialised after outlier_reset_after depths in a row were refused while their
  // bearings agreed: the filter had slid along the viewing ray (docs/fusion.md section 4).
  std::uint64_t joints_reset_by_depth = 0;
  // Unassociated skeletons most of whose joints lie where a live track's joints are: a fragment of
  // a tracked person (or of two), not a new one (docs/fusion.md section 5).
  std::uint64_t skeletons_explained = 0;
  // Pseudo-measurements of a limb end's distance from its parent joint (the bone-length prior,
  // joint_filter.bone_length_sigma_m).
  std::uint64_t bone_length_updates = 0;
  std::size_t max_tracks_alive = 0;
};

// One association made while applying a detection.
struct Association {
  int skeleton_index = -1;
  std::uint64_t track_id = 0;
  double cost = 0.0;              // the assignment cost (d^2 [+ ln det S] [+ confidence term])
  double mahalanobis_sq = 0.0;    // d^2, compared with the gate
};

// Passed to the listener after each applied detection.
struct FusionUpdate {
  const core::Detection* detection = nullptr;
  std::span<const Association> associations;
  std::span<const std::uint64_t> created_track_ids;
  std::span<const std::uint64_t> removed_track_ids;  // timed out at this stamp
};

struct FusionHooks {
  // Called before applying a detection with stamp next_stamp_s: the state then holds everything
  // with a stamp before it (so tracks_at(t) for t < next_stamp_s is final).
  std::function<void(double next_stamp_s)> before_apply;
  std::function<void(const FusionUpdate&)> after_apply;
};

class Fusion {
 public:
  // rig: the camera->world transforms (T_world_colour) indexed by Detection::camera_index.
  Fusion(core::CameraRig rig, FusionSettings settings);
  ~Fusion();
  Fusion(const Fusion&) = delete;
  Fusion& operator=(const Fusion&) = delete;

  void set_hooks(FusionHooks hooks);

  // Takes a detection (copied). Returns false when it was dropped as too late. Throws InputError
  // if its camera_index is not in the rig or its stamp is not finite.
  bool push(const core::Detection& detection);
  // Tells the fusion that now_s has come on the stamps' clock (the cameras' capture clock: the
  // simulated clock while a simulator runs, else the wall clock the cameras are synchronised to).
  // Applies, in the order push() would (stamp, camera, frame), every buffered detection with a
  // stamp more than late_window_s before now_s, and from then on refuses as late (counted in
  // detections_dropped_late) any detection that old. A now_s earlier than a time told before, or
  // than the newest stamp seen, changes nothing. Throws std::invalid_argument if now_s is not finite.
  void advance_to(double now_s);
  // Applies everything still buffered (end of a stream).
  void flush();
  // The time at which advance_to() would apply the oldest buffered detection: its stamp plus
  // late_window_s (+infinity when nothing is buffered). A caller driving the fusion by its clock
  // can sleep until then.
  double next_release_s() const;

  // Tracks alive at stamp_s, predicted to it; does not change the state. Tracks that would have
  // timed out by stamp_s, and tracks with no joint to output at stamp_s (none seen recently enough
  // and known to max_output_sigma_m), are left out. `out` is reused (no allocation once it has grown).
  void tracks_at(double stamp_s, std::vector<core::TrackEstimate>& out) const;
  std::vector<core::TrackEstimate> tracks_at(double stamp_s) const;

  const FusionStats& stats() const;
  const FusionSettings& settings() const;
  double gate() const;                 // chi_square_quantile(gate_probability, 2)
  std::size_t tracks_alive() const;
  std::size_t buffered() const;        // detections waiting for the window
  std::size_t reserved_bytes() const;  // heap held by the node's pools and buffers (benchmarks)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvskel::tracker::fusion
