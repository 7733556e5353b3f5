#include "mvskel/pipeline/nodes/camera_node.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/mcap.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/raw_topic.hpp"
#include "mvskel/network/recording.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/detectors.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/sim/io/recorder.hpp"
#include "mvskel/tracker/detector/detector.hpp"
#include "link_faults.hpp"

namespace mvskel::pipeline::nodes {
namespace {

namespace msg = network::msg;
namespace topics = network::topics;
using Clock = std::chrono::steady_clock;

std::int64_t key_of(const msg::Time& t) { return static_cast<std::int64_t>(t.sec) * 1000000000LL + t.nanosec; }

// The parts of one capture as they arrive.
struct Pending {
  cv::Mat colour, depth;
  std::optional<network::CaptureMeta> info;
  std::optional<core::FrameTruth> truth;
};

// The frame of a complete capture (its images moved out of `p`), stamped by its capture info, or
// without one by its colour stamp `key` (ns) and numbered `frame_index`.
core::RgbdFrame frame_of(Pending& p, std::int64_t key, std::uint64_t frame_index, int camera_index,
                         const std::string& camera) {
  core::RgbdFrame frame;
  frame.camera_index = camera_index;
  frame.camera_name = camera;
  frame.colour_bgr = std::move(p.colour);
  frame.registered_depth_m = std::move(p.depth);
  if (p.info) {
    frame.frame_index = p.info->frame_index;
    frame.stamp_s = p.info->stamp_s;
    frame.colour_stamp_s = p.info->colour_stamp_s;
  } else {
    frame.frame_index = frame_index;
    frame.stamp_s = frame.colour_stamp_s = static_cast<double>(key) * 1e-9;
  }
  return frame;
}

// The detector, its outputs and counters: what both input modes drive.
class CameraWorker {
 public:
  CameraWorker(const sim::scene::Scene& scene, const CameraNodeOptions& o, const network::Participant& participant)
      : rig_(scene.tracker_rig()), faults_(o.faults), speed_(o.speed > 0.0 ? o.speed : 1.0),
        writer_(participant, topics::skeletons(o.camera), topics::stream_qos()) {
    const auto index = rig_.find(o.camera);
    if (!index) throw core::InputError({scene.path.string()}, "camera-node: no camera '" + o.camera + "' in the scene (" +
                                                                  rig_names(rig_) + ")");
    index_ = *index;
    if (o.lockstep && (faults_.any_link_fault() || faults_.processing_s > 0.0))
      throw core::InputError("camera-node: link faults and --processing-s need a paced run: in lockstep the simulator "
                             "waits for every skeleton");
    if (!(faults_.processing_s >= 0.0))
      throw core::InputError("camera-node: --processing-s must be >= 0, got " + std::to_string(faults_.processing_s));
    if (faults_.any_link_fault()) link_.emplace(faults_, speed_, scene.seed, index_);
    topics::check_camera_name(o.camera);
    tracker::detector::DetectorSettings settings = detector_settings(scene);
    if (!o.backend.empty()) settings.backend = o.backend;
    simulated_ = settings.backend == "simulated";
    detector_ = make_detector(settings, rig_.cameras[static_cast<std::size_t>(index_)].calib.colour, scene.seed,
                              scene.path.string(), truth_.source());
  }

  int camera_index() const { return index_; }
  bool needs_truth() const { return simulated_; }
  network::Writer<msg::SkeletonArray>& writer() { return writer_; }

  // Detects one capture and sends its skeletons (through the faulty link, when there is one).
  void process(core::RgbdFrame& frame, const core::FrameTruth* truth, double capture_wall_s, NodeCounters& c) {
    // This PC's clock stamps the images: an injected clock error shifts both stamps alike.
    clock_error_s_ = faults_.clock_stamp_s(frame.stamp_s) - frame.stamp_s;
    frame.stamp_s += clock_error_s_;
    frame.colour_stamp_s += clock_error_s_;
    truth_.post(truth);
    const auto t0 = Clock::now();
    core::Detection d = detector_->detect(frame);
    detect_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (faults_.processing_s > 0.0) {
      const auto until = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(faults_.processing_s / speed_));
      while (Clock::now() < until && !stop_requested())
        std::this_thread::sleep_until(std::min(until, Clock::now() + std::chrono::milliseconds(50)));
    }
    ++c.processed;
    c.last_camera_index = d.camera_index;
    c.last_frame_index = d.frame_index;
    if (!link_) {
      write(d, capture_wall_s, c);
      return;
    }
    link_->send(std::move(d), capture_wall_s, Clock::now());
    release_due(c);
  }

  // Publishes what the faulty link holds that is due now.
  void release_due(NodeCounters& c) {
    if (link_) link_->release(Clock::now(), [&](const core::Detection& d, double wall) { write(d, wall, c); });
  }
  // How long the caller may wait for input before the link has something due.
  std::chrono::milliseconds wait_limit(std::chrono::milliseconds limit) const {
    if (!link_ || !link_->next_due()) return limit;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*link_->next_due() - Clock::now());
    return std::clamp(left + std::chrono::milliseconds(1), std::chrono::milliseconds(1), limit);
  }
  // Waits until the link has sent everything it holds.
  void drain_link(NodeCounters& c) {
    while (link_ && link_->held() > 0 && !stop_requested()) {
      std::this_thread::sleep_for(wait_limit(std::chrono::milliseconds(50)));
      release_due(c);
    }
  }

  double detect_ms_total() const { return detect_ms_; }
  std::uint64_t link_lost() const { return link_ ? link_->lost() : 0; }
  // The status' detail: what the injected faults did.
  std::string detail() const {
    if (!link_ && faults_.clock_offset_s == 0.0 && faults_.clock_jump_s == 0.0 && faults_.processing_s == 0.0) return "";
    return nlohmann::json{{"link_lost", link_lost()}, {"link_held", link_ ? link_->held() : 0},
                          {"clock_error_s", clock_error_s_}, {"processing_s", faults_.processing_s}}
        .dump();
  }

 private:
  core::CameraRig rig_;
  int index_ = -1;
  bool simulated_ = false;
  tracker::detector::TruthSlot truth_;
  std::unique_ptr<tracker::detector::Detector> detector_;
  void write(const core::Detection& d, double capture_wall_s, NodeCounters& c) {
    writer_.write(out_.build(d, capture_wall_s));
    ++c.published;
  }

  CameraFaults faults_;
  double speed_ = 1.0;
  network::Writer<msg::SkeletonArray> writer_;
  network::SkeletonArrayOut out_;
  std::optional<LinkFaults> link_;
  double detect_ms_ = 0.0;
  double clock_error_s_ = 0.0;
};

CameraNodeSummary summary_of(const NodeCounters& c, const CameraWorker& w) {
  CameraNodeSummary s;
  s.captures = c.received;
  s.detections = c.processed;
  s.dropped = c.dropped;
  s.rejected = c.rejected;
  s.link_lost = w.link_lost();
  s.detect_ms_mean = c.processed ? w.detect_ms_total() / static_cast<double>(c.processed) : 0.0;
  return s;
}

// Plays this camera's captures of a rendered folder at their stamps.
CameraNodeSummary play_source(const CameraNodeOptions& o, CameraWorker& worker, StatusPublisher& status,
                              NodeCounters& c) {
  const std::vector<sim::io::RecordedCaptureEntry> entries = sim::io::read_frame_index(o.source);
  std::optional<sim::io::RecordedTruthReader> truth_reader;
  if (worker.needs_truth()) truth_reader.emplace(o.source);
  while (worker.writer().matched_readers() < o.expect_readers && !stop_requested()) {
    status.tick(NodeState::Starting, c);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  status.publish(NodeState::Running, c);
  const auto start = Clock::now();
  for (const sim::io::RecordedCaptureEntry& e : entries) {
    if (stop_requested()) break;
    // The truth file is read in step with every entry, this camera's or not.
    std::optional<core::FrameTruth> truth;
    if (truth_reader) truth = truth_reader->next(e);
    if (e.camera_index != worker.camera_index()) continue;
    if (o.speed > 0.0) std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                                 std::chrono::duration<double>(e.colour_stamp_s / o.speed)));
    core::RgbdFrame frame = sim::io::load_recorded_frame(e);
    ++c.received;
    worker.process(frame, truth ? &*truth : nullptr, network::wall_clock_s(), c);
    status.tick(NodeState::Running, c, worker.detail());
  }
  worker.drain_link(c);
  dds_wait_for_acks(worker.writer().handle(), DDS_SECS(5));
  status.publish(NodeState::Done, c, worker.detail());
  status.flush(std::chrono::milliseconds(2000));
  return summary_of(c, worker);
}

// Plays this camera's captures of an MCAP recording (mvskel record, launch --record): its images,
// capture infos and (for the simulated backend) frame truths, paired by stamp as the live path
// pairs them, each capture processed once complete, at its recorded log time scaled by speed.
// A capture whose images the recording lacks (images travel best effort) is skipped, counted.
CameraNodeSummary play_recording(const CameraNodeOptions& o, CameraWorker& worker, StatusPublisher& status,
                                 NodeCounters& c) {
  namespace rec = network::recording;
  const network::mcap::Reader reader(o.source);
  const auto channel = [&](const std::string& dds_topic) { return reader.channel_of(rec::ros_topic_name(dds_topic)); };
  const auto colour_ch = channel(topics::colour_image(o.camera)), depth_ch = channel(topics::depth_image(o.camera));
  const auto info_ch = channel(topics::capture(o.camera)), truth_ch = channel(topics::frame_truth(o.camera));
  if (!colour_ch || !depth_ch)
    throw core::InputError(o.source + ": no images of camera " + o.camera + " in this recording (" +
                           rec::ros_topic_name(topics::colour_image(o.camera)) + ")");
  if (worker.needs_truth() && !truth_ch)
    throw core::InputError(o.source + ": the simulated backend needs camera " + o.camera +
                           "'s frame truth, which this recording does not hold");
  std::set<std::uint16_t> wanted = {*colour_ch, *depth_ch};
  if (info_ch) wanted.insert(*info_ch);
  if (worker.needs_truth()) wanted.insert(*truth_ch);
  while (worker.writer().matched_readers() < o.expect_readers && !stop_requested()) {
    status.tick(NodeState::Starting, c);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  status.publish(NodeState::Running, c);

  std::map<std::int64_t, Pending> pending;  // by colour stamp
  const auto start = Clock::now();
  std::optional<network::mcap::Timestamp> first_log;
  network::mcap::MessageCursor cursor = reader.messages(wanted);
  while (!stop_requested() && cursor.next()) {
    const network::mcap::MessageView& m = cursor.message();
    if (!first_log) first_log = m.log_time;
    std::int64_t key = 0;
    try {
      if (m.channel_id == *colour_ch || m.channel_id == *depth_ch) {
        const network::Decoded<msg::Image> image(m.data);
        key = key_of(image->header.stamp);
        (m.channel_id == *colour_ch ? pending[key].colour : pending[key].depth) = network::image_of(*image, o.source);
      } else if (info_ch && m.channel_id == *info_ch) {
        const network::Decoded<msg::CaptureInfo> info(m.data);
        key = key_of(info->header.stamp);
        pending[key].info = network::capture_of(*info);
      } else {
        const network::Decoded<msg::FrameTruth> truth(m.data);
        key = key_of(truth->header.stamp);
        pending[key].truth = network::frame_truth_of(*truth, o.source);
      }
    } catch (const core::InputError&) {
      ++c.rejected;  // a sample that is not its topic's type: skipped, counted
      continue;
    }
    Pending& p = pending[key];
    if (p.colour.empty() || p.depth.empty() || (info_ch && !p.info) || (worker.needs_truth() && !p.truth)) continue;
    if (o.speed > 0.0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                                1e-9 * static_cast<double>(m.log_time - *first_log) / o.speed)));
    core::RgbdFrame frame = frame_of(p, key, c.received, worker.camera_index(), o.camera);
    const std::optional<core::FrameTruth> truth = std::move(p.truth);
    // Older captures still waiting for an image never get it: counted as dropped.
    for (auto it = pending.begin(); it != pending.end() && it->first <= key;) {
      if (it->first != key) ++c.dropped;
      it = pending.erase(it);
    }
    ++c.received;
    worker.process(frame, truth ? &*truth : nullptr, network::wall_clock_s(), c);
    status.tick(NodeState::Running, c, worker.detail());
  }
  c.dropped += pending.size();
  worker.drain_link(c);
  dds_wait_for_acks(worker.writer().handle(), DDS_SECS(5));
  status.publish(NodeState::Done, c, worker.detail());
  status.flush(std::chrono::milliseconds(2000));
  return summary_of(c, worker);
}

}  // namespace

CameraNodeSummary run_camera_node(const sim::scene::Scene& scene, const CameraNodeOptions& o) {
  network::Participant participant(o.domain);
  CameraWorker worker(scene, o, participant);
  const std::string name = o.name.empty() ? "camera-" + o.camera : o.name;
  StatusPublisher status(participant, name, "camera", o.camera, rig_names(scene.tracker_rig()));
  NodeCounters c;
  if (!o.source.empty())
    return std::filesystem::path(o.source).extension() == ".mcap" ? play_recording(o, worker, status, c)
                                                                   : play_source(o, worker, status, c);

  network::Reader<msg::Image> colour(participant, topics::colour_image(o.camera), topics::image_qos());
  network::Reader<msg::Image> depth(participant, topics::depth_image(o.camera), topics::image_qos());
  network::Reader<msg::CaptureInfo> capture(participant, topics::capture(o.camera), topics::stream_qos());
  std::optional<network::Reader<msg::FrameTruth>> truth;
  if (worker.needs_truth()) truth.emplace(participant, topics::frame_truth(o.camera), topics::image_qos());
  network::WaitSet waitset(participant);
  waitset.attach(colour);
  waitset.attach(depth);
  waitset.attach(capture);
  if (truth) waitset.attach(*truth);
  StatusBoard board(participant);

  std::map<std::int64_t, Pending> pending;  // by colour stamp
  std::uint64_t counted_frames = 0;         // frame indices when no capture info comes
  NodeState state = NodeState::Starting;
  std::optional<Clock::time_point> sim_done_at;
  std::string last_error;
  while (!stop_requested()) {
    waitset.wait(worker.wait_limit(std::chrono::milliseconds(100)));
    worker.release_due(c);
    board.poll(std::chrono::milliseconds(0));
    const auto reject = [&](const core::InputError& e) {
      ++c.rejected;
      if (e.what() != last_error) std::cerr << "camera-node " << o.camera << ": dropped a message: " << e.what() << "\n";
      last_error = e.what();
    };
    colour.take([&](const msg::Image& m) {
      try {
        pending[key_of(m.header.stamp)].colour = network::image_of(m, colour.topic());
      } catch (const core::InputError& e) {
        reject(e);
      }
    });
    depth.take([&](const msg::Image& m) {
      try {
        pending[key_of(m.header.stamp)].depth = network::image_of(m, depth.topic());
      } catch (const core::InputError& e) {
        reject(e);
      }
    });
    capture.take([&](const msg::CaptureInfo& m) { pending[key_of(m.header.stamp)].info = network::capture_of(m); });
    if (truth)
      truth->take([&](const msg::FrameTruth& m) {
        try {
          pending[key_of(m.header.stamp)].truth = network::frame_truth_of(m, truth->topic());
        } catch (const core::InputError& e) {
          reject(e);
        }
      });

    if (state == NodeState::Starting) {
      const bool inputs = colour.matched_writers() > 0 && depth.matched_writers() > 0 && capture.matched_writers() > 0 &&
                          (!truth || truth->matched_writers() > 0);
      if (inputs && worker.writer().matched_readers() >= o.expect_readers) state = NodeState::Ready;
    }
    // A capture is complete with both images, its info when a simulator or player publishes
    // infos, and its truth when the simulated backend needs it.
    const bool infos = capture.matched_writers() > 0;
    const auto complete = [&](const Pending& p) {
      return !p.colour.empty() && !p.depth.empty() && (p.info || !infos) && (p.truth || !truth);
    };
    std::vector<std::int64_t> ready;
    for (const auto& [k, p] : pending)
      if (complete(p)) ready.push_back(k);
    if (ready.size() > 1 && !o.lockstep) {
      // Behind: a capture that waited longer than a frame period while a newer one is complete is
      // dropped (a live user wants the newest); without capture infos, all but the newest are.
      const double now = network::wall_clock_s();
      std::vector<std::int64_t> keep;
      for (std::size_t r = 0; r + 1 < ready.size(); ++r) {
        const Pending& p = pending.at(ready[r]);
        if (p.info && now - p.info->published_wall_s <= o.max_queue_s) keep.push_back(ready[r]);
      }
      keep.push_back(ready.back());
      for (auto it = pending.begin(); it != pending.end() && it->first < ready.back();) {
        if (std::find(keep.begin(), keep.end(), it->first) != keep.end()) {
          ++it;
          continue;
        }
        ++c.dropped;
        it = pending.erase(it);
      }
      ready = keep;
    }
    for (std::int64_t k : ready) {
      Pending p = std::move(pending.at(k));
      pending.erase(k);
      ++c.received;
      core::RgbdFrame frame = frame_of(p, k, counted_frames, worker.camera_index(), o.camera);
      ++counted_frames;
      state = NodeState::Running;
      try {
        worker.process(frame, p.truth ? &*p.truth : nullptr, p.info ? p.info->published_wall_s : 0.0, c);
      } catch (const core::InputError& e) {
        reject(e);
      }
    }
    status.tick(state, c, worker.detail());
    // The simulator is done: what is still incomplete a second later will not complete.
    if (board.done("sim")) {
      if (!sim_done_at) sim_done_at = Clock::now();
      if (pending.empty() || Clock::now() - *sim_done_at > std::chrono::seconds(1)) {
        c.dropped += pending.size();
        break;
      }
    }
  }
  worker.drain_link(c);
  dds_wait_for_acks(worker.writer().handle(), DDS_SECS(5));
  status.publish(stop_requested() ? NodeState::Failed : NodeState::Done, c, stop_requested() ? "stopped" : worker.detail());
  status.flush(std::chrono::milliseconds(2000));
  return summary_of(c, worker);
}

}  // namespace mvskel::pipeline::nodes
