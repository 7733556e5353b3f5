#include "mvskel/pipeline/nodes/fusion_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/nodes/clock_guard.hpp"
#include "mvskel/pipeline/nodes/node.hpp"
#include "mvskel/pipeline/nodes/status_board.hpp"

namespace mvskel::pipeline::nodes {
namespace {

namespace msg = network::msg;
namespace topics = network::topics;
using Clock = std::chrono::steady_clock;

#define MVSKEL_FUSION_STATS(X)                                                                                  \
  X(detections_received) X(detections_applied) X(detections_dropped_late) X(skeletons_received)               \
  X(skeletons_associated) X(skeletons_unusable) X(skeletons_rejected) X(skeletons_duplicate) X(tracks_created) \
  X(tracks_removed) X(tracks_refused_full) X(joints_gated_out) X(joints_reset_by_gate) X(chains_mirrored)     \
  X(track_chains_flipped) X(max_tracks_alive) X(joints_reset_by_depth) X(skeletons_explained)            \
  X(bone_length_updates)

// Wall-clock durations in fixed bins, so that memory stays flat however long the node runs:
// quantiles to one bin, the largest exactly.
class MsHistogram {
 public:
  MsHistogram(double bin_ms, std::size_t bins) : bin_ms_(bin_ms), bins_(bins, 0) {}
  void add(double ms) {
    ++bins_[std::min(bins_.size() - 1, static_cast<std::size_t>(std::max(0.0, ms) / bin_ms_))];
    ++count_;
    max_ms_ = std::max(max_ms_, ms);
  }
  // The upper edge of the bin holding quantile q (0 when empty).
  double quantile_ms(double q) const {
    if (count_ == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b)
      if ((seen += bins_[b]) > rank) return std::min(max_ms_, (static_cast<double>(b) + 1.0) * bin_ms_);
    return max_ms_;
  }
  nlohmann::json json() const {
    return {{"p50", quantile_ms(0.5)}, {"p99", quantile_ms(0.99)}, {"max", max_ms_}, {"count", count_}};
  }

 private:
  double bin_ms_;
  std::vector<std::uint64_t> bins_;
  std::uint64_t count_ = 0;
  double max_ms_ = 0.0;
};

}  // namespace

std::string fusion_stats_json(const tracker::fusion::FusionStats& s) {
  nlohmann::json j;
#define MVSKEL_TO_JSON(f) j[#f] = s.f;
  MVSKEL_FUSION_STATS(MVSKEL_TO_JSON)
#undef MVSKEL_TO_JSON
  return j.dump();
}

FusionNodeSummary run_fusion_node(const core::CameraRig& rig, const tracker::fusion::FusionSettings& settings,
                                  const FusionNodeOptions& o) {
  for (const core::RigCamera& c : rig.cameras) topics::check_camera_name(c.name);
  network::Participant participant(o.domain);
  std::vector<std::unique_ptr<network::Reader<msg::SkeletonArray>>> readers;
  network::WaitSet waitset(participant);
  for (const core::RigCamera& c : rig.cameras) {
    readers.push_back(
        std::make_unique<network::Reader<msg::SkeletonArray>>(participant, topics::skeletons(c.name), topics::stream_qos()));
    waitset.attach(*readers.back());
  }
  // The simulated clock wakes the loop too: a paced sim node publishes it every few ms, and each
  // tick may make buffered detections due.
  network::Reader<msg::Clock> clock(participant, topics::kClock, topics::stream_qos());
  waitset.attach(clock);
  network::Writer<msg::SkeletonTrackArray> tracks_writer(participant, topics::kTracks, topics::stream_qos());
  network::Writer<msg::MarkerArray> markers_writer(participant, topics::kMarkers, topics::stream_qos());
  network::Writer<msg::TFMessage> tf_writer(participant, topics::kTfStatic, topics::latched_qos());
  StatusPublisher status(participant, o.name, "fusion", "", rig_names(rig));
  StatusBoard board(participant);
  network::TfStaticOut tf_msg;
  tf_writer.write(tf_msg.build(rig, 0.0));

  tracker::fusion::Fusion fusion(rig, settings);
  network::SkeletonTrackArrayOut tracks_msg;
  network::MarkerArrayOut markers_msg;
  NodeCounters c;
  FusionNodeSummary summary;
  // Each buffered detection's capture wall time (the sim node's or driver's publish, handed to its
  // output for the capture -> track latency) and its arrival here.
  struct Walls {
    double capture_s = 0.0, arrival_s = 0.0;
  };
  std::map<std::pair<int, std::uint64_t>, Walls> wall_of;
  core::io::TrackFrame frame;
  const auto publish = [&](double stamp_s, int camera, std::uint64_t frame_index, double wall) {
    frame.stamp_s = stamp_s;
    frame.camera_index = camera;
    frame.frame_index = frame_index;
    fusion.tracks_at(stamp_s, frame.tracks);
    tracks_writer.write(tracks_msg.build(frame, wall));
    markers_writer.write(markers_msg.build(frame.tracks, stamp_s));
    ++summary.outputs;
    c.published += 2;
  };
  // Per camera: what came, what the fusion applied or refused as late, and its clock as the guard
  // sees it (clock_guard.hpp). The reference clock is the simulated one while a simulator runs.
  struct CameraFigures {
    std::uint64_t received = 0, applied = 0, late = 0, reordered = 0;
    std::uint64_t last_frame = 0;
    bool any = false;
  };
  std::vector<CameraFigures> per_camera(rig.cameras.size());
  // Where a detection's capture -> track latency goes, on the wall clock:
  //   input     from its capture's publish (capture_wall_s) to its arrival here: the images'
  //             transport, the camera node's detector, the skeletons' transport;
  //   hold      from its arrival to its release by the late window;
  //   release   from its capture's publish to its release: input and hold together, which the
  //             capture -> track latency has, plus the tracks' way to their reader;
  //   handling  the node's own time: from taking the message or the clock tick that made it due
  //             to publishing its tracks (the window's hold is a setting, not work).
  MsHistogram input_ms(0.1, 10000), hold_ms(1.0, 10000), release_ms(1.0, 10000), handling_ms(0.01, 5000);
  Clock::time_point handling_from = Clock::now();
  std::optional<Clock::time_point> first_input;
  tracker::fusion::FusionHooks hooks;
  hooks.after_apply = [&](const tracker::fusion::FusionUpdate& u) {
    const core::Detection& d = *u.detection;
    ++per_camera[static_cast<std::size_t>(d.camera_index)].applied;
    const auto it = wall_of.find({d.camera_index, d.frame_index});
    Walls wall;
    if (it != wall_of.end()) {
      wall = it->second;
      wall_of.erase(it);
      const double released_wall_s = network::wall_clock_s();
      hold_ms.add(1000.0 * (released_wall_s - wall.arrival_s));
      if (wall.capture_s > 0.0) release_ms.add(1000.0 * (released_wall_s - wall.capture_s));
    }
    publish(d.stamp_s, d.camera_index, d.frame_index, wall.capture_s);
    handling_ms.add(std::chrono::duration<double, std::milli>(Clock::now() - handling_from).count());
  };
  fusion.set_hooks(hooks);

  ClockGuard guard(rig.cameras.size(), {o.clock_tolerance_s.value_or(settings.late_window_s / 2.0), o.clock_window_s});
  bool scene_clock = false;
  // Paced and live, detections are released by the reference clock (a detection waits the late
  // window and no longer). In lockstep by the data alone, as `bench` releases them: lockstep
  // promises bench's exact result, nothing there waits in real time, and the clock could only
  // differ (its rt/clock is each capture's ready time, the later of its depth and colour stamps,
  // so a capture whose depth came more than the window after its colour would be refused).
  bool released_by_clock = false;
  double input_span_s = 0.0;
  const auto detail = [&] {
    nlohmann::json cameras = nlohmann::json::object();
    const double typical = guard.typical_latency_s();
    for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
      const CameraFigures& f = per_camera[i];
      const CameraClockState& k = guard.camera(i);
      nlohmann::json j = {{"received", f.received}, {"applied", f.applied}, {"dropped_late", f.late},
                          {"reordered", f.reordered}, {"clock_corrected", k.corrected}};
      if (k.seen) {
        j["clock_ahead_s"] = typical - k.offset_s;
        j["max_correction_s"] = k.max_correction_s;
      }
      cameras[rig.cameras[i].name] = j;
    }
    return nlohmann::json{{"fusion", nlohmann::json::parse(fusion_stats_json(fusion.stats()))},
                          {"cameras", cameras},
                          {"clock", scene_clock ? "simulated" : "wall"},
                          {"release", released_by_clock ? "clock" : "data"},
                          {"typical_latency_s", typical},
                          {"handling_ms", handling_ms.json()},
                          {"input_ms", input_ms.json()},
                          {"hold_ms", hold_ms.json()},
                          {"release_ms", release_ms.json()},
                          {"skeleton_messages_per_s", input_span_s > 0 ? static_cast<double>(c.received) / input_span_s : 0.0}}
        .dump();
  };
  std::set<std::string> warned;  // one log line per camera (or per disagreeing node)
  const auto warn = [&](const std::string& key, const std::string& line) {
    if (warned.insert(key).second) std::cerr << "fusion-node: " << line << "\n";
  };
  NodeState state = NodeState::Starting;
  std::optional<Clock::time_point> cameras_done_at;
  auto last_input = Clock::now();
  auto next_timed = Clock::now();
  double scene_now_s = 0.0;
  const auto reference_now_s = [&] { return scene_clock ? scene_now_s : network::wall_clock_s(); };
  const std::chrono::milliseconds idle_wait(o.rate_hz > 0 ? std::max(1, static_cast<int>(500.0 / o.rate_hz)) : 100);
  while (!stop_requested()) {
    // On the wall clock nothing else wakes the loop when a detection falls due: wait until then
    // (to the millisecond, rounded up). The simulated clock's ticks wake it by themselves.
    std::chrono::milliseconds wait = idle_wait;
    if (released_by_clock && !scene_clock) {
      const double due_in_ms = std::ceil(1000.0 * (fusion.next_release_s() - network::wall_clock_s()));
      if (due_in_ms < static_cast<double>(idle_wait.count()))
        wait = std::chrono::milliseconds(std::max<long long>(0, static_cast<long long>(due_in_ms)));
    }
    waitset.wait(wait);
    board.poll(std::chrono::milliseconds(0));
    clock.take([&](const msg::Clock& m) {
      scene_now_s = std::max(scene_now_s, network::seconds(m.clock));
      scene_clock = true;
    });
    for (std::size_t i = 0; i < readers.size(); ++i) {
      handling_from = Clock::now();
      readers[i]->take([&](const msg::SkeletonArray& m) {
        ++c.received;
        last_input = Clock::now();
        if (!first_input) first_input = last_input;
        input_span_s = std::chrono::duration<double>(last_input - *first_input).count();
        const std::string& camera = rig.cameras[i].name;
        core::Detection d;
        try {
          d = network::detection_of(m, readers[i]->topic());
        } catch (const core::InputError& e) {
          ++c.rejected;
          warn("bad:" + camera, std::string("dropped a malformed message of camera ") + camera + ": " + e.what() +
                                    " (further ones counted, not logged)");
          return;
        }
        if (d.camera_name != camera || d.camera_index != static_cast<int>(i)) {
          ++c.rejected;
          warn("camera:" + camera, "dropped a message on " + readers[i]->topic() + " that names camera '" + d.camera_name +
                                       "' (index " + std::to_string(d.camera_index) + "), not rig camera " +
                                       std::to_string(i) + " '" + camera + "' (further ones counted, not logged)");
          return;
        }
        for (const core::DetectedSkeleton& s : d.skeletons)
          for (const core::DetectedJoint& j : s.joints)
            if (j.valid && !(j.p_camera_m.z() > 0.0)) {
              ++c.rejected;
              warn("depth:" + camera, "dropped a message of camera " + camera +
                                          " with a valid joint behind the camera (further ones counted, not logged)");
              return;
            }
        CameraFigures& f = per_camera[i];
        ++f.received;
        if (f.any && d.frame_index < f.last_frame) ++f.reordered;
        f.last_frame = std::max(f.last_frame, d.frame_index);
        f.any = true;
        d.stamp_s = guard.stamp_to_fuse(i, d.stamp_s, reference_now_s());
        const double arrival_wall_s = network::wall_clock_s();
        if (m.capture_wall_s > 0.0) input_ms.add(1000.0 * (arrival_wall_s - m.capture_wall_s));
        wall_of[{d.camera_index, d.frame_index}] = {m.capture_wall_s, arrival_wall_s};
        if (!fusion.push(d)) {
          ++c.dropped;
          ++f.late;
          wall_of.erase({d.camera_index, d.frame_index});
        }
        ++c.processed;
        c.last_camera_index = d.camera_index;
        c.last_frame_index = d.frame_index;
        state = NodeState::Running;
        // Lockstep: the sim node waits for this before its next capture.
        if (o.lockstep) status.publish(state, c, "");
      });
    }
    // The clock releases what the window has passed, once it is known to be on the stamps' base.
    released_by_clock = !o.lockstep && guard.agrees_within(settings.late_window_s);
    if (released_by_clock) {
      handling_from = Clock::now();
      fusion.advance_to(reference_now_s());
    }
    if (o.rate_hz > 0.0 && Clock::now() >= next_timed) {
      next_timed += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
      if (state == NodeState::Running) publish(scene_now_s, -1, 0, 0.0);
    }
    // Ready once the tracks reach their expected readers; the camera nodes check that their
    // skeletons reach this node before they say they are ready.
    if (state == NodeState::Starting && tracks_writer.matched_readers() >= o.expect_readers) state = NodeState::Ready;
    for (const auto& [node, s] : board.latest())
      if (!s.rig.empty() && s.rig != rig_names(rig))
        warn("rig:" + node, "node " + node + " was started with cameras " + s.rig + ", this node with " + rig_names(rig));
    if (status.due(state)) status.publish(state, c, detail());
    // The run is over once the simulator and every camera node are done, or when the simulator is
    // done and nothing has come for idle_s (a camera node that died).
    if (board.done("sim")) {
      bool cameras_done = true;
      for (const core::RigCamera& cam : rig.cameras)
        cameras_done = cameras_done && (board.done("camera:" + cam.name) || !board.ready("camera:" + cam.name));
      const bool idle = Clock::now() - last_input > std::chrono::duration<double>(o.idle_s);
      // A camera node says Done only once its skeletons are acknowledged, but the Done travels on
      // another writer than the skeletons, so it may overtake the last of them (a replayed
      // recording publishes both as fast as they were recorded): the node keeps taking skeletons
      // for 200 ms after the last camera said Done.
      if (cameras_done && !cameras_done_at) cameras_done_at = Clock::now();
      if ((cameras_done && Clock::now() - *cameras_done_at > std::chrono::milliseconds(200)) || idle) break;
    }
  }
  handling_from = Clock::now();
  fusion.flush();
  summary.stats = fusion.stats();
  summary.rejected = c.rejected;
  dds_wait_for_acks(tracks_writer.handle(), DDS_SECS(5));
  status.publish(stop_requested() ? NodeState::Failed : NodeState::Done, c, detail());
  status.flush(std::chrono::milliseconds(2000));
  return summary;
}

}  // namespace mvskel::pipeline::nodes
