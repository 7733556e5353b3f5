// `mvskel sim-node scene.yaml`: the simulator as a set of live Kinects on the camera network.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/nodes/sim_node.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string scene;
  pipeline::nodes::SimNodeOptions o;
  std::string wait_for;
};

int run(Args& a) {
  pipeline::nodes::install_stop_handlers();
  const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  std::istringstream list(a.wait_for);
  for (std::string w; std::getline(list, w, ',');)
    if (!w.empty()) a.o.wait_for.push_back(w);
  if (a.o.lockstep && a.o.wait_for.empty()) {
    for (const auto& c : scene.cameras)
      if (a.o.cameras.empty() || std::find(a.o.cameras.begin(), a.o.cameras.end(), c.name) != a.o.cameras.end())
        a.o.wait_for.push_back("camera:" + c.name);
    a.o.wait_for.push_back("fusion");
  }
  const pipeline::nodes::SimNodeSummary s = pipeline::nodes::run_sim_node(scene, a.o);
  std::cout << "sim-node: " << s.captures << " captures in " << s.wall_s << " s (" << s.achieved_speed
            << " x real time)";
  if (!a.o.lockstep) std::cout << ", behind by up to " << s.max_lag_s << " s (mean " << s.mean_lag_s << " s) of scene time";
  std::cout << "\n";
  return pipeline::nodes::stop_requested() ? 130 : 0;
}

const cli::Registration reg{{"sim-node", "The simulator as live Kinects on the camera network (images, clock, ground truth)",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    add_network_options(app, a->o.domain);
    app.add_option("--speed", a->o.speed, "Scene seconds per wall second (1: real time); a renderer that cannot keep "
                   "up publishes late and says by how much")->check(cli::positive_number());
    app.add_flag("--lockstep", a->o.lockstep, "After each capture wait for the fusion node to take its detection "
                 "(deterministic: the network gives `mvskel bench`'s tracks)");
    app.add_option("--cameras", a->o.cameras, "Only these cameras, comma-separated names")->delimiter(',');
    app.add_option("--duration", a->o.duration_s, "Override the scene's duration (s)")->check(cli::positive_number());
    app.add_flag("--frame-truth", a->o.frame_truth, "Also publish each camera's frame truth with label images "
                 "(for camera nodes running the simulated detector)");
    app.add_option("--wait-for", a->wait_for, "Nodes to wait for before the first capture, comma-separated: "
                   "camera:NAME, fusion, monitor (lockstep default: every camera and the fusion node)");
    app.add_option("--wait-s", a->o.wait_s, "How long to wait for them (s)")->check(cli::positive_number());
    app.add_option("--ack-timeout-s", a->o.ack_timeout_s, "Lockstep: how long one capture may take (s)")
        ->check(cli::positive_number());
    app.add_option("--name", a->o.name, "Node name on rt/mvskel/status");
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
