#include "mvskel/pipeline/detectors.hpp"

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/cnn_backend.hpp"

namespace mvskel::pipeline {

std::vector<std::unique_ptr<Detector>> make_detectors(const DetectorSettings& settings, const CameraRig& rig,
                                                      std::uint64_t scene_seed, const std::string& scene_file) {
  std::vector<std::unique_ptr<Detector>> out;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const PinholeCamera& colour = rig.cameras[i].calib.colour;
    if (settings.backend == "simulated") {
      // Each camera's simulated detector gets its own seed stream (camera index mixed in by the
      // backend itself per frame), so the cameras' errors are independent.
      out.push_back(std::make_unique<Detector>(make_simulated_detector(settings, colour, scene_seed)));
    } else if (settings.backend == "cnn" || settings.backend == "movenet" || settings.backend == "posenet" ||
               settings.backend == "openpose") {
      std::optional<CnnModel> named;  // the model the backend's name fixes (cnn: cnn.model chooses)
      if (settings.backend == "movenet") named = CnnModel::MoveNetMultiPose;
      if (settings.backend == "posenet") named = CnnModel::PoseNet;
      if (settings.backend == "openpose") named = CnnModel::OpenPose;
      const CnnSettings cnn = parse_cnn_settings(settings.cnn, scene_file, named);
      out.push_back(std::make_unique<Detector>(make_cnn_backend(cnn), colour, settings.lifting));
    } else {
      throw InputError("unknown detector backend '" + settings.backend + "' (simulated, cnn, movenet, posenet, openpose)");
    }
  }
  return out;
}

}  // namespace mvskel::pipeline
