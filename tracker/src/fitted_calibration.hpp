#pragma once
// The measurement model the tracker uses when a scene gives none: per detector backend (and per
// preset of the simulated one), the YAML that `mvskel calibrate-noise` wrote on the training scene
// (tracker/calibration/<name>.yaml, compiled in; docs/fusion.md section 2). Its `detector: lifting: inward_offset_m` gives the
// lifter's offsets (detector/joint_offsets.hpp fitted_inward_offsets), its `tracker: joint_filter:
// noise: joints` the fusion's per-joint noise (fusion_settings.hpp fitted_joint_noise).
#include <string_view>
#include <utility>
#include <vector>


namespace mvskel::tracker {

// (calibration name, YAML text) for each compiled-in calibration: "simulated" (the simulated
// backend's openpose_like preset), "simulated_<preset>" for its other presets, "movenet" (MoveNet
// with person crops) and "movenet_full_frame".
const std::vector<std::pair<std::string_view, std::string_view>>& fitted_calibration_texts();

// The calibration whose model applies to a detector. `variant` is the simulated backend's preset
// or the CNN backends' tiling (scene-file names). Simulated: the one fitted for its preset
// ("perfect" -> "simulated_perfect"; "simulated" for openpose_like, an empty or an uncalibrated
// preset). CNN backends (cnn, movenet, posenet, openpose; MoveNet is the one CNN calibrated so far):
// "movenet" for person_crops or an empty variant, "movenet_full_frame" for full_frame and
// tiles_2x1. A calibration name given as `backend` maps to itself, so the result can be passed on
// wherever a backend is expected.
std::string_view calibration_for_backend(std::string_view backend, std::string_view variant = {});

// The YAML text of `calibration_for_backend(backend)`.
std::string_view fitted_calibration_text(std::string_view backend);

}  // namespace mvskel::tracker
