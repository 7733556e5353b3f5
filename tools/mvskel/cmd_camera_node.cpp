// `mvskel camera-node scene.yaml --camera NAME`: one camera's detector on the camera network.
#include <iostream>

#include "mvskel/pipeline/nodes/camera_node.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string scene;
  pipeline::nodes::CameraNodeOptions o;
};

int run(const Args& a) {
  pipeline::nodes::install_stop_handlers();
  const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  const pipeline::nodes::CameraNodeSummary s = pipeline::nodes::run_camera_node(scene, a.o);
  std::cout << "camera-node " << a.o.camera << ": " << s.detections << " detections of " << s.captures
            << " captures, " << s.dropped << " dropped, " << s.rejected << " rejected, detect " << s.detect_ms_mean
            << " ms mean" << (s.link_lost ? ", " + std::to_string(s.link_lost) + " lost on the link" : "") << "\n";
  return pipeline::nodes::stop_requested() ? 130 : 0;
}

const cli::Registration reg{{"camera-node", "One camera's detector on the camera network: images in, skeletons out",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("scene", a->scene, "Scene file (YAML): the camera's calibration and the detector: section")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--camera", a->o.camera, "The camera this node serves (its name in the scene)")->required();
    add_network_options(app, a->o.domain);
    app.add_option("--backend", a->o.backend, "Override the detector backend: simulated, cnn, movenet, posenet, openpose")
        ->check(CLI::IsMember({"simulated", "cnn", "movenet", "posenet", "openpose"}));
    app.add_flag("--lockstep", a->o.lockstep, "Process every capture in order (no dropping of old ones)");
    app.add_option("--expect-readers", a->o.expect_readers, "Ready once the skeletons have this many subscribers")
        ->check(CLI::Range(0, 64));
    app.add_option("--source", a->o.source, "Play this camera's captures as if live, instead of subscribing to "
                   "images: a rendered folder (mvskel render) or an MCAP recording (run.mcap: mvskel record, "
                   "launch --record)")->check(CLI::ExistingPath);
    app.add_option("--speed", a->o.speed, "Scene seconds per wall second: the pace of --source (0: as fast as it "
                   "can), and of a paced simulator, to time the faults below")->check(cli::non_negative_number());
    app.add_option("--name", a->o.name, "Node name on rt/mvskel/status (default camera-NAME)");
    pipeline::nodes::CameraFaults& f = a->o.faults;
    auto* faults = app.add_option_group("Faults", "Injected into this camera's clock and link, to test the network "
                                        "(docs/network.md); times in scene seconds");
    faults->add_option("--clock-offset-s", f.clock_offset_s, "This PC's clock is off by this much (+: ahead)");
    faults->add_option("--clock-jump-s", f.clock_jump_s, "This PC's clock jumps by this much ...");
    faults->add_option("--clock-jump-at-s", f.clock_jump_at_s, "... from the capture at this scene time on")
        ->check(cli::non_negative_number());
    faults->add_option("--drop-probability", f.drop_probability, "Skeleton messages lost on the link")
        ->check(CLI::Range(0.0, 1.0));
    faults->add_option("--extra-latency-s", f.extra_latency_s, "Every skeleton message delayed by this")
        ->check(cli::non_negative_number());
    faults->add_option("--latency-jitter-s", f.latency_jitter_s, "Plus a uniform delay in [0, this): above a frame "
                       "period, messages reorder")->check(cli::non_negative_number());
    faults->add_option("--processing-s", f.processing_s, "The detector takes at least this long per capture (a "
                       "slower PC)")->check(cli::non_negative_number());
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
