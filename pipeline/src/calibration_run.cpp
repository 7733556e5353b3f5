#include "mvskel/pipeline/calibration_run.hpp"

#include "mvskel/core/error.hpp"
#include "mvskel/pipeline/detectors.hpp"
#include "mvskel/sim/sensor/sensor_presets.hpp"
#include "mvskel/sim/simulator.hpp"

namespace mvskel::pipeline {

void replace_sensors(sim::scene::Scene& scene, const std::string& name, const std::string& option) {
  const auto preset = sim::sensor::sensor_preset(name);
  if (!preset)
    throw core::InputError(option + ": unknown sensor preset '" + name + "' (valid: " +
                           std::string(sim::sensor::sensor_preset_names()) + ")");
  for (auto& cam : scene.cameras) cam.sensor = *preset;
}

CalibrationRunSummary run_calibration_stream(const sim::scene::Scene& scene,
                                             const tracker::detector::DetectorSettings& settings, double duration_s,
                                             const CaptureCallback& on_capture,
                                             const std::function<void(std::size_t, std::size_t)>& progress) {
  sim::SimulatorOptions options;
  options.duration_s = duration_s;
  sim::Simulator simulator(scene, options);
  const core::CameraRig& rig = simulator.true_rig();
  tracker::detector::TruthSlot truth;
  const auto detectors = make_detectors(settings, rig, scene.seed, scene.path.string(), truth.source());
  CalibrationRunSummary summary;
  summary.duration_s = simulator.duration_s();
  sim::SimulatedCapture capture;
  while (simulator.next(capture)) {
    truth.post(&capture.truth);
    const auto ci = static_cast<std::size_t>(capture.frame.camera_index);
    const core::Detection d = detectors.at(ci)->detect(capture.frame);
    summary.skeletons += d.skeletons.size();
    ++summary.captures;
    on_capture(d, capture.truth, rig.cameras.at(ci));
    if (progress) progress(simulator.delivered(), simulator.capture_count());
  }
  return summary;
}

}  // namespace mvskel::pipeline
