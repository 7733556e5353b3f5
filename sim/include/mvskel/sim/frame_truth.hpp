#pragma once
// Ground truth of one capture: every person's joints in the world and camera frames, their 2D
// projections in the colour and depth images, and per-joint visibility read off the rendered
// colour view's label images.
#include <cstdint>
#include <span>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/rendered_view.hpp"

namespace mvskel::sim {

// `poses` are sampled at `stamp_s` (the colour capture time; the colour view was rendered then).
// Visibility of a joint: OutOfView if behind the camera or outside the image; Visible if its pixel
// shows this person on a body part adjacent to the joint (an elbow on the upper arm or forearm);
// SelfOccluded if the pixel shows this person on another part; OccludedByOther otherwise (another
// person, furniture, or the room in front of it, or the joint falls just off the silhouette).
FrameTruth make_frame_truth(const RigCamera& camera, int camera_index, std::uint64_t frame_index,
                            double stamp_s, std::span<const PersonPose> poses, const ColourView& view);

}  // namespace mvskel::sim
