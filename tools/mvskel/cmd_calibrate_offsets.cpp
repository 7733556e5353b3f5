// `mvskel calibrate-offsets scene.yaml [--duration S] [--sensor NAME] [-o offsets.yaml]`: estimates
// the per-joint inward offsets (beyond the paper, tracker/joint_offsets.hpp) from the simulator's
// ground truth. Every capture goes through the perfect simulated 2D backend (GT joints, visible
// ones only) and the lifter with inward offsets off, so each lifted joint is the body surface the
// depth camera sees at the true joint's pixel; its along-ray distance to the true joint is one
// sample. Prints the table and writes a `detector: lifting:` YAML snippet for a scene file.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/pipeline/calibration_run.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "mvskel/tracker/detector/joint_offsets.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct CalibrateArgs {
  std::string scene, output, sensor;
  double duration_s = 3.0;
  double max_abs_offset_m = 0.3;
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string snippet(const tracker::detector::JointOffsetEstimate& e, const CalibrateArgs& a, std::size_t captures) {
  std::ostringstream out;
  out << "# mvskel calibrate-offsets " << a.scene << " --duration " << a.duration_s
      << (a.sensor.empty() ? "" : " --sensor " + a.sensor) << ": " << captures << " captures.\n"
      << "# Per joint: mean along-ray distance (m) from the lifted surface point to the true joint\n"
      << "# (positive = behind the surface). Joints without samples are left out (offset 0).\n"
      << "detector:\n  lifting:\n    inward_offsets: true\n    inward_offset_m:\n";
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (e.samples[j] == 0) continue;
    out << "      " << core::joint_name(static_cast<core::Joint>(j)) << ": " << fixed(e.offset_m[j], 4) << "  # std "
        << fixed(e.std_m[j], 4) << ", " << e.samples[j] << " samples\n";
  }
  return out.str();
}

int run_calibrate(const CalibrateArgs& a) {
  sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  if (!a.sensor.empty()) pipeline::replace_sensors(scene, a.sensor);
  // The scene's lifting settings (window, epsilon...) so the offsets fit the lifter that will use
  // them, but the perfect 2D backend and no offsets: the samples measure the body, not the 2D
  // detector's errors nor the current offsets.
  tracker::detector::DetectorSettings settings = pipeline::detector_settings(scene);
  settings.backend = "simulated";
  settings.simulated = *tracker::detector::simulated_backend_preset("perfect");
  settings.lifting.inward_offsets = false;

  tracker::detector::JointOffsetAccumulator accumulator(a.max_abs_offset_m);
  std::optional<cli::ProgressBar> bar;
  std::size_t matched = 0;
  const pipeline::CalibrationRunSummary run = pipeline::run_calibration_stream(
      scene, settings, a.duration_s,
      [&](const core::Detection& d, const core::FrameTruth& truth, const core::RigCamera&) {
        matched += static_cast<std::size_t>(accumulator.add(d, truth));
      },
      [&](std::size_t done, std::size_t total) {
        if (!bar) bar.emplace("calibrate-offsets", total);
        bar->update(done);
      });
  if (bar) bar->finish();
  const std::size_t captures = run.captures, skeletons = run.skeletons;

  const tracker::detector::JointOffsetEstimate e = accumulator.estimate();
  std::cout << "inward offsets from " << captures << " captures (" << matched << "/" << skeletons
            << " skeletons matched to ground truth), " << scene.cameras.size() << " cameras, "
            << run.duration_s << " s of " << a.scene << "\n";
  std::cout << "joint          offset_mm   std_mm   samples  rejected\n";
  for (int j = 0; j < core::kNumJoints; ++j) {
    char line[128];
    std::snprintf(line, sizeof line, "%-12s %11.1f %8.1f %9d %9d\n",
                  std::string(core::joint_name(static_cast<core::Joint>(j))).c_str(), 1000.0 * e.offset_m[j],
                  1000.0 * e.std_m[j], e.samples[j], e.rejected[j]);
    std::cout << line;
  }
  const std::string yaml = snippet(e, a, captures);
  if (a.output.empty()) {
    std::cout << "\n" << yaml;
  } else {
    core::io::write_file_atomic(a.output, yaml);
    std::cout << "wrote " << a.output << " (a `detector: lifting:` section for a scene file)\n";
  }
  return 0;
}

const cli::Registration reg{{"calibrate-offsets",
  "Estimate the lifter's per-joint inward offsets from the simulator's ground truth",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<CalibrateArgs>();
    app.add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("--duration", a->duration_s, "Seconds of the scene to simulate (default 3, at most 3600)")
        ->check(cli::scene_duration());
    app.add_option("--sensor", a->sensor, "Replace every camera's sensor model by this preset (ideal, kinect_v2, ...)");
    app.add_option("--max-offset", a->max_abs_offset_m,
                   "Samples farther than this (m) from the surface are rejected (wrong surface), default 0.3")
        ->check(cli::positive_at_most(1.0, "a joint lies within a metre of the body's surface"));
    app.add_option("-o,--output", a->output, "Write the YAML snippet here (default: print it)");
    return [a] { return run_calibrate(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
