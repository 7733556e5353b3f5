// `mvskel record -o run.mcap`: records the camera network's topics into an MCAP file
// (docs/recording.md).
#include <iostream>

#include "mvskel/core/error.hpp"
#include "mvskel/network/record_replay.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string scene, out;
  bool zstd = false;
  network::recording::RecordOptions o;
};

int run(Args& a) {
  pipeline::nodes::install_stop_handlers();
  if (!a.scene.empty())
    for (const core::RigCamera& c : sim::scene::load_scene(a.scene).tracker_rig().cameras) a.o.cameras.push_back(c.name);
  if (a.zstd) a.o.mcap.compression = network::mcap::Compression::Zstd;
  a.o.stop = [] { return pipeline::nodes::stop_requested(); };
  a.o.on_ready = [&a] { std::cout << "record: recording into " << a.out << std::endl; };
  const network::recording::RecordSummary s = network::recording::record(a.out, a.o);
  for (const auto& [topic, n] : s.message_counts) std::cout << "  " << topic << ": " << n << "\n";
  std::cout << "record: wrote " << a.out << ": " << s.messages << " messages on " << s.message_counts.size()
            << " topics in " << s.chunks << " chunks, " << s.bytes << " bytes, " << s.duration_s << " s ("
            << (s.sim_done ? "the sim node finished" : "stopped") << ")\n";
  return 0;
}

const cli::Registration reg{{"record", "Record the camera network's topics into an MCAP file (Foxglove, ROS 2)",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("-o,--out", a->out, "The MCAP file to write (renamed into place when the recording ends)")->required();
    app.add_option("--scene", a->scene, "Record the topics of this scene's cameras from the start (default: learn "
                   "the cameras from the nodes' statuses)")->check(CLI::ExistingFile);
    app.add_option("--cameras", a->o.cameras, "Or name the cameras, comma-separated")->delimiter(',');
    app.add_option("--topics", a->o.topics, "Only these ROS topics, comma-separated (/mvskel/tracks,/mvskel/C0/skeletons)")
        ->delimiter(',');
    add_network_options(app, a->o.domain);
    app.add_option("--after-done-s", a->o.after_done_s, "Once the sim node says done, stop after this long without "
                   "a message (s)")->check(cli::positive_number());
    app.add_option("--duration", a->o.max_duration_s, "Stop after this long (s; default: until SIGINT/SIGTERM or the "
                   "sim node is done)")->check(cli::positive_number());
    app.add_flag("--zstd", a->zstd, "Compress the chunks with Zstandard (Foxglove reads them; @mcap/core needs "
                 "@mcap/support for it)");
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
