#include "mvskel/pipeline/scene_settings.hpp"

#include "mvskel/core/error.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::pipeline {

tracker::detector::DetectorSettings detector_settings(const sim::scene::Scene& scene) {
  return tracker::detector::parse_detector_settings(scene.detector, scene.path.string());
}

tracker::fusion::FusionSettings fusion_settings(const sim::scene::Scene& scene, std::string_view backend) {
  const std::string calibration(detector_settings(scene).calibration(backend));
  return tracker::fusion::parse_fusion_settings(scene.tracker, scene.path.string(), calibration);
}

tracker::fusion::FusionSettings load_fusion_settings(const std::filesystem::path& file) {
  const YAML::Node root = core::yaml::load_document(file);
  if (!root.IsMap() || !root["tracker"])
    throw core::InputError({file.string(), 0, 0}, "no 'tracker:' section (give a scene file or a file with one)");
  return tracker::fusion::parse_fusion_settings(root["tracker"], file.string());
}

}  // namespace mvskel::pipeline
