#pragma once
// What the fusion outputs for a track at any instant (core::TrackEstimate): the centroid and every
// joint filter predicted to that instant without changing them. A joint whose filter is not
// running, or whose predicted position is more uncertain than max_output_sigma_m, is not output:
// a constant-velocity extrapolation the filter no longer trusts is not an estimate. Confidence and
// the MAF baselines as docs/fusion.md defines them.
#include "fusion/track_state.hpp"
#include "mvskel/core/track.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

// Fills `out` (its baselines vector is reused: no allocation once sized).
void estimate_track(const TrackState& track, double t, const FusionSettings& settings, const FusionGates& gates,
                    core::TrackEstimate& out);

}  // namespace mvskel::tracker::fusion
