#include "mvskel/sim/capture_schedule.hpp"

#include "mvskel/core/error.hpp"

namespace mvskel::sim {

std::vector<bool> cameras_used(const scene::Scene& scene, const std::vector<std::string>& names) {
  std::vector<bool> used(scene.cameras.size(), names.empty());
  for (const std::string& name : names) {
    bool found = false;
    for (std::size_t i = 0; i < scene.cameras.size(); ++i)
      if (scene.cameras[i].name == name) used[i] = found = true;
    if (!found) {
      std::string all;
      for (const auto& c : scene.cameras) all += (all.empty() ? "" : ", ") + c.name;
      throw core::InputError("unknown camera '" + name + "' (the scene has: " + all + ")");
    }
  }
  return used;
}

std::vector<sensor::Capture> capture_schedule(const scene::Scene& scene, const std::vector<bool>& used,
                                              double duration_s, int max_frames_per_camera) {
  std::vector<std::vector<sensor::Capture>> per_camera;
  for (std::size_t i = 0; i < scene.cameras.size() && i < used.size(); ++i) {
    if (!used[i]) continue;
    std::vector<sensor::Capture> captures =
        sensor::CameraClock(scene.cameras[i].clock, scene.seed, static_cast<int>(i)).schedule(duration_s);
    if (max_frames_per_camera >= 0 && captures.size() > static_cast<std::size_t>(max_frames_per_camera))
      captures.resize(static_cast<std::size_t>(max_frames_per_camera));
    per_camera.push_back(std::move(captures));
  }
  return sensor::merge_schedules(per_camera);
}

}  // namespace mvskel::sim
