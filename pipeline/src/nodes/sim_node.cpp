#include "mvskel/pipeline/nodes/sim_node.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"
#include "mvskel/pipeline/nodes/truth_detections.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/capture_schedule.hpp"
#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/sensor/camera_clock.hpp"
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
  std::unique_ptr<network::Writer<msg::SkeletonArray>> skeletons;  // --detections-only
  network::ImageOut colour_msg, depth_msg;
  network::CameraInfoOut info_msg;
  network::CaptureInfoOut capture_msg;
  network::FrameTruthOut truth_msg;
  network::SkeletonArrayOut skeletons_msg;
  std::uint64_t published = 0;
};

// The captures of a detections-only run, without a renderer: the Simulator's schedule (the same
// captures at the same stamps), and the people posed at each capture's colour stamp.
class TruthOnlySource {
 public:
  TruthOnlySource(const sim::scene::Scene& scene, const std::vector<std::string>& cameras, double duration_s)
      : schedule_(sim::capture_schedule(scene, sim::cameras_used(scene, cameras), duration_s)) {
    for (const sim::humans::PersonSpec& p : scene.people) humans_.push_back(sim::humans::make_human(p));
  }
  const sim::sensor::Capture* next() { return cursor_ < schedule_.size() ? &schedule_[cursor_++] : nullptr; }
  std::vector<core::PersonPose> poses_at(double t_s) const { return sim::humans::poses_at(humans_, t_s); }

 private:
  std::vector<sim::sensor::Capture> schedule_;
  std::size_t cursor_ = 0;
  std::vector<sim::humans::Human> humans_;
};

}  // namespace

SimNodeSummary run_sim_node(const sim::scene::Scene& scene, const SimNodeOptions& o) {
  if (!(o.speed > 0.0)) throw core::InputError("sim-node: --speed must be > 0, got " + std::to_string(o.speed));
  const core::CameraRig true_rig = scene.true_rig();
  for (const std::string& name : o.cameras)
    if (!true_rig.find(name)) throw core::InputError("sim-node: unknown camera '" + name + "'");
  // Rendering, or straight from the truth (no GL context at all then).
  std::optional<sim::Simulator> simulator;
  std::optional<TruthOnlySource> truth_only;
  TruthDetectionModel model;
  const double duration_s = o.duration_s > 0.0 ? o.duration_s : scene.duration_s;
  if (o.detections_only) {
    truth_only.emplace(scene, o.cameras, duration_s);
    model.detector = detector_settings(scene).simulated;
  } else {
    sim::SimulatorOptions sim_options;
    sim_options.cameras = o.cameras;
    sim_options.duration_s = duration_s;
    simulator.emplace(scene, sim_options);
  }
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
    if (o.detections_only) {
      c.skeletons = std::make_unique<network::Writer<msg::SkeletonArray>>(participant, topics::skeletons(c.name),
                                                                          topics::stream_qos());
      continue;
    }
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
    if (who == "fusion" && o.detections_only) {
      for (const CameraOut& c : out)
        if (c.skeletons && c.skeletons->matched_readers() == 0) return false;
      return true;
    }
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
  std::vector<core::PersonPose> poses;
  // Paced, rt/clock ticks on its own thread (sim_node.hpp): scene time (wall - start) x speed,
  // held at the ready time of the capture still to be published, so that it never announces a
  // scene time whose capture has not gone out; after the last capture, less what the renderer
  // fell behind by, so that it runs on from there instead of jumping ahead.
  std::atomic<double> clock_bound_s{0.0};
  std::atomic<double> clock_behind_s{0.0};
  std::atomic<bool> clock_failed{false};
  std::exception_ptr clock_error;  // written before clock_failed is set
  std::optional<std::jthread> clock_ticks;
  if (!o.lockstep)
    clock_ticks.emplace([&](std::stop_token stop) {
      const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kPacedClockPeriod_s));
      double told_s = -1.0;
      try {
        for (auto tick = start + period; !stop.stop_requested(); tick += period) {
          std::this_thread::sleep_until(tick);
          const double paced_s =
              std::chrono::duration<double>(Clock::now() - start).count() * o.speed - clock_behind_s.load();
          const double now_s = std::min(paced_s, clock_bound_s.load());
          if (now_s > told_s) clock_writer.write(msg::Clock{network::ros_time(now_s)});
          told_s = std::max(told_s, now_s);
        }
      } catch (...) {
        clock_error = std::current_exception();
        clock_failed = true;
      }
    });
  for (;;) {
    if (stop_requested()) break;
    if (clock_failed) std::rethrow_exception(clock_error);
    // The next capture: rendered, or only scheduled (detections-only).
    sim::sensor::Capture cap;
    if (simulator) {
      if (!simulator->next(capture)) break;
      const core::RgbdFrame& f = capture.frame;
      cap = {f.camera_index, f.frame_index, f.stamp_s, f.colour_stamp_s};
    } else {
      const sim::sensor::Capture* next = truth_only->next();
      if (!next) break;
      cap = *next;
    }
    CameraOut& c = out.at(static_cast<std::size_t>(cap.camera_index));
    // A Kinect hands a capture over once both its images are taken.
    const double ready_s = std::max(cap.stamp_s, cap.colour_stamp_s);
    clock_bound_s = ready_s;
    if (!o.lockstep) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ready_s / o.speed));
      while (Clock::now() < due && !stop_requested()) std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
      const double lag = std::max(0.0, std::chrono::duration<double>(Clock::now() - due).count() * o.speed);
      counters.lag_s = lag;
      summary.max_lag_s = std::max(summary.max_lag_s, lag);
      lag_sum += lag;
    }
    network::CaptureMeta meta{c.name, cap.camera_index, cap.frame_index, cap.stamp_s, cap.colour_stamp_s, sequence++,
                              network::wall_clock_s()};
    poses = simulator ? simulator->poses_at(cap.colour_stamp_s) : truth_only->poses_at(cap.colour_stamp_s);
    if (simulator) {
      const core::RgbdFrame& f = capture.frame;
      const core::PinholeCamera& intrinsics = rig.cameras[static_cast<std::size_t>(f.camera_index)].calib.colour;
      // The registered depth is stamped with the colour capture it is registered to, so that a
      // subscriber pairs the two images by their stamps (its depth instant is in the capture info).
      c.capture->write(c.capture_msg.build(meta));
      c.colour->write(c.colour_msg.build(f.colour_bgr, f.colour_stamp_s, c.frame_id));
      c.colour_info->write(c.info_msg.build(intrinsics, f.colour_stamp_s, c.frame_id));
      c.depth->write(c.depth_msg.build(f.registered_depth_m, f.colour_stamp_s, c.frame_id));
      c.depth_info->write(c.info_msg.build(intrinsics, f.colour_stamp_s, c.frame_id));
      if (c.truth) c.truth->write(c.truth_msg.build(capture.truth, c.frame_id));
    } else {
      const auto ci = static_cast<std::size_t>(cap.camera_index);
      model.depth = scene.cameras[ci].sensor.depth;
      const core::Detection d = truth_detection(true_rig.cameras[ci], cap.camera_index, cap.frame_index,
                                                cap.colour_stamp_s, poses, model, scene.seed);
      c.skeletons->write(c.skeletons_msg.build(d, meta.published_wall_s));
    }
    truth_writer.write(truth_msg.build(meta, poses));
    if (o.lockstep) clock_writer.write(msg::Clock{network::ros_time(ready_s)});
    ++c.published;
    ++summary.captures;
    counters.published = summary.captures;
    counters.last_camera_index = cap.camera_index;
    counters.last_frame_index = cap.frame_index;
    status.tick(NodeState::Running, counters);
    if (o.lockstep) {
      const auto ack_deadline = Clock::now() + std::chrono::duration<double>(o.ack_timeout_s);
      while (!board.acknowledged("fusion", cap.camera_index, cap.frame_index)) {
        if (const auto failed = board.failed()) throw core::InputError("sim-node: node " + failed->node + " failed: " + failed->detail);
        if (stop_requested()) break;
        if (Clock::now() > ack_deadline)
          throw core::InputError("sim-node: the fusion node did not take camera " + c.name + " frame " +
                                 std::to_string(cap.frame_index) + " within " + std::to_string(o.ack_timeout_s) + " s");
        board.poll(std::chrono::milliseconds(20));
        status.tick(NodeState::Running, counters);
      }
    } else {
      board.poll(std::chrono::milliseconds(0));
    }
  }
  // Scene time runs on past the last capture (nothing is left to wait for), so that the last
  // captures' detections are released by the clock like every other.
  clock_behind_s = std::max(0.0, std::chrono::duration<double>(Clock::now() - start).count() * o.speed - clock_bound_s);
  clock_bound_s = std::numeric_limits<double>::infinity();
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  summary.mean_lag_s = summary.captures ? lag_sum / static_cast<double>(summary.captures) : 0.0;
  summary.achieved_speed = summary.wall_s > 0 ? duration_s / summary.wall_s : 0.0;
  nlohmann::json detail = {{"captures", summary.captures}, {"wall_s", summary.wall_s},
                           {"renderer", simulator ? simulator->renderer_description() : "none (detections only)"},
                           {"duration_s", duration_s},
                           {"max_lag_s", summary.max_lag_s}, {"mean_lag_s", summary.mean_lag_s}};
  for (const CameraOut& c : out)
    if (c.capture || c.skeletons) detail["per_camera"][c.name] = c.published;
  // Reliable data is delivered before the node says it is done: readers then know nothing is left.
  for (const CameraOut& c : out) {
    if (c.capture) dds_wait_for_acks(c.capture->handle(), DDS_SECS(5));
    if (c.skeletons) dds_wait_for_acks(c.skeletons->handle(), DDS_SECS(5));
  }
  dds_wait_for_acks(truth_writer.handle(), DDS_SECS(5));
  status.publish(stop_requested() ? NodeState::Failed : NodeState::Done, counters,
                 stop_requested() ? "stopped" : detail.dump());
  status.flush(std::chrono::milliseconds(2000));
  // Paced, the clock keeps ticking until the fusion node is done (it finishes a little after this
  // node and the camera nodes), for at most kClockAfterDone_s.
  if (clock_ticks) {
    const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kClockAfterDone_s));
    while (board.ready("fusion") && !board.done("fusion") && Clock::now() < until && !stop_requested() && !clock_failed)
      board.poll(std::chrono::milliseconds(20));
  }
  return summary;
}

}  // namespace mvskel::pipeline::nodes
