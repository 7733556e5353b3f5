#include "mvskel/pipeline/nodes/node.hpp"

#include <atomic>
#include <csignal>
#include <fstream>
#include <string>

#include <sys/resource.h>
#include <unistd.h>

#include "mvskel/network/convert.hpp"
#include "mvskel/network/topics.hpp"

namespace mvskel::pipeline::nodes {
namespace {

std::atomic<bool> g_stop{false};

void on_stop_signal(int) { g_stop.store(true); }

std::string copy(const char* s) { return s ? s : ""; }

}  // namespace

const char* state_name(NodeState s) {
  switch (s) {
    case NodeState::Starting: return "starting";
    case NodeState::Ready: return "ready";
    case NodeState::Running: return "running";
    case NodeState::Done: return "done";
    case NodeState::Failed: return "failed";
  }
  return "?";
}

NodeStatus status_of(const network::msg::NodeStatus& m) {
  NodeStatus s;
  s.node = copy(m.node);
  s.role = copy(m.role);
  s.camera = copy(m.camera);
  s.rig = copy(m.rig);
  s.detail = copy(m.detail);
  s.state = m.state <= 4 ? static_cast<NodeState>(m.state) : NodeState::Failed;
  s.counters = {m.received, m.processed, m.published, m.dropped, m.rejected, m.last_camera_index, m.last_frame_index,
                m.lag_s};
  s.cpu_s = m.cpu_s;
  s.rss_mb = m.rss_mb;
  s.received_wall_s = network::wall_clock_s();
  return s;
}

std::string rig_names(const core::CameraRig& rig) {
  std::string s;
  for (const core::RigCamera& c : rig.cameras) s += (s.empty() ? "" : ",") + c.name;
  return s;
}

StatusPublisher::StatusPublisher(const network::Participant& participant, std::string node, std::string role,
                                 std::string camera, std::string rig)
    : writer_(participant, network::topics::kStatus, network::topics::status_qos()),
      node_(std::move(node)), role_(std::move(role)), camera_(std::move(camera)), rig_(std::move(rig)) {}

void StatusPublisher::publish(NodeState state, const NodeCounters& c, const std::string& detail) {
  detail_ = detail;
  network::msg::NodeStatus m{};
  static char world[] = "";
  m.header.stamp = network::ros_time(network::wall_clock_s());
  m.header.frame_id = world;
  m.node = node_.data();
  m.role = role_.data();
  m.camera = camera_.data();
  m.rig = rig_.data();
  m.detail = detail_.data();
  m.state = static_cast<std::uint8_t>(state);
  m.received = c.received;
  m.processed = c.processed;
  m.published = c.published;
  m.dropped = c.dropped;
  m.rejected = c.rejected;
  m.last_camera_index = c.last_camera_index;
  m.last_frame_index = c.last_frame_index;
  m.lag_s = c.lag_s;
  m.cpu_s = process_cpu_s();
  m.rss_mb = process_rss_mb();
  writer_.write(m);
  last_state_ = state;
  last_ = std::chrono::steady_clock::now();
  published_once_ = true;
}

bool StatusPublisher::due(NodeState state) const {
  return !published_once_ || state != last_state_ || std::chrono::steady_clock::now() - last_ >= std::chrono::seconds(1);
}

void StatusPublisher::tick(NodeState state, const NodeCounters& c, const std::string& detail) {
  if (due(state)) publish(state, c, detail);
}

void StatusPublisher::flush(std::chrono::milliseconds limit) {
  dds_wait_for_acks(writer_.handle(), DDS_MSECS(limit.count()));
}

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() { return g_stop.load(); }

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double process_rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace mvskel::pipeline::nodes
