#pragma once
// The `detector:` section of a scene file (docs/detector.md), parsed strictly: an unknown key, a
// wrong type or a value out of range is an InputError at file:line:col.
//
//   detector:
//     backend: simulated          # simulated | cnn | movenet | posenet | openpose
//     seed: 7                     # optional; default: the scene's seed
//     simulated:
//       preset: openpose_like     # perfect | openpose_like | harsh, then field overrides
//       miss_visible: 0.05
//       joint_sigma_factor: {r_wrist: 2.5}
//     cnn: { ... }                # kept as YAML for the CNN backend's own parser
//     lifting:
//       epsilon_px_at_1080p: 7
//       window: disc              # disc | square
//       inward_offsets: true
//       inward_offset_m: {head: 0.09, chest: 0.12}
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "mvskel/tracker/detector/lifter.hpp"
#include "mvskel/tracker/detector/simulated_params.hpp"

namespace mvskel::tracker::detector {

struct DetectorSettings {
  std::string backend = "simulated";  // cnn: the model named by cnn.model; movenet/posenet/openpose: that model
  std::optional<std::uint64_t> seed;  // the simulated backend's seed; unset = the scene's seed
  SimulatedBackendParams simulated = *simulated_backend_preset("openpose_like");
  YAML::Node cnn;                     // the `cnn:` subsection, unparsed (null when absent)
  std::string file;                   // the scene file the settings came from (error messages)
  // The scene's lifting settings. Unless the scene gives `inward_offset_m`, the offsets are the
  // ones fitted for the backend (offsets_for_backend below; docs/detector.md "Inward offsets").
  LifterSettings lifting = fitted_lifting("simulated");
  bool inward_offsets_given = false;

  // LifterSettings{} with inward offsets on, at the values `mvskel calibrate-noise` fitted for
  // `backend` on the training scene (compiled in from tracker/calibration/<backend>.yaml).
  static LifterSettings fitted_lifting(std::string_view backend);
  // These settings' lifting for `backend`: the scene's own offsets if it gave them, else the
  // fitted ones of that backend (the CNN backends share MoveNet's; the simulated backend's are
  // its preset's).
  LifterSettings lifting_for(std::string_view backend) const;
  // The name of the compiled-in calibration (tracker/calibration/<name>.yaml) that models this
  // detector run with `backend` (empty: these settings' own backend; the simulated backend's
  // preset or the CNN's `cnn.tiling` picks among a backend's fits): the one to hand to
  // fusion::parse_fusion_settings, so the fusion's noise matches the detector's error. A malformed
  // `cnn.tiling` is an InputError at its line.
  std::string_view calibration(std::string_view backend = {}) const;
};

// `node` is the `detector:` section (a null node gives the defaults); `file` names the source in
// error messages.
DetectorSettings parse_detector_settings(const YAML::Node& node, const std::string& file);

}  // namespace mvskel::tracker::detector
