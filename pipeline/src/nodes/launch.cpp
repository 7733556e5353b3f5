#include "mvskel/pipeline/nodes/launch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <optional>
#include <thread>
#include <utility>

#include <sys/wait.h>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/record_replay.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "mvskel/pipeline/nodes/monitor.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/scene_settings.hpp"

namespace mvskel::pipeline::nodes {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Child {
  std::string name;
  std::vector<std::string> argv;
  fs::path log;
  pid_t pid = -1;
  bool exited = false;
  int status = 0;
  int restarts = 0;
};

// `launch --record`: the recorder in a thread of this process, subscribed before any node starts,
// stopped (and its file closed) once every node has exited, or when the run fails.
class RecordingThread {
 public:
  RecordingThread(const fs::path& out, network::recording::RecordOptions options) {
    options.stop = [this] { return stop_.load(); };
    options.on_ready = [this] { ready_ = true; };
    thread_ = std::thread([this, out, options] {
      try {
        summary_ = network::recording::record(out, options);
      } catch (...) {
        error_ = std::current_exception();
      }
      ready_ = true;
    });
    while (!ready_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (error_) std::rethrow_exception(error_);
  }
  ~RecordingThread() {  // on a failed run: the file is closed, an error of the recorder's is dropped
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // Stops the recorder and returns what it wrote; rethrows its error.
  const network::recording::RecordSummary& finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return summary_;
  }

 private:
  std::atomic<bool> stop_{false}, ready_{false};
  std::thread thread_;
  std::exception_ptr error_;
  network::recording::RecordSummary summary_;
};

// A kill fault as the supervisor carries it out.
struct PendingKill {
  NodeKill kill;
  bool killed = false, restarted = false;
  Clock::time_point restart_at{};
};

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

// Reaps children that have exited; returns the first that failed, if any.
const Child* reap(std::vector<Child>& children) {
  const Child* failed = nullptr;
  for (Child& c : children) {
    if (c.exited) continue;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.exited = true;
      c.status = status;
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0) && !failed) failed = &c;
    }
  }
  return failed;
}

// Stops every child still running: SIGTERM (each node finishes what it holds and exits), then
// SIGKILL after `grace`.
void stop_all(std::vector<Child>& children, std::chrono::milliseconds grace) {
  for (Child& c : children)
    if (!c.exited) ::kill(c.pid, SIGTERM);
  const auto deadline = Clock::now() + grace;
  for (;;) {
    reap(children);
    bool running = false;
    for (const Child& c : children) running = running || !c.exited;
    if (!running) return;
    if (Clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (Child& c : children)
    if (!c.exited) {
      ::kill(c.pid, SIGKILL);
      waitpid(c.pid, &c.status, 0);
      c.exited = true;
    }
}

}  // namespace

BenchResult run_launch(const sim::scene::Scene& scene, const fs::path& scene_file, const LaunchOptions& o,
                       const fs::path& program) {
  const std::string backend = o.bench.backend.empty() ? detector_settings(scene).backend : o.bench.backend;
  std::vector<std::string> cameras = o.bench.cameras;
  if (cameras.empty())
    for (const auto& c : scene.cameras) cameras.push_back(c.name);
  const auto used = [&](const std::string& camera) {
    return std::find(cameras.begin(), cameras.end(), camera) != cameras.end();
  };
  if (o.detections_only && !o.faults.cameras.empty())
    throw core::InputError("launch: camera faults need camera nodes; --detections-only starts none");
  for (const auto& [camera, f] : o.faults.cameras)
    if (!used(camera)) throw core::InputError("launch: --fault names camera '" + camera + "', which this run does not use");
  for (const NodeKill& k : o.faults.kills)
    if (k.node != "fusion" && (o.detections_only || !used(k.node.substr(7))))
      throw core::InputError("launch: --fault kills node '" + k.node + "', which this run does not start");
  if (o.lockstep && o.faults.needs_pacing())
    throw core::InputError("launch: kills, link faults and slow cameras need a paced run (--speed), not --lockstep: "
                           "in lockstep the simulator waits for every capture to go through");
  std::optional<RecordingThread> recorder;
  if (!o.record_path.empty()) {
    network::recording::RecordOptions ro;
    ro.domain = o.domain;
    ro.cameras = cameras;
    recorder.emplace(o.record_path, ro);
  }
  const fs::path log_dir = o.log_dir.empty() ? fs::temp_directory_path() / ("mvskel-launch-" + std::to_string(::getpid()))
                                             : o.log_dir;
  fs::create_directories(log_dir);

  // The monitor's readers go up before any node starts, so nothing is sent before it listens.
  Monitor monitor(scene, o.bench, backend, o.domain);
  std::vector<std::string> common = {scene_file.string(), "--domain", std::to_string(o.domain.domain_id)};
  if (o.domain.loopback_only) common.push_back("--loopback");
  if (o.lockstep) common.push_back("--lockstep");
  std::vector<Child> children;
  const auto start = [&](const std::string& name, const std::string& command, std::vector<std::string> args) {
    std::vector<std::string> argv = {program.string(), command};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), args.begin(), args.end());
    Child c{name, argv, log_dir / (name + ".log")};
    c.pid = spawn_logged(argv, c.log);
    children.push_back(c);
  };
  const auto duration = [&]() -> std::vector<std::string> {
    if (!o.bench.duration_s) return {};
    return {"--duration", std::to_string(*o.bench.duration_s)};
  };

  std::vector<std::string> fusion_args = {"--expect-readers", "1", "--backend", backend};
  if (o.fusion_rate_hz > 0) fusion_args.insert(fusion_args.end(), {"--rate-hz", std::to_string(o.fusion_rate_hz)});
  start("fusion", "fusion-node", fusion_args);
  std::string wait_for;
  for (const std::string& cam : o.detections_only ? std::vector<std::string>{} : cameras) {
    std::vector<std::string> args = {"--camera", cam, "--backend", backend, "--expect-readers", "2"};
    if (!o.lockstep) args.insert(args.end(), {"--speed", std::to_string(o.speed)});
    if (const auto f = o.faults.cameras.find(cam); f != o.faults.cameras.end())
      for (const std::string& a : camera_node_args(f->second)) args.push_back(a);
    start("camera-" + cam, "camera-node", args);
    wait_for += "camera:" + cam + ",";
  }
  wait_for += "fusion,monitor";
  std::vector<std::string> sim_args = {"--wait-for", wait_for, "--wait-s", std::to_string(o.start_timeout_s),
                                       "--ack-timeout-s", std::to_string(o.ack_timeout_s)};
  if (!o.lockstep) sim_args.insert(sim_args.end(), {"--speed", std::to_string(o.speed)});
  if (o.detections_only)
    sim_args.push_back("--detections-only");
  else if (backend == "simulated")
    sim_args.push_back("--frame-truth");
  if (!o.bench.cameras.empty()) {
    std::string list;
    for (const std::string& c : o.bench.cameras) list += (list.empty() ? "" : ",") + c;
    sim_args.insert(sim_args.end(), {"--cameras", list});
  }
  for (const std::string& a : duration()) sim_args.push_back(a);
  start("sim", "sim-node", sim_args);

  const auto fail = [&](const std::string& why) {
    stop_all(children, std::chrono::milliseconds(3000));
    throw core::InputError("launch: " + why);
  };
  std::vector<PendingKill> kills;
  for (const NodeKill& k : o.faults.kills) kills.push_back({k});
  // Carries out the kill faults: SIGKILL at the scene time, the same command again after the delay.
  const auto inject = [&] {
    for (PendingKill& k : kills) {
      const auto child = std::find_if(children.begin(), children.end(), [&](const Child& c) { return c.name == k.kill.node; });
      if (child == children.end()) continue;
      if (!k.killed && monitor.scene_time_s() >= k.kill.at_s && !child->exited) {
        ::kill(child->pid, SIGKILL);
        waitpid(child->pid, &child->status, 0);
        child->exited = true;
        k.killed = true;
        k.restart_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(k.kill.restart_after_s));
        monitor.note_kill(k.kill.node, network::wall_clock_s());
      } else if (k.killed && !k.restarted && Clock::now() >= k.restart_at) {
        ++child->restarts;
        child->log = log_dir / (child->name + ".restart" + std::to_string(child->restarts) + ".log");
        child->pid = spawn_logged(child->argv, child->log);
        child->exited = false;
        child->status = 0;
        k.restarted = true;
        monitor.note_restart(k.kill.node, network::wall_clock_s());
      }
    }
  };
  const auto deadline_start = Clock::now() + std::chrono::duration<double>(o.start_timeout_s + 10.0);
  while (!monitor.finished()) {
    monitor.poll(std::chrono::milliseconds(50));
    inject();
    if (const Child* c = reap(children))
      fail("node " + c->name + " " + describe_exit(c->status) + " (log: " + c->log.string() + ")");
    if (const auto f = monitor.board().failed()) fail("node " + f->node + " failed: " + f->detail);
    if (stop_requested()) fail("interrupted");
    if (!monitor.board().ready("sim") && !monitor.board().done("sim") && Clock::now() > deadline_start)
      fail("the sim node did not start within " + std::to_string(o.start_timeout_s) + " s (logs in " +
           log_dir.string() + ")");
  }
  BenchResult r = monitor.result();
  // Every node ends on its own once the run is over; the supervisor only waits for them.
  const auto deadline_end = Clock::now() + std::chrono::seconds(10);
  for (;;) {
    reap(children);
    bool running = false;
    for (const Child& c : children) running = running || !c.exited;
    if (!running || Clock::now() > deadline_end) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  stop_all(children, std::chrono::milliseconds(3000));
  if (recorder) {
    const network::recording::RecordSummary& rec = recorder->finish();
    r.info["network"]["recording"] = {{"file", o.record_path.string()}, {"messages", rec.messages},
                                      {"bytes", rec.bytes}, {"chunks", rec.chunks}, {"topics", rec.message_counts.size()}};
  }
  nlohmann::json exits = nlohmann::json::object();
  for (const Child& c : children) exits[c.name] = describe_exit(c.status);
  r.info["network"]["exits"] = exits;
  r.info["network"]["logs"] = log_dir.string();
  r.info["network"]["mode"] = o.lockstep ? "lockstep" : "paced";
  if (!o.lockstep) {
    // Paced, a detection waits for the late window to pass in scene time, late_window_s / speed on
    // the wall clock; what the latency has beyond that is what the network and the nodes add.
    nlohmann::json& net = r.info["network"];
    net["speed"] = o.speed;
    const double window_ms = 1000.0 * fusion_settings(scene).late_window_s / o.speed;
    const nlohmann::json& l = net["latency_capture_to_track_ms"];
    net["late_window_wall_ms"] = window_ms;
    net["latency_beyond_late_window_ms"] = {{"p50", l.value("p50", 0.0) - window_ms},
                                            {"p99", l.value("p99", 0.0) - window_ms}};
  }
  return r;
}

}  // namespace mvskel::pipeline::nodes
