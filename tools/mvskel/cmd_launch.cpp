// `mvskel launch scene.yaml [-o DIR]`: the whole camera network on this machine, scored.
#include <unistd.h>

#include <iostream>
#include <sstream>

#include "mvskel/pipeline/bench_report.hpp"
#include "mvskel/pipeline/nodes/launch.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/sim/scene/scene_loader.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"
#include "subcommand.hpp"

namespace mvskel::cli {
namespace {

struct Args {
  std::string scene, out_dir;
  double duration_s = 0;
  std::string backend;
  std::vector<std::string> cameras, faults;
  pipeline::nodes::LaunchOptions o;
};

std::filesystem::path this_program() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("launch: cannot find the mvskel program (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

// The network's own figures, for the terminal.
std::string network_summary(const nlohmann::json& net) {
  std::ostringstream out;
  const nlohmann::json& l = net["latency_capture_to_track_ms"];
  out << "network (" << net.value("mode", "") << "): capture->track latency p50 " << l.value("p50", 0.0) << " ms, p99 "
      << l.value("p99", 0.0) << " ms, max " << l.value("max", 0.0) << " ms (wall clock); " << net.value("track_messages_per_s", 0.0)
      << " track messages/s\n";
  for (const auto& [name, n] : net["nodes"].items())
    out << "  " << name << ": cpu " << n.value("cpu_s", 0.0) << " s, rss " << n.value("rss_mb", 0.0) << " MB, dropped "
        << n.value("dropped", 0) << ", rejected " << n.value("rejected", 0)
        << (n.contains("max_lag_s") ? ", behind by up to " + std::to_string(n.value("max_lag_s", 0.0)) + " s" : "") << "\n";
  const auto quantiles = [](const nlohmann::json& q) {
    std::ostringstream s;
    s << "p50 " << q.value("p50", 0.0) << " ms, p99 " << q.value("p99", 0.0) << " ms, max " << q.value("max", 0.0) << " ms";
    return s.str();
  };
  for (const auto& [name, n] : net["nodes"].items())
    if (n.contains("handling_ms")) {
      out << "  " << name << ": receive->publish " << quantiles(n["handling_ms"]) << "; "
          << n.value("skeleton_messages_per_s", 0.0) << " skeleton messages/s; released by the "
          << n.value("release", "") << " (" << n.value("clock", "") << " clock)\n";
      if (n.contains("input_ms"))
        out << "  " << name << ": capture->arrival " << quantiles(n["input_ms"]) << "; arrival->release "
            << quantiles(n["hold_ms"]) << "; capture->release " << quantiles(n["release_ms"]) << "\n";
    }
  if (net.contains("latency_beyond_late_window_ms"))
    out << "  beyond the late window (" << net.value("late_window_wall_ms", 0.0) << " ms of wall clock at this speed): p50 "
        << net["latency_beyond_late_window_ms"].value("p50", 0.0) << " ms, p99 "
        << net["latency_beyond_late_window_ms"].value("p99", 0.0) << " ms\n";
  nlohmann::json fused = nlohmann::json::object();
  for (const auto& [name, n] : net["nodes"].items())
    if (n.value("role", "") == "fusion") fused = n.value("cameras", nlohmann::json::object());
  for (const auto& [name, c] : net["cameras"].items()) {
    out << "  " << name << ": " << c.value("skeletons", 0) << " skeletons, " << c.value("captures_missing", 0)
        << " captures missing, longest gap " << c.value("longest_gap_s", 0.0) << " s";
    if (fused.contains(name)) {
      const nlohmann::json& f = fused[name];
      out << "; fused " << f.value("applied", 0) << ", late " << f.value("dropped_late", 0) << ", reordered "
          << f.value("reordered", 0) << ", re-stamped " << f.value("clock_corrected", 0) << ", clock ahead "
          << f.value("clock_ahead_s", 0.0) << " s";
    }
    out << "\n";
  }
  if (net.contains("recording"))
    out << "  recorded " << net["recording"].value("messages", 0) << " messages on " << net["recording"].value("topics", 0)
        << " topics into " << net["recording"].value("file", "") << "\n";
  for (const nlohmann::json& x : net["restarts"]) {
    const auto secs = [&](const char* key) {
      return x.contains(key) && x[key].is_number() ? std::to_string(x[key].get<double>()) + " s" : std::string("never");
    };
    out << "  " << x.value("node", "") << " killed at " << x.value("killed_at_scene_s", 0.0) << " s (scene): restarted after "
        << secs("restarted_after_s") << ", output again " << secs("first_output_after_restart_s") << " later";
    if (x.contains("everyone_tracked_after_s")) out << ", everyone tracked " << secs("everyone_tracked_after_s") << " (scene) after its first tracks";
    out << "\n";
  }
  return out.str();
}

int run(Args& a) {
  pipeline::nodes::install_stop_handlers();
  const sim::scene::Scene scene = sim::scene::load_scene(a.scene);
  if (a.duration_s > 0) a.o.bench.duration_s = a.duration_s;
  a.o.bench.backend = a.backend;
  a.o.bench.cameras = a.cameras;
  for (const std::string& f : a.faults) pipeline::nodes::add_fault(a.o.faults, f);
  if (!a.out_dir.empty() && a.o.log_dir.empty()) a.o.log_dir = std::filesystem::path(a.out_dir) / "logs";
  const pipeline::BenchResult r = pipeline::nodes::run_launch(scene, a.scene, a.o, this_program());
  std::cout << pipeline::bench_summary(r) << network_summary(r.info["network"]);
  if (!a.out_dir.empty()) {
    const pipeline::BenchReportFiles report = pipeline::write_bench_report(a.out_dir, r);
    std::cout << "report: " << report.markdown.string() << "\n";
    if (report.html) std::cout << "report.html: " << report.html->string() << "\n";
  }
  return 0;
}

const cli::Registration reg{{"launch", "Run the camera network on this machine (sim node, a camera node per camera, "
                             "the fusion node) and score it",
  [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<Args>();
    app.add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
    app.add_option("-o,--out", a->out_dir, "Write the report (as mvskel bench's, plus the network's figures) and the "
                   "nodes' logs into this folder");
    add_network_options(app, a->o.domain);
    a->o.domain.loopback_only = true;
    app.add_flag("!--lan", a->o.domain.loopback_only, "Use the network interfaces DDS would (default: loopback only)");
    app.add_flag("--lockstep", a->o.lockstep, "Deterministic: one capture at a time, giving mvskel bench's tracks");
    app.add_option("--speed", a->o.speed, "Paced: scene seconds per wall second")->check(cli::positive_number());
    app.add_option("--rate-hz", a->o.fusion_rate_hz, "Fusion node's timed track outputs per second (besides one per "
                   "applied detection)")->check(cli::non_negative_number());
    app.add_option("--duration", a->duration_s, "Override the scene's duration (s)")->check(cli::positive_number());
    app.add_option("--backend", a->backend, "Override the detector backend: simulated, cnn, movenet, posenet, openpose")
        ->check(CLI::IsMember({"simulated", "cnn", "movenet", "posenet", "openpose"}));
    app.add_option("--cameras", a->cameras, "Only these cameras, comma-separated names")->delimiter(',');
    app.add_option("--record", a->o.record_path, "Record every topic of the run into this MCAP file "
                   "(docs/recording.md)");
    app.add_flag("--detections-only", a->o.detections_only, "No rendering and no camera nodes: the sim node "
                 "publishes every camera's skeletons from the truth (for many cameras; sim-node --help)");
    app.add_option("--fault", a->faults, "Inject a fault (repeatable): clock:CAM=OFFSET_S, clock:CAM=JUMP_S@T_S, "
                   "loss:CAM=P, delay:CAM=S, jitter:CAM=S, slow:CAM=S, kill:NODE@T_S[+R_S] (docs/network.md)");
    app.add_option("--start-timeout-s", a->o.start_timeout_s, "How long the nodes may take to come up (s)")
        ->check(cli::positive_number());
    return [a] { return run(*a); };
  }}};

}  // namespace
}  // namespace mvskel::cli
