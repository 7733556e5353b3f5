#include "mvskel/pipeline/detectors.hpp"

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::pipeline {

namespace detector = tracker::detector;

std::unique_ptr<detector::Detector> make_detector(const detector::DetectorSettings& settings,
                                                  const core::PinholeCamera& colour, std::uint64_t scene_seed,
                                                  const std::string& scene_file, const detector::TruthSource& truth) {
  if (settings.backend == "simulated") {
    // Each camera's simulated detector gets its own seed stream (camera index mixed in by the
    // backend itself per frame), so the cameras' errors are independent.
    return std::make_unique<detector::Detector>(detector::make_simulated_detector(settings, colour, scene_seed, truth));
  }
  if (settings.backend == "cnn" || settings.backend == "movenet" || settings.backend == "posenet" ||
      settings.backend == "openpose") {
    std::optional<detector::cnn::CnnModel> named;  // the model the backend's name fixes (cnn: cnn.model chooses)
    if (settings.backend == "movenet") named = detector::cnn::CnnModel::MoveNetMultiPose;
    if (settings.backend == "posenet") named = detector::cnn::CnnModel::PoseNet;
    if (settings.backend == "openpose") named = detector::cnn::CnnModel::OpenPose;
    const detector::cnn::CnnSettings cnn = detector::cnn::parse_cnn_settings(settings.cnn, scene_file, named);
    return std::make_unique<detector::Detector>(detector::cnn::make_cnn_backend(cnn), colour,
                                                settings.lifting_for(settings.backend));
  }
  throw core::InputError("unknown detector backend '" + settings.backend + "' (simulated, cnn, movenet, posenet, openpose)");
}

std::vector<std::unique_ptr<detector::Detector>> make_detectors(const detector::DetectorSettings& settings,
                                                                const core::CameraRig& rig, std::uint64_t scene_seed,
                                                                const std::string& scene_file,
                                                                const detector::TruthSource& truth) {
  std::vector<std::unique_ptr<detector::Detector>> out;
  for (const core::RigCamera& camera : rig.cameras)
    out.push_back(make_detector(settings, camera.calib.colour, scene_seed, scene_file, truth));
  return out;
}

}  // namespace mvskel::pipeline
