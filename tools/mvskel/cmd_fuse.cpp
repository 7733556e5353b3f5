// `mvskel fuse`: the fusion node on a file of detections (docs/formats.md) -> a file of tracks.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "number_checks.hpp"
#include "stamp_screen.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Options {
  std::string detections, rig, settings, scene, output;
  double rate_hz = 0.0;
  bool validated_only = false;
};

int run(const Options& o) {
  // --scene: the rig the tracker is handed (with any injected calibration error) and the scene's
  // `tracker:` section; --rig and --settings, when also given, take precedence over it.
  std::optional<sim::scene::Scene> scene;
  if (!o.scene.empty()) scene = sim::scene::load_scene(o.scene);
  if (o.rig.empty() && !scene) throw core::InputError("mvskel fuse: give the cameras with --rig or --scene");
  const core::CameraRig rig = o.rig.empty() ? scene->tracker_rig() : core::io::read_rig_file(o.rig);
  const std::string rig_source = o.rig.empty() ? o.scene : o.rig;
  tracker::fusion::FusionSettings settings;
  if (!o.settings.empty()) settings = pipeline::load_fusion_settings(o.settings);
  else if (scene) settings = pipeline::fusion_settings(*scene);
  tracker::fusion::Fusion fusion(rig, settings);
  core::io::AtomicLineWriter out(o.output);
  std::vector<core::TrackEstimate> tracks;
  std::uint64_t lines = 0;
  const auto write = [&](double t, int camera, std::uint64_t frame) {
    fusion.tracks_at(t, tracks);
    if (o.validated_only) std::erase_if(tracks, [](const core::TrackEstimate& e) { return !e.validated; });
    out.write_line(core::io::format_track_line({t, camera, frame, tracks}));
    ++lines;
  };

  // Grid output (--rate-hz): the tracks at t = k / rate, each written once every detection with a
  // stamp up to t has been applied.
  double next_grid = std::numeric_limits<double>::quiet_NaN(), last_applied = -std::numeric_limits<double>::infinity();
  const auto emit_grid_before = [&](double stamp) {
    if (std::isnan(next_grid)) next_grid = std::ceil(stamp * o.rate_hz) / o.rate_hz;
    for (; next_grid < stamp; next_grid = (std::round(next_grid * o.rate_hz) + 1.0) / o.rate_hz) write(next_grid, -1, 0);
  };
  tracker::fusion::FusionHooks hooks;
  if (o.rate_hz > 0.0) {
    hooks.before_apply = emit_grid_before;
    hooks.after_apply = [&](const tracker::fusion::FusionUpdate& u) { last_applied = u.detection->stamp_s; };
  } else {
    hooks.after_apply = [&](const tracker::fusion::FusionUpdate& u) {
      write(u.detection->stamp_s, u.detection->camera_index, u.detection->frame_index);
    };
  }
  fusion.set_hooks(hooks);

  // Stamps far ahead of the stream are quarantined before they reach the node (stamp_screen.hpp);
  // the window spans a few frames of every camera.
  StampScreen screen(std::max<std::size_t>(9, 4 * rig.cameras.size() + 1), settings.late_window_s,
                     [&](const core::Detection& d) { fusion.push(d); });
  core::io::for_each_detection(o.detections, [&](core::Detection&& d, const core::SourceMark& where) {
    if (d.camera_index >= static_cast<int>(rig.cameras.size()))
      throw core::InputError(where, "camera_index " + std::to_string(d.camera_index) + " is not in the rig " +
                                        rig_source + " (" + std::to_string(rig.cameras.size()) + " cameras)");
    const std::string& expected = rig.cameras[static_cast<std::size_t>(d.camera_index)].name;
    if (!d.camera_name.empty() && d.camera_name != expected)
      throw core::InputError(where, "camera_name '" + d.camera_name + "' but the rig's camera " +
                                  std::to_string(d.camera_index) + " is '" + expected + "'");
    screen.push(std::move(d), where);
  });
  screen.flush();
  fusion.flush();
  if (o.rate_hz > 0.0 && std::isfinite(last_applied))
    emit_grid_before(std::nextafter(last_applied, std::numeric_limits<double>::infinity()));
  out.commit();

  for (const auto& [camera, q] : screen.quarantined())
    std::cerr << fmt::format("mvskel fuse: camera {} ({}): {} detection{} quarantined, stamped more than {:g} s "
                             "(late_window_s) ahead of the stream; the first at {}: stamp {:g} s, the stream at {:g} s\n",
                             camera, rig.cameras[static_cast<std::size_t>(camera)].name, q.count, q.count == 1 ? "" : "s",
                             settings.late_window_s, core::to_string(q.first), q.first_stamp_s, q.stream_stamp_s);
  const tracker::fusion::FusionStats& s = fusion.stats();
  std::cerr << "mvskel fuse: " << s.detections_applied << " detections applied, " << s.detections_dropped_late
            << " dropped as late, " << screen.quarantined_total() << " quarantined; " << s.tracks_created << " tracks created, " << s.tracks_removed << " removed, "
            << s.tracks_refused_full << " refused (track set full); " << s.skeletons_associated << "/"
            << s.skeletons_received << " skeletons associated; " << lines << " lines written to " << o.output << "\n";
  return 0;
}

const cli::Registration reg{{"fuse", "Fuse detections (JSON lines) from N cameras into tracks (JSON lines)",
  [](CLI::App& app) -> std::function<int()> {
    auto o = std::make_shared<Options>();
    app.add_option("detections", o->detections, "Detections file (JSON lines, docs/formats.md)")->required()->check(CLI::ExistingFile);
    app.add_option("--rig,--calib", o->rig, "Rig file (the calibration of the network): cameras with name and T_world_colour (OpenCV YAML, docs/formats.md)")
        ->check(CLI::ExistingFile);
    app.add_option("--scene", o->scene, "Scene file: the tracker's rig and its `tracker:` settings (instead of --rig)");
    app.add_option("--settings", o->settings, "YAML file with a 'tracker:' section (a scene file will do)")->check(CLI::ExistingFile);
    app.add_option("-o,--output", o->output, "Tracks file to write (JSON lines)")->required();
    app.add_option("--rate-hz", o->rate_hz, "Write tracks on a fixed time grid instead of after every detection (at most 1000 Hz)")
        ->check(cli::non_negative_at_most(1000.0, "ten times a Kinect v2's frame rate"));
    app.add_flag("--validated-only", o->validated_only, "Leave out tracks not yet validated");
    return [o] { return run(*o); };
  }}};

}  // namespace
}  // namespace mvskel::cli
