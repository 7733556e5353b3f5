#include "mvskel/pipeline/nodes/sim_node.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"
#include "mvskel/sim/simulator.hpp"

namespace mvskel::pipeline::nodes {
namespace {

namespace msg = network::msg;
namespace topics = network::topics;
using Clock = std::chrono::steady_clock;

// One camera's outputs.
struct CameraOut {
  std::string name;
  std::string frame_id;
  std::unique_ptr<network::Writer<msg::Image>> colour, depth;
  std::unique_ptr<network::Writer<msg::CameraInfo>> colour_info, depth_info;
  std::unique_ptr<network::Writer<msg::CaptureInfo>> capture;
  std::unique_ptr<network::Writer<msg::FrameTruth>> truth;
  network::ImageOut colour_msg, depth_msg;
  network::CameraInfoOut info_msg;
  network::CaptureInfoOut capture_msg;
  network::FrameTruthOut truth_msg;
  std::uint64_t published = 0;
};

}  // namespace

SimNodeSummary run_sim_node(const sim::scene::Scene& scene, const SimNodeOptions& o) {
  if (!(o.speed > 0.0)) throw core::InputError("sim-node: --speed must be > 0, got " + std::to_string(o.speed));
  sim::SimulatorOptions sim_options;
  sim_options.cameras = o.cameras;
  if (o.duration_s > 0.0) sim_options.duration_s = o.duration_s;
  sim::Simulator simulator(scene, sim_options);
  // What a calibrated driver would publish: the calibration the network is handed (with any
  // injected error), not the true one.
  const core::CameraRig rig = scene.tracker_rig();
  for (const core::RigCamera& c : rig.cameras) topics::check_camera_name(c.name);

  network::Participant participant(o.domain);
  std::vector<CameraOut> out(rig.cameras.size());
  const std::set<std::string> used(o.cameras.begin(), o.cameras.end());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    CameraOut& c = out[i];
    c.name = rig.cameras[i].name;
    c.frame_id = topics::colour_frame(c.name);
    if (!used.empty() && !used.count(c.name)) continue;
    c.colour = std::make_unique<network::Writer<msg::Image>>(participant, topics::colour_image(c.name), topics::image_qos());
    c.depth = std::make_unique<network::Writer<msg::Image>>(participant, topics::depth_image(c.name), topics::image_qos());
    c.colour_info = std::make_unique<network::Writer<msg::CameraInfo>>(participant, topics::colour_info(c.name),
                                                                       topics::image_qos());
    c.depth_info = std::make_unique<network::Writer<msg::CameraInfo>>(participant, topics::depth_info(c.name),
                                                                      topics::image_qos());
    c.capture = std::make_unique<network::Writer<msg::CaptureInfo>>(participant, topics::capture(c.name),
                                                                    topics::stream_qos());
    if (o.frame_truth)
      c.truth = std::make_unique<network::Writer<msg::FrameTruth>>(participant, topics::frame_truth(c.name),
                                                                   topics::image_qos());
  }
  network::Writer<msg::GroundTruth> truth_writer(participant, topics::kGroundTruth, topics::stream_qos());
  network::Writer<msg::Clock> clock_writer(participant, topics::kClock, topics::stream_qos());
  StatusPublisher status(participant, o.name, "sim", "", rig_names(rig));
  StatusBoard board(participant);
  NodeCounters counters;

  // A node is only reached once this side has matched its readers too (discovery is not
  // symmetric in time): a camera node's inputs, the monitor's ground truth.
  const auto writers_matched = [&](const std::string& who) {
    if (who == "monitor") return truth_writer.matched_readers() > 0;
    if (who.rfind("camera:", 0) != 0) return true;
    for (const CameraOut& c : out)
      if (c.name == who.substr(7) && c.capture)
        return c.capture->matched_readers() > 0 && c.colour->matched_readers() > 0 && c.depth->matched_readers() > 0 &&
               (!c.truth || c.truth->matched_readers() > 0);
    return true;
  };
  // Wait for the nodes this run needs: every capture must reach them.
  std::vector<std::string> wait_for = o.wait_for;
  const auto deadline = Clock::now() + std::chrono::duration<double>(o.wait_s);
  for (;;) {
    status.tick(NodeState::Starting, counters);
    board.poll(std::chrono::milliseconds(50));
    std::vector<std::string> missing;
    for (const std::string& w : wait_for)
      if (!board.ready(w) || !writers_matched(w)) missing.push_back(w);
    if (missing.empty()) break;
    if (const auto failed = board.failed()) throw core::InputError("sim-node: node " + failed->node + " failed: " + failed->detail);
    if (stop_requested()) return {};
    if (Clock::now() > deadline) {
      std::string names;
      for (const auto& m : missing) names += (names.empty() ? "" : ", ") + m;
      throw core::InputError("sim-node: no ready " + names + " on domain " + std::to_string(o.domain.domain_id) +
                             " after " + std::to_string(o.wait_s) + " s");
    }
  }
  status.publish(NodeState::Running, counters);

  network::GroundTruthOut truth_msg;
  SimNodeSummary summary;
  double lag_sum = 0.0;
  const auto start = Clock::now();
  sim::SimulatedCapture capture;
  std::uint64_t sequence = 0;
  while (!stop_requested() && simulator.next(capture)) {
    const core::RgbdFrame& f = capture.frame;
    CameraOut& c = out.at(static_cast<std::size_t>(f.camera_index));
    // A Kinect hands a capture over once both its images are taken.
    const double ready_s = std::max(f.stamp_s, f.colour_stamp_s);
    if (!o.lockstep) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ready_s / o.speed));
      while (Clock::now() < due && !stop_requested()) std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
      const double lag = std::max(0.0, std::chrono::duration<double>(Clock::now() - due).count() * o.speed);
      counters.lag_s = lag;
      summary.max_lag_s = std::max(summary.max_lag_s, lag);
      lag_sum += lag;
    }
    network::CaptureMeta meta{f.camera_name, f.camera_index, f.frame_index, f.stamp_s, f.colour_stamp_s, sequence++,
                              network::wall_clock_s()};
    // The registered depth is stamped with the colour capture it is registered to, so that a
    // subscriber pairs the two images by their stamps (its depth instant is in the capture info).
    c.capture->write(c.capture_msg.build(meta));
    c.colour->write(c.colour_msg.build(f.colour_bgr, f.colour_stamp_s, c.frame_id));
    c.colour_info->write(c.info_msg.build(rig.cameras[static_cast<std::size_t>(f.camera_index)].calib.colour,
                                          f.colour_stamp_s, c.frame_id));
    c.depth->write(c.depth_msg.build(f.registered_depth_m, f.colour_stamp_s, c.frame_id));
    c.depth_info->write(c.info_msg.build(rig.cameras[static_cast<std::size_t>(f.camera_index)].calib.colour,
                                         f.colour_stamp_s, c.frame_id));
    if (c.truth) c.truth->write(c.truth_msg.build(capture.truth, c.frame_id));
    truth_writer.write(truth_msg.build(meta, simulator.poses_at(f.colour_stamp_s)));
    clock_writer.write(msg::Clock{network::ros_time(ready_s)});
    ++c.published;
    ++summary.captures;
    counters.published = summary.captures;
    counters.last_camera_index = f.camera_index;
    counters.last_frame_index = f.frame_index;
    status.tick(NodeState::Running, counters);
    if (o.lockstep) {
      const auto ack_deadline = Clock::now() + std::chrono::duration<double>(o.ack_timeout_s);
      while (!board.acknowledged("fusion", f.camera_index, f.frame_index)) {
        if (const auto failed = board.failed()) throw core::InputError("sim-node: node " + failed->node + " failed: " + failed->detail);
        if (stop_requested()) break;
        if (Clock::now() > ack_deadline)
          throw core::InputError("sim-node: the fusion node did not take camera " + f.camera_name + " frame " +
                                 std::to_string(f.frame_index) + " within " + std::to_string(o.ack_timeout_s) + " s");
        board.poll(std::chrono::milliseconds(20));
        status.tick(NodeState::Running, counters);
      }
    } else {
      board.poll(std::chrono::milliseconds(0));
    }
  }
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  summary.mean_lag_s = summary.captures ? lag_sum / static_cast<double>(summary.captures) : 0.0;
  summary.achieved_speed = summary.wall_s > 0 ? simulator.duration_s() / summary.wall_s : 0.0;
  nlohmann::json detail = {{"captures", summary.captures}, {"wall_s", summary.wall_s},
                           {"renderer", simulator.renderer_description()}, {"duration_s", simulator.duration_s()},
                           {"max_lag_s", summary.max_lag_s}, {"mean_lag_s", summary.mean_lag_s}};
  for (const CameraOut& c : out)
    if (c.capture) detail["per_camera"][c.name] = c.published;
  // Reliable data is delivered before the node says it is done: readers then know nothing is left.
  for (const CameraOut& c : out)
    if (c.capture) dds_wait_for_acks(c.capture->handle(), DDS_SECS(5));
  dds_wait_for_acks(truth_writer.handle(), DDS_SECS(5));
  status.publish(stop_requested() ? NodeState::Failed : NodeState::Done, counters,
                 stop_requested() ? "stopped" : detail.dump());
  status.flush(std::chrono::milliseconds(2000));
  return summary;
}

}  // namespace mvskel::pipeline::nodes
