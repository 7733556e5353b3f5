#pragma once
// Detections made straight from the exact ground truth, without rendering: what `mvskel sim-node
// --detections-only` publishes, so that a fusion node can be driven by many cameras and people on
// one machine (the renderer makes 2-4 captures a second per core; this makes thousands).
//
// The error model is the simulated detector's 2D part (simulated_params.hpp: per-joint jitter as
// a fraction of the person's image size, misses of visible joints, confidence falling with the
// error) applied to the exact projections, lifted with the exact depth along the ray plus the
// Kinect v2 axial depth noise of the camera's sensor (Fankhauser et al. 2015, at normal incidence).
// What it leaves out, because it needs the rendered images: occlusion (every joint in view is
// seen), the visible surface in front of the joint, flying pixels, false positives and
// left/right swaps. Use `bench` or a rendered `launch` for accuracy; this is for load.
//
// Draws come from Rng::stream(s, camera_index, frame_index, person_id + 1), s a sub-seed of the
// scene's of their own, so a run is the same whatever the order in which captures are made.
#include <cstdint>
#include <span>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/sensor/sensor_params.hpp"
#include "mvskel/tracker/detector/simulated_params.hpp"

namespace mvskel::pipeline::nodes {

struct TruthDetectionModel {
  tracker::detector::SimulatedBackendParams detector;  // jitter, joint factors, miss_visible, confidence
  sim::sensor::DepthNoiseParams depth;                 // axial noise, and the range within which a joint is seen
};

// The detection one camera makes of `people` at `stamp_s`, in that camera's colour frame
// (`camera` is the true camera: the detector sees the world as it is; the fusion node uses its
// calibration). A joint is seen when it is in front of the camera within the depth range and
// projects into the colour image; a person with fewer than detector.min_joints_in_view seen
// joints is not reported. Seen joints get confidence and are valid; unseen ones are absent
// (confidence 0, not valid). No failure: any finite pose gives a detection (maybe empty).
core::Detection truth_detection(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                                double stamp_s, std::span<const core::PersonPose> people,
                                const TruthDetectionModel& model, std::uint64_t seed);

}  // namespace mvskel::pipeline::nodes
