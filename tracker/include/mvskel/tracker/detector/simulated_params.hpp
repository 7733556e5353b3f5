#pragma once
// The error model of the simulated 2D detector (simulated_backend.hpp) and its named presets;
// docs/detector.md gives the figures behind each value.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector {

// All sizes in pixels are either fractions of the person's scale s_px (the larger side of the
// bounding box of the GT 2D joints that lie in front of the camera) or given at 1080p and scaled
// by the colour image height / 1080, so one preset fits every resolution.
// The defaults are the openpose_like preset.
struct SimulatedBackendParams {
  std::string preset = "openpose_like";

  // --- which people are reported
  // A person whose mask covers fewer pixels than this (at 1080p; scaled by (h/1080)^2) is never
  // found: CNNs lose people below a minimum size.
  double min_mask_area_px_at_1080p = 1500.0;
  double person_miss_probability = 0.0;  // any other person is missed with this probability
  // A person with fewer in-view joints than this is not reported (a CNN needs a body to group).
  int min_joints_in_view = 4;

  // --- jitter: isotropic Gaussian, sigma_px = jitter_sigma_fraction * s_px * joint factor
  //     * the visibility's factor
  double jitter_sigma_fraction = 0.01;
  // Per joint, in the order head, neck, r_shoulder, r_elbow, r_wrist, l_shoulder, l_elbow,
  // l_wrist, r_hip, r_knee, r_ankle, l_hip, l_knee, l_ankle, chest. Wrists and ankles are the
  // hardest joints for every 2D estimator (lowest per-joint PCKh of OpenPose-class networks on
  // MPII: head and shoulders above 90 %, wrists and ankles near 80 %); elbows and knees sit between,
  // hips are ambiguous under clothing. The ratios follow that ordering; they are chosen, not fitted.
  core::JointArray<double> joint_sigma_factor = {1.0, 0.8, 1.0, 1.4, 2.0, 1.0, 1.4, 2.0,
                                           1.4, 1.5, 1.8, 1.4, 1.5, 1.8, 1.2};
  double occluded_sigma_factor = 2.0;               // multiplies sigma for OccludedByOther joints
  double self_occluded_sigma_factor = 1.5;          // ... and for SelfOccluded joints
  double out_of_view_sigma_factor = 3.0;            // ... and for out-of-view joints kept

  // --- misses (the joint gets confidence 0)
  double miss_visible = 0.02;
  double miss_self_occluded = 0.25;
  double miss_occluded = 0.5;         // occluded by another person or by the room
  double miss_out_of_view = 1.0;      // a kept out-of-view joint is clamped to the image border

  // --- joints snapped to an occluder: an OccludedByOther joint whose occluder is a person moves,
  //     with this probability, to the occluder's nearest pixel of a similar body part (wrist ->
  //     forearm or hand...) within snap_search_fraction * s_px (the CNN sees that person's limb).
  //     Decided before miss_occluded: a snapped joint is never missed, and it is a confident
  //     mistake: its confidence is that of a visible joint, from its jitter about the snapped
  //     point (so it passes the lifter's confidence threshold as real CNN errors do).
  double snap_to_occluder = 0.3;
  double snap_search_fraction = 0.15;

  // --- left/right swaps: per person, the whole arm chain (shoulder, elbow, wrist) of the left and
  //     right side exchange positions and confidences with this probability; legs likewise (hip,
  //     knee, ankle). Swapped joints keep their confidence: a CNN's left/right swap is a confident
  //     mistake.
  double swap_arms_probability = 0.02;
  double swap_legs_probability = 0.03;

  // --- confidence: c = base(visibility) - confidence_error_slope * error_px / s_px
  //     + N(0, confidence_noise), clamped to [0, 1]; error_px is the emitted point's distance to the
  //     GT joint (the snapped point for a snapped joint; swaps come after), so confidence
  //     correlates with error and visibility.
  //     A joint whose confidence falls below min_reported_confidence is reported as missed.
  double confidence_visible = 0.85;
  double confidence_self_occluded = 0.6;
  double confidence_occluded = 0.45;
  double confidence_out_of_view = 0.3;
  double confidence_error_slope = 4.0;
  double confidence_noise = 0.05;
  double min_reported_confidence = 0.05;

  // --- CHEST: OpenPose's COCO-18 model (the paper's) has none, so by default none is emitted and
  //     the lifter synthesises it (chest_rule). `emit_chest` reports the GT chest like any joint.
  bool emit_chest = false;

  // --- false-positive people, Poisson with this mean per frame. A share `ghost_fraction` are
  //     ghosts (a real person's skeleton reported twice, shifted by N(0, ghost_offset_fraction *
  //     s_px) per axis); the rest are skeletons on the background: a standing template of height
  //     U(fp_min_height_px, fp_max_height_px) at 1080p, placed uniformly in the image. Each joint of
  //     a false positive is present with fp_joint_probability, confidence U(fp_confidence_min,
  //     fp_confidence_max).
  double false_positives_per_frame = 0.05;
  double ghost_fraction = 0.5;
  double ghost_offset_fraction = 0.1;
  double fp_min_height_px_at_1080p = 150.0;
  double fp_max_height_px_at_1080p = 600.0;
  double fp_joint_probability = 0.7;
  double fp_confidence_min = 0.2;
  double fp_confidence_max = 0.7;
};

// The presets: "perfect" (exact GT 2D of the visible joints, confidence 1, nothing else; CHEST
// emitted), "openpose_like" (figures in docs/detector.md), "harsh" (about twice as bad).
std::optional<SimulatedBackendParams> simulated_backend_preset(std::string_view name);
std::vector<std::string> simulated_backend_preset_names();
// Range checks of every field (probabilities in [0, 1], sizes > 0, min <= max...): InputError
// naming the field and value.
void validate(const SimulatedBackendParams& params);

}  // namespace mvskel::tracker::detector
