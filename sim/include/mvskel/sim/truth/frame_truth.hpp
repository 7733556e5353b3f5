#pragma once
// Ground truth of one capture: every person's joints in the world and camera frames, their 2D
// projections in the colour and depth images, and per-joint visibility read off the rendered
// colour view's label images.
#include <cstdint>
#include <span>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/render/rendered_view.hpp"

namespace mvskel::sim::truth {

// The people of one capture at its two instants. A Kinect v2 does not trigger colour and depth
// together (libfreenect2 #721; the clock's colour_depth_offset_s), so each image's truth comes from
// the poses at its own stamp: `colour` sampled at colour_stamp_s (the colour view was rendered
// then), `depth` at the capture's depth stamp (Capture::stamp_s = RgbdFrame::stamp_s, when the
// depth view was rendered). The same people in both, matched by person_id.
struct CapturePoses {
  double colour_stamp_s = 0.0;
  std::span<const core::PersonPose> colour;
  std::span<const core::PersonPose> depth;
};

// Per person (in `poses.colour`'s order): p_world_m, p_colour_m, uv_colour_px, visibility and
// mask_area_px at the colour stamp; uv_depth_px at the depth stamp. FrameTruth::stamp_s is the
// colour stamp. Visibility of a joint: OutOfView if behind the camera or outside the image;
// Visible if its pixel shows this person on a body part adjacent to the joint (an elbow on the
// upper arm or forearm); SelfOccluded if the pixel shows this person on another part;
// OccludedByOther otherwise (another person, furniture, or the room in front of it, or the joint
// falls just off the silhouette). Throws std::invalid_argument if a person of `poses.colour` is
// missing from `poses.depth`.
core::FrameTruth make_frame_truth(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                            const CapturePoses& poses, const render::ColourView& view);

// Colour and depth captured at the same instant `stamp_s` (colour_depth_offset_s = 0): `poses`
// serve both images.
core::FrameTruth make_frame_truth(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                            double stamp_s, std::span<const core::PersonPose> poses, const render::ColourView& view);

}  // namespace mvskel::sim::truth
