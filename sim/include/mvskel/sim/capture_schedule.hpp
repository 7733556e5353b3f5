#pragma once
// Which of a scene's cameras a run uses, and every capture they make: what the Simulator renders
// and what a run without a renderer (detections straight from the truth) steps through, so that
// both see the same captures at the same stamps.
#include <string>
#include <vector>

#include "mvskel/sim/scene/scene.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"

namespace mvskel::sim {

// One flag per scene camera: those named (all when `names` is empty). InputError for a name the
// scene lacks, listing the scene's cameras.
std::vector<bool> cameras_used(const scene::Scene& scene, const std::vector<std::string>& names);

// The used cameras' captures over [0, duration_s), each camera on its own clock (seeded by the
// scene's seed and the camera's index), at most max_frames_per_camera each (-1: no limit), merged
// in capture-time order (sensor::merge_schedules). InputError from a camera's clock settings.
std::vector<sensor::Capture> capture_schedule(const scene::Scene& scene, const std::vector<bool>& used,
                                              double duration_s, int max_frames_per_camera = -1);

}  // namespace mvskel::sim
