// `mvskel detect DIR [-o detections.jsonl] [--backend simulated|cnn] [--scene scene.yaml]`: runs
// one detector per camera (section III-B: 2D backend + lifting) over a folder written by
// `mvskel render` and writes one Detection line per capture, in capture order (docs/formats.md).
//
// The colour intrinsics come from --scene (its tracker rig, i.e. the calibration the tracker is
// handed) or else from DIR/<camera>/calib (iai_kinect2, full-resolution files read at the colour
// images' resolution). The simulated backend imitates a detector from the ground truth, so it
// reads DIR/ground_truth.jsonl and the colour label images; the CNN backends read only the images.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/pipeline/detectors.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/io/recorder.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/detector/detector_settings.hpp"
#include "progress.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {
namespace fs = std::filesystem;

struct DetectArgs {
  std::string dir, output, backend, scene;
};

// The manifest is optional (an interrupted render has none, and its frames are still complete);
// when present it gives the camera names in index order and the scene's seed.
struct ManifestInfo {
  std::vector<std::string> cameras;
  std::optional<std::uint64_t> seed;
  std::string scene_file;
};

ManifestInfo read_manifest(const fs::path& dir) {
  ManifestInfo info;
  const fs::path file = dir / "manifest.json";
  std::ifstream in(file);
  if (!in) return info;
  try {
    const auto j = nlohmann::json::parse(in);
    info.cameras = j.at("cameras").get<std::vector<std::string>>();
    if (j.contains("scene")) {
      const auto& s = j["scene"];
      if (s.contains("seed")) info.seed = s["seed"].get<std::uint64_t>();
      if (s.contains("file")) info.scene_file = s["file"].get<std::string>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError({file.string(), 0, 0}, std::string("bad manifest: ") + e.what());
  }
  return info;
}

// Camera names by index: the manifest's, or those of frames.jsonl; every entry must agree.
std::vector<std::string> camera_names(const std::vector<sim::io::RecordedCaptureEntry>& entries,
                                      const ManifestInfo& manifest, const fs::path& dir) {
  std::vector<std::string> names = manifest.cameras;
  const std::string index = (dir / "frames.jsonl").string();
  for (const auto& e : entries) {
    if (e.camera_index < 0) throw core::InputError({index, 0, 0}, "negative camera_index");
    const auto i = static_cast<std::size_t>(e.camera_index);
    if (manifest.cameras.empty() && i >= names.size()) names.resize(i + 1);
    if (i >= names.size())
      throw core::InputError({index, 0, 0}, "camera_index " + std::to_string(i) + " but manifest.json lists " +
                                                  std::to_string(names.size()) + " cameras");
    if (names[i].empty()) names[i] = e.camera_name;
    if (names[i] != e.camera_name)
      throw core::InputError({index, 0, 0}, "camera_index " + std::to_string(i) + " is named both '" + names[i] +
                                                  "' and '" + e.camera_name + "'");
  }
  return names;
}

// iai_kinect2 files hold full-resolution intrinsics; a 960x540 colour stream is kinect2_bridge's
// QHD (intrinsics scaled), 1920x1080 its full resolution; other sizes have no iai_kinect2 reading.
core::KinectCalibration read_folder_calibration(const fs::path& calib_dir, const fs::path& sample_colour) {
  const cv::Mat img = cv::imread(sample_colour.string(), cv::IMREAD_UNCHANGED);
  if (img.empty()) throw core::InputError({sample_colour.string(), 0, 0}, "cannot decode image");
  core::io::IaiKinect2ReadOptions options;
  if (img.cols == 1920 && img.rows == 1080) options.colour_resolution = core::ColourResolution::Full1080p;
  else if (img.cols == 960 && img.rows == 540) options.colour_resolution = core::ColourResolution::QHD540p;
  else
    throw core::InputError({sample_colour.string(), 0, 0},
                             "colour image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                 ", which is neither Kinect v2 1920x1080 nor QHD 960x540: give the intrinsics "
                                 "with --scene");
  return core::io::read_iai_kinect2(calib_dir, options);
}

int run_detect(const DetectArgs& a) {
  const fs::path dir = a.dir;
  if (!fs::is_directory(dir))
    throw core::InputError({dir.string(), 0, 0}, "no such folder (a folder written by mvskel render)");
  const std::vector<sim::io::RecordedCaptureEntry> entries = sim::io::read_frame_index(dir);
  if (entries.empty()) throw core::InputError({(dir / "frames.jsonl").string(), 0, 0}, "lists no captures");
  const ManifestInfo manifest = read_manifest(dir);
  const std::vector<std::string> names = camera_names(entries, manifest, dir);

  // Rig and settings.
  core::CameraRig rig;
  tracker::detector::DetectorSettings settings;
  std::uint64_t seed = manifest.seed.value_or(1);
  std::string settings_file = a.scene;
  if (!a.scene.empty()) {
    const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
    rig = scene.tracker_rig();
    settings = pipeline::detector_settings(scene);
    seed = scene.seed;
    if (rig.cameras.size() != names.size())
      throw core::InputError({a.scene, 0, 0}, "has " + std::to_string(rig.cameras.size()) + " cameras but the folder " +
                                            dir.string() + " was rendered with " + std::to_string(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i)
      if (rig.cameras[i].name != names[i])
        throw core::InputError({a.scene, 0, 0}, "camera " + std::to_string(i) + " is '" + rig.cameras[i].name +
                                              "' but the folder's is '" + names[i] + "'");
  } else {
    std::map<int, fs::path> sample;  // one colour image per camera gives its resolution
    for (const auto& e : entries) sample.emplace(e.camera_index, e.colour);
    for (std::size_t i = 0; i < names.size(); ++i) {
      core::RigCamera cam;
      cam.name = names[i];
      const auto it = sample.find(static_cast<int>(i));
      // A camera without captures needs no detector, but make_detectors builds one per rig camera.
      cam.calib =
          it == sample.end() ? core::kinect_v2_preset() : read_folder_calibration(dir / names[i] / "calib", it->second);
      rig.cameras.push_back(cam);
    }
  }
  if (!a.backend.empty()) settings.backend = a.backend;
  const bool simulated = settings.backend == "simulated";
  // The simulated backend reads each capture's ground truth (ground_truth.jsonl) from this slot.
  tracker::detector::TruthSlot truth_slot;
  std::vector<std::unique_ptr<tracker::detector::Detector>> detectors =
      pipeline::make_detectors(settings, rig, seed, settings_file, truth_slot.source());
  std::optional<sim::io::RecordedTruthReader> truth_reader;
  if (simulated) truth_reader.emplace(dir);

  const fs::path output = a.output.empty() ? dir / "detections.jsonl" : fs::path(a.output);
  core::io::AtomicLineWriter out(output);
  cli::ProgressBar bar("detect", entries.size());
  std::size_t skeletons = 0, done = 0;
  for (const auto& e : entries) {
    const core::RgbdFrame frame = sim::io::load_recorded_frame(e);
    std::optional<core::FrameTruth> truth;
    if (truth_reader) truth = truth_reader->next(e);
    truth_slot.post(truth ? &*truth : nullptr);
    const core::Detection d = detectors[static_cast<std::size_t>(e.camera_index)]->detect(frame);
    skeletons += d.skeletons.size();
    out.write_line(core::io::format_detection_line(d));
    bar.update(++done);
  }
  bar.finish();
  out.commit();
  std::cout << "detected " << skeletons << " skeletons in " << entries.size() << " captures of " << names.size()
            << " cameras (backend " << settings.backend << ") -> " << output.string() << "\n";
  return 0;
}

const cli::Registration reg{{"detect", "Run a detector backend over a rendered folder -> detections (JSON lines)",
  [](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<DetectArgs>();
    app.add_option("dir", args->dir, "Folder written by `mvskel render`")->required();
    app.add_option("-o,--output", args->output, "Detections file to write (default: DIR/detections.jsonl)");
    app.add_option("--backend", args->backend, "2D pose backend (default: the scene's, else simulated)")
        ->check(CLI::IsMember({"simulated", "cnn", "movenet", "posenet", "openpose"}));
    app.add_option("--scene", args->scene,
                   "Scene file: the tracker's camera calibration and the `detector:` settings "
                   "(default: DIR/<camera>/calib, simulated openpose_like)");
    return [args] { return run_detect(*args); };
  }}};

}  // namespace
}  // namespace mvskel::cli
