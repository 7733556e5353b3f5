#pragma once
// One Detector per camera from the scene's `detector:` settings: the simulated backend, or a CNN
// (MoveNet / PoseNet through OpenCV DNN) behind the same interface.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mvskel/core/rig.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"

namespace mvskel::pipeline {

// One camera's detector: the simulated backend (reading its ground truth from `truth`) or a CNN
// (MoveNet, PoseNet, OpenPose through OpenCV DNN, as settings.backend and settings.cnn say);
// `scene_file` resolves the CNN settings' relative model paths. InputError for an unknown backend
// or bad CNN settings.
std::unique_ptr<tracker::detector::Detector> make_detector(const tracker::detector::DetectorSettings& settings,
                                                           const core::PinholeCamera& colour, std::uint64_t scene_seed,
                                                           const std::string& scene_file,
                                                           const tracker::detector::TruthSource& truth);

// One per camera of the rig. The simulated backend reads its ground truth from `truth` (the CNN backends ignore it);
// `scene_file` resolves the CNN settings' relative model paths.
std::vector<std::unique_ptr<tracker::detector::Detector>> make_detectors(
    const tracker::detector::DetectorSettings& settings, const core::CameraRig& rig, std::uint64_t scene_seed,
    const std::string& scene_file, const tracker::detector::TruthSource& truth);

}  // namespace mvskel::pipeline
