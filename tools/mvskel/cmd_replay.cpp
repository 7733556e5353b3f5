// `mvskel replay run.mcap`: publishes a recording's messages on their topics at their recorded
// times, so any node consumes it as if live (docs/recording.md).
#include <iostream>

#include "mvskel/network/record_replay.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string file;
  network::recording::ReplayOptions o;
};

int run(Args& a) {
  pipeline::nodes::install_stop_handlers();
  a.o.stop = [] { return pipeline::nodes::stop_requested(); };
  const network::recording::ReplaySummary s = network::recording::replay(a.file, a.o);
  for (const auto& [topic, n] : s.message_counts) std::cout << "  " << topic << ": " << n << "\n";
  std::cout << "replay: published " << s.messages << " messages of " << a.file << " on " << s.message_counts.size()
            << " topics in " << s.duration_s << " s\n";
  return pipeline::nodes::stop_requested() ? 130 : 0;
}

const cli::Registration reg{{"replay", "Publish a recording's messages on their topics at their recorded times",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("file", a->file, "The MCAP file (mvskel record's, or any ros2-profile CDR recording of these topics)")
        ->required()->check(CLI::ExistingFile);
    app.add_option("--speed", a->o.speed, "Recorded seconds per wall second")->check(cli::positive_number());
    app.add_option("--topics", a->o.topics, "Only these ROS topics, comma-separated (/mvskel/C0/skeletons,/mvskel/status)")
        ->delimiter(',');
    add_network_options(app, a->o.domain);
    app.add_option("--expect-readers", a->o.expect_readers, "Start once this many readers (summed over the replayed "
                   "topics) have matched, or --wait-s passed")->check(CLI::Range(0, 1024));
    app.add_option("--wait-s", a->o.wait_s, "How long to wait for the readers (s)")->check(cli::non_negative_number());
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
