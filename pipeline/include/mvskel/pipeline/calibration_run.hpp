#pragma once
// The stream the calibration commands learn from: a scene simulated on its true rig, one detector
// per camera (any backend), and each capture's detection handed over with its ground truth.
// `mvskel calibrate-offsets` and `mvskel calibrate-noise` differ only in what they accumulate.
#include <cstddef>
#include <functional>
#include <string>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/sim/scene/scene.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"

namespace mvskel::pipeline {

struct CalibrationRunSummary {
  std::size_t captures = 0;
  std::size_t skeletons = 0;
  double duration_s = 0.0;
};

// Replaces every camera's sensor model by the preset `name` (ideal, kinect_v2, ...); an unknown
// name is an InputError naming `option` and the valid presets.
void replace_sensors(sim::scene::Scene& scene, const std::string& name, const std::string& option = "--sensor");

using CaptureCallback =
    std::function<void(const core::Detection& detection, const core::FrameTruth& truth, const core::RigCamera& camera)>;

// Simulates `duration_s` of `scene` (its sensor models as loaded) and detects every capture with
// `settings` on the scene's *true* rig: the truth is in the true colour frames, and a calibration
// error of the tracker's rig would bias what is learnt. `on_capture` gets the true camera.
// `progress(done, total)` after each capture. Errors of the scene or settings: InputError.
CalibrationRunSummary run_calibration_stream(const sim::scene::Scene& scene,
                                             const tracker::detector::DetectorSettings& settings, double duration_s,
                                             const CaptureCallback& on_capture,
                                             const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace mvskel::pipeline
