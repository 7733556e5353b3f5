#include "mvskel/pipeline/nodes/launch.hpp"

#include <chrono>
#include <csignal>
#include <thread>

#include <sys/wait.h>

#include "mvskel/core/error.hpp"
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
  fs::path log;
  pid_t pid = -1;
  bool exited = false;
  int status = 0;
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
    Child c{name, log_dir / (name + ".log")};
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
  for (const std::string& cam : cameras) {
    start("camera-" + cam, "camera-node", {"--camera", cam, "--backend", backend, "--expect-readers", "2"});
    wait_for += "camera:" + cam + ",";
  }
  wait_for += "fusion,monitor";
  std::vector<std::string> sim_args = {"--wait-for", wait_for, "--wait-s", std::to_string(o.start_timeout_s),
                                       "--ack-timeout-s", std::to_string(o.ack_timeout_s)};
  if (!o.lockstep) sim_args.insert(sim_args.end(), {"--speed", std::to_string(o.speed)});
  if (backend == "simulated") sim_args.push_back("--frame-truth");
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
  const auto deadline_start = Clock::now() + std::chrono::duration<double>(o.start_timeout_s + 10.0);
  while (!monitor.finished()) {
    monitor.poll(std::chrono::milliseconds(50));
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
  nlohmann::json exits = nlohmann::json::object();
  for (const Child& c : children) exits[c.name] = describe_exit(c.status);
  r.info["network"]["exits"] = exits;
  r.info["network"]["logs"] = log_dir.string();
  r.info["network"]["mode"] = o.lockstep ? "lockstep" : "paced";
  if (!o.lockstep) r.info["network"]["speed"] = o.speed;
  return r;
}

}  // namespace mvskel::pipeline::nodes
