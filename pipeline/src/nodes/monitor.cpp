#include "mvskel/pipeline/nodes/monitor.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <utility>

#include "mvskel/network/convert.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"
#include "mvskel/pipeline/scene_settings.hpp"
#include "mvskel/tracker/fusion/chi_square.hpp"

namespace mvskel::pipeline::nodes {
namespace {

namespace msg = network::msg;
namespace topics = network::topics;
using Key = std::pair<int, std::uint64_t>;  // (camera index, frame index)

struct Truth {
  double stamp_s = 0.0;
  std::vector<core::PersonPose> people;
};

// A node the supervisor killed and restarted, and what it did after.
struct Restart {
  std::string node;
  double killed_wall_s = 0.0, killed_scene_s = 0.0;
  std::optional<double> restarted_wall_s, first_output_wall_s;
  std::optional<double> first_track_stamp_s, reacquired_stamp_s;  // fusion: tracks again, every person tracked
};

// Whether every person of `truth` has a validated track whose chest is within `gate_m` of theirs.
bool everyone_tracked(const std::vector<core::TrackEstimate>& tracks, const std::vector<core::PersonPose>& truth,
                      double gate_m) {
  for (const core::PersonPose& p : truth) {
    const Eigen::Vector3d chest = p.p_world_m[static_cast<std::size_t>(core::Joint::Chest)];
    bool found = false;
    for (const core::TrackEstimate& t : tracks) {
      const core::JointEstimate& j = t.joints[static_cast<std::size_t>(core::Joint::Chest)];
      found = found || (t.validated && j.present && (j.p_world_m - chest).norm() <= gate_m);
    }
    if (!found) return false;
  }
  return true;
}

}  // namespace

struct Monitor::Impl {
  const sim::scene::Scene& scene;
  BenchOptions options;
  core::CameraRig rig;
  tracker::fusion::FusionSettings fusion;
  network::Participant participant;
  network::Reader<msg::GroundTruth> truth_reader;
  network::Reader<msg::SkeletonTrackArray> tracks_reader;
  std::vector<std::unique_ptr<network::Reader<msg::SkeletonArray>>> skeleton_readers;
  network::WaitSet waitset;
  StatusBoard board;
  StatusPublisher status;
  BenchResult result;
  RunScorer scorer;

  std::map<Key, Truth> truth;                          // by capture
  std::map<std::uint64_t, Key> sequence;               // capture order -> capture
  std::map<Key, core::Detection> detections;           // received, not yet scored
  std::map<int, std::uint64_t> newest_frame;           // per camera: the newest detection's frame
  std::uint64_t next_raw = 0;                          // the next capture (in order) to score raw
  std::deque<std::pair<core::io::TrackFrame, double>> track_queue;  // (tracks, receive wall) in order
  std::uint64_t timed_outputs = 0, skeleton_messages = 0, track_messages = 0, truth_messages = 0;
  std::uint64_t raw_missing = 0;
  std::vector<double> latencies_ms;  // capture published -> its tracks received, wall clock
  double first_wall = 0.0, last_wall = 0.0;
  double scene_now_s = 0.0;
  std::vector<std::vector<double>> skeleton_stamps;  // per rig camera: the capture stamps that came
  std::vector<std::uint64_t> missing_per_camera;
  std::vector<Restart> restarts;

  Impl(const sim::scene::Scene& s, const BenchOptions& o, const std::string& backend,
       const network::DomainSettings& domain)
      : scene(s), options(o), rig(s.tracker_rig()), fusion(fusion_settings(s, backend)), participant(domain),
        truth_reader(participant, topics::kGroundTruth, topics::stream_qos()),
        tracks_reader(participant, topics::kTracks, topics::stream_qos()), waitset(participant), board(participant),
        status(participant, "monitor", "monitor", "", rig_names(rig)),
        scorer(result, s.true_rig(), rig, fusion.maf_windows, o, camera_depth_ranges(s, o.cameras)) {
    result.scene_name = s.path.stem().string();
    result.backend = backend;
    waitset.attach(truth_reader);
    waitset.attach(tracks_reader);
    skeleton_stamps.resize(rig.cameras.size());
    missing_per_camera.resize(rig.cameras.size());
    for (const core::RigCamera& c : rig.cameras) {
      skeleton_readers.push_back(
          std::make_unique<network::Reader<msg::SkeletonArray>>(participant, topics::skeletons(c.name), topics::stream_qos()));
      waitset.attach(*skeleton_readers.back());
    }
  }

  void take() {
    const double now = network::wall_clock_s();
    truth_reader.take([&](const msg::GroundTruth& m) {
      ++truth_messages;
      const Key k{m.camera_index, m.frame_index};
      truth[k] = {m.stamp_s, network::people_of(m)};
      sequence[m.capture_sequence] = k;
      scene_now_s = std::max(scene_now_s, m.stamp_s);
    });
    for (const auto& r : skeleton_readers)
      r->take([&](const msg::SkeletonArray& m) {
        ++skeleton_messages;
        core::Detection d = network::detection_of(m, r->topic());
        const auto& name = d.camera_name;
        for (Restart& x : restarts)
          if (x.node == "camera-" + name && x.restarted_wall_s && !x.first_output_wall_s) x.first_output_wall_s = now;
        // The truth's stamp of the capture: a camera's own stamps may be off (an injected clock fault).
        const auto t = truth.find({d.camera_index, d.frame_index});
        if (d.camera_index >= 0 && static_cast<std::size_t>(d.camera_index) < skeleton_stamps.size())
          skeleton_stamps[static_cast<std::size_t>(d.camera_index)].push_back(t == truth.end() ? d.stamp_s
                                                                                              : t->second.stamp_s);
        newest_frame[d.camera_index] = std::max(newest_frame[d.camera_index], d.frame_index);
        detections[{d.camera_index, d.frame_index}] = std::move(d);
      });
    tracks_reader.take([&](const msg::SkeletonTrackArray& m) {
      ++track_messages;
      if (first_wall == 0.0) first_wall = now;
      last_wall = now;
      if (m.camera_index < 0) {  // a timed output: for live users, not what bench scores
        ++timed_outputs;
        return;
      }
      if (m.capture_wall_s > 0.0) latencies_ms.push_back(1000.0 * (now - m.capture_wall_s));
      for (Restart& x : restarts)
        if (x.node == "fusion" && x.restarted_wall_s && !x.first_output_wall_s) x.first_output_wall_s = now;
      track_queue.emplace_back(network::track_frame_of(m, tracks_reader.topic()), now);
    });
  }

  // Raw skeletons in capture order; a capture whose detection will not come (its camera has sent
  // a later frame, or the run is over) is passed over.
  void score_raw(bool final) {
    for (auto s = sequence.find(next_raw); s != sequence.end(); s = sequence.find(next_raw)) {
      const Key k = s->second;
      const auto d = detections.find(k);
      if (d == detections.end()) {
        const auto newest = newest_frame.find(k.first);
        if (!final && (newest == newest_frame.end() || newest->second <= k.second)) return;
        ++raw_missing;
        if (k.first >= 0 && static_cast<std::size_t>(k.first) < missing_per_camera.size())
          ++missing_per_camera[static_cast<std::size_t>(k.first)];
      } else {
        const Truth& t = truth.at(k);
        scorer.add_detection(d->second, t.people);
        ++result.detections;
        detections.erase(d);
      }
      ++next_raw;
    }
  }

  // Tracks in the order they came, each once its capture's truth is known.
  void score_tracks() {
    while (!track_queue.empty()) {
      const core::io::TrackFrame& f = track_queue.front().first;
      const auto t = truth.find({f.camera_index, f.frame_index});
      if (t == truth.end()) return;
      scorer.add_tracks(f.stamp_s, f.tracks, t->second.people);
      for (Restart& x : restarts) {
        if (x.node != "fusion" || !x.restarted_wall_s || track_queue.front().second < *x.restarted_wall_s) continue;
        if (!x.first_track_stamp_s) x.first_track_stamp_s = t->second.stamp_s;
        if (!x.reacquired_stamp_s && everyone_tracked(f.tracks, t->second.people, options.mot_gate_m))
          x.reacquired_stamp_s = t->second.stamp_s;
      }
      track_queue.pop_front();
    }
  }
};

Monitor::Monitor(const sim::scene::Scene& scene, const BenchOptions& options, const std::string& backend,
                 const network::DomainSettings& domain)
    : impl_(std::make_unique<Impl>(scene, options, backend, domain)) {}

Monitor::~Monitor() = default;

void Monitor::poll(std::chrono::milliseconds wait) {
  Impl& m = *impl_;
  m.waitset.wait(wait);
  m.board.poll(std::chrono::milliseconds(0));
  m.take();
  m.score_raw(false);
  m.score_tracks();
  NodeCounters c;
  c.received = m.skeleton_messages + m.track_messages + m.truth_messages;
  c.processed = m.result.detections + m.result.stamp_of_frame.size();
  m.status.tick(inputs_matched() ? NodeState::Running : NodeState::Starting, c);
}

bool Monitor::inputs_matched() const {
  const Impl& m = *impl_;
  bool ok = m.truth_reader.matched_writers() > 0 && m.tracks_reader.matched_writers() > 0;
  for (const auto& r : m.skeleton_readers) ok = ok && r->matched_writers() > 0;
  return ok;
}

bool Monitor::finished() const { return impl_->board.done("fusion") && impl_->track_queue.empty(); }

const StatusBoard& Monitor::board() const { return impl_->board; }

double Monitor::scene_time_s() const { return impl_->scene_now_s; }

void Monitor::note_kill(const std::string& node, double wall_s) {
  Restart r;
  r.node = node;
  r.killed_wall_s = wall_s;
  r.killed_scene_s = impl_->scene_now_s;
  impl_->restarts.push_back(r);
}

void Monitor::note_restart(const std::string& node, double wall_s) {
  for (auto it = impl_->restarts.rbegin(); it != impl_->restarts.rend(); ++it)
    if (it->node == node && !it->restarted_wall_s) {
      it->restarted_wall_s = wall_s;
      return;
    }
}

BenchResult Monitor::result() {
  Impl& m = *impl_;
  m.take();
  m.score_raw(true);
  m.score_tracks();
  BenchResult& r = m.result;
  for (double l : m.latencies_ms) r.latency_ms.add(l);
  std::vector<double> sorted = m.latencies_ms;
  std::sort(sorted.begin(), sorted.end());
  const auto quantile = [&](double q) {
    return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
  };
  nlohmann::json nodes = nlohmann::json::object();
  double duration_s = m.options.duration_s.value_or(m.scene.duration_s);
  for (const auto& [name, s] : m.board.latest()) {
    nodes[name] = {{"role", s.role}, {"state", state_name(s.state)}, {"cpu_s", s.cpu_s}, {"rss_mb", s.rss_mb},
                   {"received", s.counters.received}, {"processed", s.counters.processed},
                   {"published", s.counters.published}, {"dropped", s.counters.dropped},
                   {"rejected", s.counters.rejected}};
    if (s.role == "camera" && !s.detail.empty()) {
      const nlohmann::json d = nlohmann::json::parse(s.detail, nullptr, false);
      if (d.is_object()) nodes[name]["faults"] = d;
    }
    if (s.role == "sim" && !s.detail.empty()) {
      const nlohmann::json d = nlohmann::json::parse(s.detail, nullptr, false);
      if (d.is_object()) {
        r.captures = d.value("captures", std::size_t{0});
        nodes[name]["wall_s"] = d.value("wall_s", 0.0);
        nodes[name]["max_lag_s"] = d.value("max_lag_s", 0.0);
        nodes[name]["mean_lag_s"] = d.value("mean_lag_s", 0.0);
      }
    }
    if (s.role == "fusion" && !s.detail.empty()) {
      const nlohmann::json all = nlohmann::json::parse(s.detail, nullptr, false);
      if (all.is_object() && all.contains("fusion")) {
        const nlohmann::json& d = all["fusion"];
        nodes[name]["cameras"] = all.value("cameras", nlohmann::json::object());
        for (const char* key : {"clock", "release"}) nodes[name][key] = all.value(key, "");
        for (const char* key : {"input_ms", "hold_ms", "release_ms", "handling_ms"})
          nodes[name][key] = all.value(key, nlohmann::json::object());
        nodes[name]["skeleton_messages_per_s"] = all.value("skeleton_messages_per_s", 0.0);
#define MVSKEL_FROM_JSON(f) r.fusion_stats.f = d.value(#f, decltype(r.fusion_stats.f){});
        MVSKEL_FROM_JSON(detections_received) MVSKEL_FROM_JSON(detections_applied)
        MVSKEL_FROM_JSON(detections_dropped_late) MVSKEL_FROM_JSON(skeletons_received)
        MVSKEL_FROM_JSON(skeletons_associated) MVSKEL_FROM_JSON(skeletons_unusable)
        MVSKEL_FROM_JSON(skeletons_rejected) MVSKEL_FROM_JSON(skeletons_duplicate)
        MVSKEL_FROM_JSON(tracks_created) MVSKEL_FROM_JSON(tracks_removed) MVSKEL_FROM_JSON(tracks_refused_full)
        MVSKEL_FROM_JSON(joints_gated_out) MVSKEL_FROM_JSON(joints_reset_by_gate)
        MVSKEL_FROM_JSON(chains_mirrored) MVSKEL_FROM_JSON(track_chains_flipped)
        MVSKEL_FROM_JSON(max_tracks_alive)
        MVSKEL_FROM_JSON(joints_reset_by_depth) MVSKEL_FROM_JSON(skeletons_explained)
        MVSKEL_FROM_JSON(bone_length_updates)
#undef MVSKEL_FROM_JSON
      }
    }
  }
  nlohmann::json cameras = nlohmann::json::object();
  for (std::size_t i = 0; i < m.rig.cameras.size(); ++i) {
    std::vector<double>& stamps = m.skeleton_stamps[i];
    std::sort(stamps.begin(), stamps.end());
    double gap = 0.0;
    for (std::size_t k = 1; k < stamps.size(); ++k) gap = std::max(gap, stamps[k] - stamps[k - 1]);
    cameras[m.rig.cameras[i].name] = {{"skeletons", stamps.size()}, {"captures_missing", m.missing_per_camera[i]},
                                      {"longest_gap_s", gap}};
  }
  nlohmann::json restarts = nlohmann::json::array();
  const auto after = [](const std::optional<double>& t, const std::optional<double>& from) -> nlohmann::json {
    if (!t || !from) return nullptr;
    return *t - *from;
  };
  for (const Restart& x : m.restarts) {
    nlohmann::json j = {{"node", x.node}, {"killed_at_scene_s", x.killed_scene_s},
                        {"restarted_after_s", after(x.restarted_wall_s, x.killed_wall_s)},
                        {"first_output_after_restart_s", after(x.first_output_wall_s, x.restarted_wall_s)}};
    if (x.node == "fusion") j["everyone_tracked_after_s"] = after(x.reacquired_stamp_s, x.first_track_stamp_s);
    restarts.push_back(j);
  }
  const double span = m.last_wall - m.first_wall;
  r.cameras_used = m.options.cameras.empty() ? static_cast<int>(m.scene.cameras.size())
                                             : static_cast<int>(m.options.cameras.size());
  r.info = {{"scene", m.scene.path.string()}, {"seed", m.scene.seed}, {"duration_s", duration_s},
            {"cameras", r.cameras_used}, {"people", m.scene.people.size()}, {"backend", r.backend},
            {"captures", r.captures},
            {"gate_chi2", tracker::fusion::chi_square_quantile(m.fusion.association.gate_probability, 2)}};
  r.info["network"] = {{"nodes", nodes},
                       {"latency_capture_to_track_ms",
                        {{"p50", quantile(0.5)}, {"p99", quantile(0.99)}, {"max", sorted.empty() ? 0.0 : sorted.back()},
                         {"mean", r.latency_ms.count() ? r.latency_ms.mean() : 0.0}, {"count", sorted.size()}}},
                       {"messages", {{"skeletons", m.skeleton_messages}, {"tracks", m.track_messages},
                                     {"timed_tracks", m.timed_outputs}, {"ground_truth", m.truth_messages}}},
                       {"track_messages_per_s", span > 0 ? static_cast<double>(m.track_messages) / span : 0.0},
                       {"raw_detections_missing", m.raw_missing},
                       {"cameras", cameras},
                       {"restarts", restarts}};
  return std::move(r);
}

}  // namespace mvskel::pipeline::nodes
