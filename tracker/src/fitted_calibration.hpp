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
// backend's openpose_like preset), "simulated_<preset>" for its other presets, "movenet".
const std::vector<std::pair<std::string_view, std::string_view>>& fitted_calibration_texts();

// The calibration whose model applies to a detector: for the simulated backend the one fitted for
// its preset (`simulated_preset`, e.g. "perfect" -> "simulated_perfect"; "simulated" for
// openpose_like, an empty or an uncalibrated preset); "movenet" for the CNN backends (cnn, movenet,
// posenet, openpose: the one CNN calibrated so far). A calibration name given as `backend` maps
// to itself, so the result can be passed on wherever a backend is expected.
std::string_view calibration_for_backend(std::string_view backend, std::string_view simulated_preset = {});

// The YAML text of `calibration_for_backend(backend)`.
std::string_view fitted_calibration_text(std::string_view backend);

}  // namespace mvskel::tracker
