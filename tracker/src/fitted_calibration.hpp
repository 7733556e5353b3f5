#pragma once
// The measurement model the tracker uses when a scene gives none: per detector backend, the YAML
// that `mvskel calibrate-noise` wrote on the training scene (tracker/calibration/<backend>.yaml,
// compiled in; docs/fusion.md section 2). Its `detector: lifting: inward_offset_m` gives the
// lifter's offsets (detector/joint_offsets.hpp fitted_inward_offsets), its `tracker: joint_filter:
// noise: joints` the fusion's per-joint noise (fusion_settings.hpp fitted_joint_noise).
#include <string_view>
#include <utility>
#include <vector>


namespace mvskel::tracker {

// (backend, YAML text) for each calibrated backend.
const std::vector<std::pair<std::string_view, std::string_view>>& fitted_calibration_texts();

// The calibrated backend whose model applies to `backend`: "movenet" for the CNN backends (cnn,
// movenet, posenet, openpose: the one CNN calibrated so far), else "simulated".
std::string_view calibration_for_backend(std::string_view backend);

// The YAML text of `calibration_for_backend(backend)`.
std::string_view fitted_calibration_text(std::string_view backend);

}  // namespace mvskel::tracker
