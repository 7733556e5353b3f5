// `mvskel render scene.yaml -o DIR [--frames N] [--cameras a,b] [--gl auto|osmesa|egl] [--threads N]
// [--renderer-processes auto|never|always] [--files compact|fast] [--overwrite]`: renders a scene into a folder of
// colour, depth (EXR metres and 16-bit PNG millimetres), registered depth, label images,
// per-camera calibration (iai_kinect2 layout), the rig file and ground truth (JSON lines), with a
// manifest.
#include <iostream>
#include <string>
#include <vector>

#include "mvskel/core/io/iai_kinect2.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "mvskel/sim/io/recorder.hpp"
#include "mvskel/sim/render/gl_context.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/sim/simulator.hpp"
#include "interrupt.hpp"
#include "number_checks.hpp"
#include "progress.hpp"
#include "render_folder.hpp"
#include "renderer_options.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

// Kinect v2 QHD colour stream (half of 1920x1080).
constexpr int kQhdWidth_px = 960, kQhdHeight_px = 540;

struct RenderArgs {
  std::string scene;
  std::string out_dir;
  int frames = -1;
  std::vector<std::string> cameras;
  double duration_s = 0;
  bool jpeg = false;
  std::string files = "compact";
  RendererArgs renderer;
  int threads = 0;
  bool overwrite = false;
};

int run_render(const RenderArgs& a) {
  // SIGINT / SIGTERM end the run between captures, not in the middle of one (interrupt.hpp): the
  // capture being written is finished, frames.jsonl lists only complete frames, and the manifest
  // is not written, so the folder reads as an interrupted run that `mvskel detect` can still use.
  const StopAtSafePoint stop;
  // Everything that can refuse the scene runs before the folder is touched: the loader, and the
  // simulator's own set-up (the same one `mvskel check` runs).
  const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  sim::SimulatorOptions opts;
  opts.cameras = a.cameras;
  opts.max_frames_per_camera = a.frames;
  if (a.duration_s > 0) opts.duration_s = a.duration_s;
  opts.gl = a.renderer.gl_api();
  opts.threads = a.threads;
  opts.renderer_processes = a.renderer.processes();
  sim::Simulator simulator(scene, opts);
  // From here on, an error removes what this run wrote (render_folder.hpp).
  RenderFolder folder(a.out_dir, a.overwrite);

  std::vector<std::string> names;
  for (const auto& c : scene.cameras) names.push_back(c.name);
  // Per-camera calibration as the tracker would be handed it (tracker_rig: with any injected
  // calibration error), in iai_kinect2's layout, plus the world pose. iai_kinect2 files hold the
  // full-resolution colour intrinsics (readers scale them for QHD, as kinect2_bridge does), so a
  // QHD colour camera is written at twice its size; `mvskel detect` picks the scale from the
  // colour images. rig.yaml (tracker/rig_io.hpp) has names, poses and the colour intrinsics as
  // rendered, for `mvskel fuse --rig DIR/rig.yaml`.
  const core::CameraRig handed = scene.tracker_rig();
  for (const auto& cam : handed.cameras) {
    core::KinectCalibration files = cam.calib;
    if (files.colour.width_px == kQhdWidth_px && files.colour.height_px == kQhdHeight_px)
      files.colour = core::io::scale_to_resolution(files.colour, 2 * kQhdWidth_px, 2 * kQhdHeight_px);
    core::io::write_iai_kinect2(std::filesystem::path(a.out_dir) / cam.name / "calib", files);
  }
  core::io::write_rig_file(std::filesystem::path(a.out_dir) / "rig.yaml", handed);

  nlohmann::json info = {{"file", scene.path.string()}, {"seed", scene.seed}, {"duration_s", simulator.duration_s()},
                         {"people", scene.people.size()}, {"renderer", simulator.renderer_description()},
                         {"renderer_processes", simulator.renderer_processes()}};
  nlohmann::json poses = nlohmann::json::object();
  for (const auto& cam : handed.cameras) {
    const Eigen::Matrix4d m = cam.T_world_colour.matrix();
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    poses[cam.name] = rows;
  }
  info["T_world_colour"] = poses;

  sim::io::RecorderOptions ropts;
  ropts.jpeg_colour = a.jpeg;
  ropts.files = a.files == "fast" ? sim::io::FileEncoding::Fast : sim::io::FileEncoding::Compact;
  ropts.writer_threads = a.threads;
  sim::io::Recorder recorder(a.out_dir, names, info, ropts);
  cli::ProgressBar bar("render", simulator.capture_count(), "captures");
  sim::SimulatedCapture capture;
  while (stop.requested() == 0 && simulator.next(capture)) {
    recorder.write(std::move(capture));
    bar.update(simulator.delivered());
  }
  recorder.flush();  // the captures queued for the writers are finished, also when interrupted
  folder.keep();
  if (stop.requested() != 0) {
    std::cerr << "\ninterrupted after " << recorder.written() << " of " << simulator.capture_count()
              << " captures; " << a.out_dir << " holds only complete frames and no manifest\n";
    return 128 + stop.requested();
  }
  bar.finish();
  recorder.finish();
  std::cout << "rendered " << recorder.written() << " captures of " << scene.cameras.size() << " cameras into "
            << a.out_dir << " (manifest.json, frames.jsonl, ground_truth.jsonl, rig.yaml)\n";
  return 0;
}

const cli::Registration reg{{"render", "Render a scene into a folder of Kinect frames and ground truth",
  [](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<RenderArgs>();
    app.add_option("scene", args->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--out", args->out_dir, "Output folder")->required();
    app.add_option("--frames", args->frames, "Captures per camera (default: the whole duration)")->check(cli::positive_number());
    app.add_option("--cameras", args->cameras, "Only these cameras, comma-separated names")->delimiter(',');
    app.add_option("--duration", args->duration_s, "Override the scene's duration (s, at most 3600)")
        ->check(cli::scene_duration());
    app.add_flag("--jpeg", args->jpeg, "Colour as JPEG (quality 95) instead of PNG");
    app.add_option("--files", args->files,
                   "compact: every file zlib-compressed; fast: colour PNG uncompressed and depth EXR run-length "
                   "coded (less CPU, larger folders); both lossless")
        ->check(CLI::IsMember({"compact", "fast"}));
    add_renderer_options(app, args->renderer);
    app.add_option("--threads", args->threads,
                   "Simulator workers and file writers each (0: one per core; the output is the same for any)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--overwrite", args->overwrite,
                 "Render into a folder that holds an earlier render, removing that render's files first "
                 "(other files are kept)");
    return [args] { return run_render(*args); };
  }}};

}  // namespace
}  // namespace mvskel::cli
