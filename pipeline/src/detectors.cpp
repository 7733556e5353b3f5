#include "mvskel/pipeline/detectors.hpp"

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/cnn/cnn_backend.hpp"

namespace mvskel::pipeline {

std::vector<std::unique_ptr<tracker::detector::Detector>> make_detectors(const tracker::detector::DetectorSettings& settings, const core::CameraRig& rig,
                                                      std::uint64_t scene_seed, const std::string& scene_file) {
  std::vector<std::unique_ptr<tracker::detector::Detector>> out;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const core::PinholeCamera& colour = rig.cameras[i].calib.colour;
    if (settings.backend == "simulated") {
      // Each camera's simulated detector gets its own seed stream (camera index mixed in by the
      // backend itself per frame), so the cameras' errors are independent.
      out.push_back(std::make_unique<tracker::detector::Detector>(tracker::detector::make_simulated_detector(settings, colour, scene_seed)));
    } else if (settings.backend == "cnn" || settings.backend == "movenet" || settings.backend == "posenet" ||
               settings.backend == "openpose") {
      std::optional<tracker::detector::cnn::CnnModel> named;  // the model the backend's name fixes (cnn: cnn.model chooses)
      if (settings.backend == "movenet") named = tracker::detector::cnn::CnnModel::MoveNetMultiPose;
      if (settings.backend == "posenet") named = tracker::detector::cnn::CnnModel::PoseNet;
      if (settings.backend == "openpose") named = tracker::detector::cnn::CnnModel::OpenPose;
      const tracker::detector::cnn::CnnSettings cnn = tracker::detector::cnn::parse_cnn_settings(settings.cnn, scene_file, named);
      out.push_back(std::make_unique<tracker::detector::Detector>(tracker::detector::cnn::make_cnn_backend(cnn), colour, settings.lifting));
    } else {
      throw core::InputError("unknown detector backend '" + settings.backend + "' (simulated, cnn, movenet, posenet, openpose)");
    }
  }
  return out;
}

}  // namespace mvskel::pipeline
