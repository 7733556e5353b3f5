#include "mvskel/pipeline/nodes/fusion_node.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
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
  X(track_chains_flipped) X(max_tracks_alive)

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
  network::Writer<msg::SkeletonTrackArray> tracks_writer(participant, topics::kTracks, topics::stream_qos());
  network::Writer<msg::MarkerArray> markers_writer(participant, topics::kMarkers, topics::stream_qos());
  network::Writer<msg::TFMessage> tf_writer(participant, topics::kTfStatic, topics::latched_qos());
  network::Reader<msg::Clock> clock(participant, topics::kClock, topics::stream_qos());
  StatusPublisher status(participant, o.name, "fusion", "", rig_names(rig));
  StatusBoard board(participant);
  network::TfStaticOut tf_msg;
  tf_writer.write(tf_msg.build(rig, 0.0));

  tracker::fusion::Fusion fusion(rig, settings);
  network::SkeletonTrackArrayOut tracks_msg;
  network::MarkerArrayOut markers_msg;
  NodeCounters c;
  FusionNodeSummary summary;
  // The capture wall time of each buffered detection, handed to its output for latency figures.
  std::map<std::pair<int, std::uint64_t>, double> wall_of;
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
  tracker::fusion::FusionHooks hooks;
  hooks.after_apply = [&](const tracker::fusion::FusionUpdate& u) {
    const core::Detection& d = *u.detection;
    const auto it = wall_of.find({d.camera_index, d.frame_index});
    const double wall = it == wall_of.end() ? 0.0 : it->second;
    if (it != wall_of.end()) wall_of.erase(it);
    publish(d.stamp_s, d.camera_index, d.frame_index, wall);
  };
  fusion.set_hooks(hooks);

  // Each camera's apparent clock offset: the smallest (arrival wall time - capture stamp) over its
  // last few hundred messages (the least delayed ones), relative to the median camera's. With
  // synchronised clocks they agree to the network's latency jitter; a camera whose clock is ahead
  // by 0.2 s shows -0.2 s.
  constexpr std::size_t kOffsetWindow = 300;
  std::vector<std::deque<double>> arrival_minus_stamp(rig.cameras.size());
  const auto clock_offsets = [&] {
    std::vector<std::pair<std::string, double>> mins;
    for (std::size_t i = 0; i < rig.cameras.size(); ++i)
      if (!arrival_minus_stamp[i].empty())
        mins.emplace_back(rig.cameras[i].name,
                          *std::min_element(arrival_minus_stamp[i].begin(), arrival_minus_stamp[i].end()));
    nlohmann::json j = nlohmann::json::object();
    if (mins.empty()) return j;
    std::vector<double> values;
    for (const auto& m : mins) values.push_back(m.second);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    const double median = values[values.size() / 2];
    for (const auto& [name, v] : mins) j[name] = v - median;
    return j;
  };
  const auto detail = [&] {
    return nlohmann::json{{"fusion", nlohmann::json::parse(fusion_stats_json(fusion.stats()))},
                          {"clock_offsets_s", clock_offsets()}}
        .dump();
  };
  std::set<std::string> warned;  // one log line per camera (or per disagreeing node)
  const auto warn = [&](const std::string& key, const std::string& line) {
    if (warned.insert(key).second) std::cerr << "fusion-node: " << line << "\n";
  };
  NodeState state = NodeState::Starting;
  std::optional<Clock::time_point> sim_done_at;
  auto last_input = Clock::now();
  auto next_timed = Clock::now();
  double scene_now_s = 0.0;
  while (!stop_requested()) {
    waitset.wait(std::chrono::milliseconds(o.rate_hz > 0 ? std::max(1, static_cast<int>(500.0 / o.rate_hz)) : 100));
    board.poll(std::chrono::milliseconds(0));
    clock.take([&](const msg::Clock& m) { scene_now_s = std::max(scene_now_s, network::seconds(m.clock)); });
    for (std::size_t i = 0; i < readers.size(); ++i) {
      readers[i]->take([&](const msg::SkeletonArray& m) {
        ++c.received;
        last_input = Clock::now();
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
        auto& window = arrival_minus_stamp[i];
        window.push_back(network::wall_clock_s() - d.stamp_s);
        if (window.size() > kOffsetWindow) window.pop_front();
        wall_of[{d.camera_index, d.frame_index}] = m.capture_wall_s;
        if (!fusion.push(d)) {
          ++c.dropped;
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
      if (!sim_done_at) sim_done_at = Clock::now();
      bool cameras_done = true;
      for (const core::RigCamera& cam : rig.cameras)
        cameras_done = cameras_done && (board.done("camera:" + cam.name) || !board.ready("camera:" + cam.name));
      const bool idle = Clock::now() - last_input > std::chrono::duration<double>(o.idle_s);
      // Statuses are polled before the skeletons are taken, and a camera node says Done only once
      // its skeletons are acknowledged: everything it sent has been taken by now.
      if ((cameras_done && Clock::now() - *sim_done_at > std::chrono::milliseconds(200)) || idle) break;
    }
  }
  fusion.flush();
  summary.stats = fusion.stats();
  summary.rejected = c.rejected;
  dds_wait_for_acks(tracks_writer.handle(), DDS_SECS(5));
  status.publish(stop_requested() ? NodeState::Failed : NodeState::Done, c, detail());
  status.flush(std::chrono::milliseconds(2000));
  return summary;
}

}  // namespace mvskel::pipeline::nodes
