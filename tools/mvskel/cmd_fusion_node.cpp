// `mvskel fusion-node scene.yaml`: the central fusion node of the camera network.
#include <iostream>
#include <optional>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/rig_file.hpp"
#include "mvskel/pipeline/nodes/fusion_node.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string scene, rig, settings, backend;
  pipeline::nodes::FusionNodeOptions o;
};

int run(const Args& a) {
  pipeline::nodes::install_stop_handlers();
  if (a.scene.empty() && a.rig.empty())
    throw core::InputError("mvskel fusion-node: give a scene file, or the cameras with --rig");
  std::optional<sim::scene::Scene> scene;
  if (!a.scene.empty()) scene = sim::scene::load_scene(a.scene);
  const core::CameraRig rig = a.rig.empty() ? scene->tracker_rig() : core::io::read_rig_file(a.rig);
  tracker::fusion::FusionSettings settings;
  if (!a.settings.empty()) settings = pipeline::load_fusion_settings(a.settings);
  else if (scene) settings = pipeline::fusion_settings(*scene, a.backend);
  const pipeline::nodes::FusionNodeSummary s = pipeline::nodes::run_fusion_node(rig, settings, a.o);
  std::cout << "fusion-node: " << s.stats.detections_applied << " detections applied ("
            << s.stats.detections_dropped_late << " late, " << s.rejected << " rejected), " << s.stats.tracks_created
            << " tracks created, " << s.outputs << " track outputs\n";
  return pipeline::nodes::stop_requested() ? 130 : 0;
}

const cli::Registration reg{{"fusion-node", "The fusion node of the camera network: skeletons of every camera in, tracks out",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("scene", a->scene, "Scene file (YAML): the rig the tracker is handed and its tracker: section")
        ->check(CLI::ExistingFile);
    app.add_option("--rig", a->rig, "Rig file instead of a scene (docs/formats.md)")->check(CLI::ExistingFile);
    app.add_option("--settings", a->settings, "YAML file with a 'tracker:' section (a scene file will do)")
        ->check(CLI::ExistingFile);
    app.add_option("--backend", a->backend,
                   "The detector backend the cameras run, whose fitted measurement noise is the default "
                   "(default: the scene's)");
    add_network_options(app, a->o.domain);
    app.add_flag("--lockstep", a->o.lockstep, "Acknowledge every detection (the lockstep sim node waits for it)");
    app.add_option("--rate-hz", a->o.rate_hz, "Also publish the tracks predicted to the current scene time at this "
                   "rate (wall clock); tracks always follow each applied detection")->check(cli::non_negative_number());
    app.add_option("--expect-readers", a->o.expect_readers, "Ready once the tracks have this many subscribers")
        ->check(CLI::Range(0, 64));
    app.add_option("--idle-s", a->o.idle_s, "Once the sim node is done, finish after this long without input (s)")
        ->check(cli::positive_number());
    app.add_option("--name", a->o.name, "Node name on rt/mvskel/status");
    app.add_option("--clock-tolerance-s", a->o.clock_tolerance_s, "A camera whose stamps run ahead of this node's "
                   "clock by more than this is re-stamped (s; default: half the late window)")->check(cli::non_negative_number());
    app.add_option("--clock-window-s", a->o.clock_window_s, "The span of arrivals a camera's clock offset is "
                   "estimated from (s)")->check(cli::positive_number());
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
