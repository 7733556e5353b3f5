#pragma once
// The tracker's settings that a scene file gives: its `detector:` and `tracker:` sections, which
// the simulator keeps as YAML (it does not know the tracker) and the tracker's own strict parsers
// read here. Every command that runs the tracker on a scene takes its settings from this header.
#include <filesystem>
#include <string_view>

#include "mvskel/sim/scene/scene.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::pipeline {

// The scene's `detector:` / `tracker:` section (an absent one gives the defaults). An unknown key,
// a wrong type or a value out of range is an InputError at scene.yaml:line:col.
tracker::detector::DetectorSettings detector_settings(const sim::scene::Scene& scene);
// The fusion's measurement noise defaults to the one fitted for `backend`, the detector backend
// the run uses (tracker/calibration/); empty: the scene's own `detector: backend`.
tracker::fusion::FusionSettings fusion_settings(const sim::scene::Scene& scene, std::string_view backend = {});

// The `tracker:` section of any YAML file: a scene, or a file of tracker settings alone. A file
// without one, or a malformed one, is an InputError naming the file (and line).
tracker::fusion::FusionSettings load_fusion_settings(const std::filesystem::path& file);

}  // namespace mvskel::pipeline
