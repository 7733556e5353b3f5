// `mvskel calibrate-noise scene.yaml [--duration S] [--backend NAME] [--sensor NAME]
// [--max-offset M] [-o calibration.yaml]`: fits the measurement model of one detector backend on
// one sensor against the simulator's ground truth (tracker/detector/measurement_calibration.hpp):
// per joint the inward offset and the spreads across and along the viewing ray as functions of
// depth. Every capture goes through the scene's detector (or --backend) with the scene's lifting
// settings and no inward offsets, so the samples measure what that detector and sensor do. Prints
// the table and writes a YAML file with a `detector: lifting:` and a `tracker: joint_filter: noise:`
// section: a scene can carry it, and tracker/calibration/<backend>.yaml, the tracker's compiled-in
// defaults, is this command's output on scenes/train_calibration.yaml (docs/fusion.md section 2).
// Run it on a training scene, never on a scene whose figures are reported.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/pipeline/calibration_run.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"
#include "mvskel/tracker/detector/measurement_calibration.hpp"
#include "mvskel/tracker/detector/simulated_params.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct CalibrateNoiseArgs {
  std::string scene, output, backend, preset, sensor, tiling;
  double duration_s = 4.0;
  double max_abs_offset_m = 0.3;
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string command_line(const CalibrateNoiseArgs& a) {
  std::string c = "mvskel calibrate-noise " + a.scene + " --duration " + fixed(a.duration_s, 1);
  if (!a.backend.empty()) c += " --backend " + a.backend;
  if (!a.preset.empty()) c += " --preset " + a.preset;
  if (!a.tiling.empty()) c += " --tiling " + a.tiling;
  if (!a.sensor.empty()) c += " --sensor " + a.sensor;
  if (a.max_abs_offset_m != 0.3) c += " --max-offset " + fixed(a.max_abs_offset_m, 3);
  return c;
}

std::string calibration_yaml(const core::JointArray<tracker::detector::JointMeasurementFit>& fit,
                             const CalibrateNoiseArgs& a, const std::string& backend, const std::string& tiling,
                             const pipeline::CalibrationRunSummary& run, std::size_t matched) {
  std::ostringstream out;
  out << "# Written by `" << command_line(a) << "`:\n"
      << "# backend " << backend << (backend == "simulated" ? " (preset " + (a.preset.empty() ? std::string("of the scene") : a.preset) + ")" : " (tiling " + tiling + ")") << ", " << run.captures << " captures, " << matched << "/" << run.skeletons
      << " skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.\n"
      << "# Per joint: the inward offset (median along-ray distance from the lifted surface point to\n"
      << "# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z\n"
      << "# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).\n"
      << "detector:\n  lifting:\n    inward_offsets: true\n    inward_offset_m:\n";
  for (int j = 0; j < core::kNumJoints; ++j) {
    const auto& f = fit[j];
    out << "      " << core::joint_name(static_cast<core::Joint>(j)) << ": " << fixed(f.offset_m, 4) << "  # "
        << f.depth_samples << " depths, " << fixed(100.0 * f.outlier_fraction(), 1) << " % on another surface\n";
  }
  out << "tracker:\n  joint_filter:\n    noise:\n      joints:\n";
  for (int j = 0; j < core::kNumJoints; ++j) {
    const auto& f = fit[j];
    out << "        " << core::joint_name(static_cast<core::Joint>(j)) << ": {sigma_lateral_m: "
        << fixed(f.sigma_lateral_m, 4) << ", lateral_per_m: " << fixed(f.lateral_per_m, 4)
        << ", sigma_depth_m: " << fixed(std::max(f.sigma_depth_m, 1e-3), 4) << ", depth_per_m2: "
        << fixed(f.depth_per_m2, 4) << "}\n";
  }
  return out.str();
}

int run_calibrate_noise(const CalibrateNoiseArgs& a) {
  sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  if (!a.sensor.empty()) pipeline::replace_sensors(scene, a.sensor);
  tracker::detector::DetectorSettings settings = pipeline::detector_settings(scene);
  if (!a.backend.empty()) settings.backend = a.backend;
  if (!a.preset.empty()) {
    const auto preset = tracker::detector::simulated_backend_preset(a.preset);
    if (!preset) throw core::InputError("--preset: unknown simulated-backend preset '" + a.preset + "'");
    settings.simulated = *preset;
  }
  if (!a.tiling.empty()) {
    YAML::Node cnn = settings.cnn.IsMap() ? YAML::Clone(settings.cnn) : YAML::Node(YAML::NodeType::Map);
    cnn["tiling"] = a.tiling;
    settings.cnn = cnn;
  }
  // The tiling the fit is for (and a misspelt --tiling an error before the run).
  const std::string tiling = tracker::detector::cnn::cnn_tiling_name(
      tracker::detector::cnn::parse_cnn_tiling(settings.cnn, a.tiling.empty() ? a.scene : "--tiling"));
  // The surface as the depth camera sees it: the offsets are what is being measured.
  settings.lifting.inward_offsets = false;

  tracker::detector::MeasurementCalibrationOptions options;
  options.max_abs_offset_m = a.max_abs_offset_m;
  tracker::detector::MeasurementCalibrator calibrator(options);
  std::optional<cli::ProgressBar> bar;
  std::size_t matched = 0;
  const pipeline::CalibrationRunSummary run = pipeline::run_calibration_stream(
      scene, settings, a.duration_s,
      [&](const core::Detection& d, const core::FrameTruth& truth, const core::RigCamera& camera) {
        matched += static_cast<std::size_t>(
            calibrator.add(d, truth, camera.calib.colour, settings.lifting.min_confidence));
      },
      [&](std::size_t done, std::size_t total) {
        if (!bar) bar.emplace("calibrate-noise", total);
        bar->update(done);
      });
  if (bar) bar->finish();
  const auto fit = calibrator.fit();

  std::cout << "measurement model of backend " << settings.backend << " from " << run.captures << " captures ("
            << matched << "/" << run.skeletons << " skeletons matched to ground truth), " << scene.cameras.size()
            << " cameras, " << run.duration_s << " s of " << a.scene << "\n";
  std::cout << "joint        offset_mm  lat_mm  lat_mm/m  depth_mm  depth_mm/m2  keypoints  depths  other_surface_%\n";
  for (int j = 0; j < core::kNumJoints; ++j) {
    const auto& f = fit[j];
    char line[200];
    std::snprintf(line, sizeof line, "%-12s %9.1f %7.1f %9.2f %9.1f %12.2f %10d %7d %16.1f\n",
                  std::string(core::joint_name(static_cast<core::Joint>(j))).c_str(), 1000.0 * f.offset_m,
                  1000.0 * f.sigma_lateral_m, 1000.0 * f.lateral_per_m, 1000.0 * f.sigma_depth_m,
                  1000.0 * f.depth_per_m2, f.lateral_samples, f.depth_samples, 100.0 * f.outlier_fraction());
    std::cout << line;
  }
  const std::string yaml = calibration_yaml(fit, a, settings.backend, tiling, run, matched);
  if (a.output.empty()) {
    std::cout << "\n" << yaml;
  } else {
    core::io::write_file_atomic(a.output, yaml);
    std::cout << "wrote " << a.output << " (`detector: lifting:` and `tracker: joint_filter: noise:` sections)\n";
  }
  return 0;
}

const cli::Registration reg{{"calibrate-noise",
  "Fit the measurement model (inward offsets, lateral and depth noise per joint and depth) on a training scene",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<CalibrateNoiseArgs>();
    app.add_option("scene", a->scene, "Training scene file (YAML); never a scene you report")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--duration", a->duration_s, "Seconds of the scene to simulate (default 4)")
        ->check(cli::positive_number());
    app.add_option("--backend", a->backend, "Detector backend instead of the scene's (simulated, movenet, ...)");
    app.add_option("--preset", a->preset, "Simulated-backend preset instead of the scene's (perfect, openpose_like, harsh)");
    app.add_option("--tiling", a->tiling, "CNN backends: the tiling instead of the scene's (full_frame, tiles_2x1, person_crops)");
    app.add_option("--sensor", a->sensor, "Replace every camera's sensor model by this preset (ideal, kinect_v2, ...)");
    app.add_option("--max-offset", a->max_abs_offset_m,
                   "Lifted depths farther than this (m) from the offset are another surface, default 0.3")
        ->check(cli::positive_number());
    app.add_option("-o,--output", a->output, "Write the YAML here (default: print it)");
    return [a] { return run_calibrate_noise(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
