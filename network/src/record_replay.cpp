#include "mvskel/network/record_replay.hpp"

#include <memory>
#include <optional>
#include <set>
#include <thread>

#include "mvskel/core/error.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/raw_topic.hpp"
#include "mvskel/network/recording.hpp"
#include "mvskel/network/topics.hpp"

namespace mvskel::network::recording {
namespace {

using Clock = std::chrono::steady_clock;

mcap::Timestamp wall_ns() {
  return static_cast<mcap::Timestamp>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// NodeStatus.state of a node that has finished (network/msg/NodeStatus.msg).
constexpr std::uint8_t kStateDone = 3;

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at <= s.size()) {
    const std::size_t end = std::min(s.find(',', at), s.size());
    if (end > at) out.push_back(s.substr(at, end - at));
    at = end + 1;
  }
  return out;
}

}  // namespace

RecordSummary record(const std::filesystem::path& out, const RecordOptions& o) {
  const std::set<std::string> wanted(o.topics.begin(), o.topics.end());
  for (const std::string& t : wanted) topic_spec(dds_topic_name(t));  // InputError for a topic not the network's
  Participant participant(o.domain);
  RawWaitSet waitset(participant);
  struct Subscription {
    TopicSpec spec;
    std::unique_ptr<RawReader> reader;
    bool recorded;
  };
  std::vector<Subscription> subs;
  std::set<std::string> subscribed;
  const auto subscribe = [&](const TopicSpec& t) {
    if (!subscribed.insert(t.dds_topic).second) return;
    // Readers ask for the QoS the writers offer: reliable, with the writer's history depth.
    auto reader = std::make_unique<RawReader>(participant, t.dds_topic, t.descriptor, t.qos);
    waitset.attach(*reader);
    subs.push_back({t, std::move(reader), wanted.empty() || wanted.count(ros_topic_name(t.dds_topic)) > 0});
  };
  std::set<std::string> cameras(o.cameras.begin(), o.cameras.end());
  for (const TopicSpec& t : network_topics(o.cameras)) subscribe(t);

  RecordingWriter writer(out, o.mcap);
  if (o.on_ready) o.on_ready();
  const Clock::time_point start = Clock::now();
  Clock::time_point last_message = start;
  bool sim_done = false;
  std::vector<RawSample> samples;
  for (;;) {
    if (o.stop && o.stop()) break;
    if (o.max_duration_s > 0 && seconds_since(start) >= o.max_duration_s) break;
    if (sim_done && seconds_since(last_message) >= o.after_done_s) break;
    waitset.wait(std::chrono::milliseconds(50));
    std::vector<std::string> new_cameras;
    for (std::size_t i = 0; i < subs.size(); ++i) {
      samples.clear();
      if (subs[i].reader->take(samples) == 0) continue;
      last_message = Clock::now();
      const bool is_status = subs[i].spec.dds_topic == topics::kStatus;
      for (const RawSample& s : samples) {
        if (is_status) {
          try {
            const Decoded<msg::NodeStatus> status(s.cdr);
            if (status->role && std::string(status->role) == "sim" && status->state == kStateDone) sim_done = true;
            if (o.cameras.empty() && status->rig)
              for (const std::string& c : split_names(status->rig))
                if (cameras.insert(c).second) new_cameras.push_back(c);
          } catch (const CdrError&) {
            // Not a status this recorder can read (another program's writer): recorded as it came.
          }
        }
        if (subs[i].recorded)
          writer.write(subs[i].spec, s.cdr, wall_ns(), s.source_time_ns > 0 ? static_cast<mcap::Timestamp>(s.source_time_ns) : 0);
      }
    }
    for (const std::string& c : new_cameras) {
      try {
        for (const TopicSpec& t : network_topics({c})) subscribe(t);
      } catch (const core::InputError&) {
        // A node's rig names a camera that cannot name a topic: that node has no such topics.
      }
    }
  }
  writer.close();
  RecordSummary summary;
  summary.message_counts = writer.message_counts();
  summary.messages = writer.statistics().message_count;
  summary.chunks = writer.statistics().chunk_count;
  summary.bytes = writer.bytes_written();
  summary.duration_s = seconds_since(start);
  summary.sim_done = sim_done;
  return summary;
}

ReplaySummary replay(const std::filesystem::path& file, const ReplayOptions& o) {
  if (!(o.speed > 0)) throw std::invalid_argument("replay: speed must be > 0");
  const mcap::Reader reader(file);
  const std::set<std::string> wanted(o.topics.begin(), o.topics.end());
  for (const std::string& t : wanted)
    if (!reader.channel_of(t)) throw core::InputError({file.string()}, "has no channel of topic " + t);
  Participant participant(o.domain);
  std::map<std::uint16_t, std::unique_ptr<RawWriter>> writers;
  std::map<std::uint16_t, std::string> names;
  for (const auto& [id, channel] : reader.channels()) {
    if (!wanted.empty() && !wanted.count(channel.topic)) continue;
    if (channel.message_encoding != "cdr")
      throw core::InputError({file.string()}, "channel " + std::to_string(id) + " (" + channel.topic + ") is encoded as '" +
                                                  channel.message_encoding + "', not cdr");
    TopicSpec spec;
    try {
      spec = topic_spec(dds_topic_name(channel.topic));
    } catch (const core::InputError& e) {
      throw core::InputError({file.string()}, "channel " + std::to_string(id) + ": " + e.message());
    }
    writers.emplace(id, std::make_unique<RawWriter>(participant, spec.dds_topic, spec.descriptor, spec.qos));
    names.emplace(id, channel.topic);
  }
  // Discovery: publish only once the consumers are there (a volatile reader misses what came
  // before it matched).
  const Clock::time_point wait_start = Clock::now();
  for (;;) {
    int matched = 0;
    for (const auto& [id, w] : writers) matched += w->matched_readers();
    if (matched >= o.expect_readers || seconds_since(wait_start) >= o.wait_s || (o.stop && o.stop())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(o.settle_s));

  std::set<std::uint16_t> channels;
  for (const auto& [id, w] : writers) channels.insert(id);
  ReplaySummary summary;
  const Clock::time_point start = Clock::now();
  if (channels.empty()) return summary;
  mcap::MessageCursor cursor = reader.messages(channels);
  std::optional<mcap::Timestamp> first;
  while (cursor.next()) {
    if (o.stop && o.stop()) break;
    const mcap::MessageView& m = cursor.message();
    if (!first) first = m.log_time;
    const double due_s = static_cast<double>(m.log_time - *first) * 1e-9 / o.speed;
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due_s));
    std::this_thread::sleep_until(due);
    try {
      writers.at(m.channel_id)->write(m.data);
    } catch (const CdrError& e) {
      throw core::InputError({file.string()}, "byte " + std::to_string(m.chunk_offset) + " (Chunk), message at " +
                                                  std::to_string(m.record_offset) + " on " + names.at(m.channel_id) +
                                                  ": " + e.what());
    }
    ++summary.message_counts[names.at(m.channel_id)];
    ++summary.messages;
  }
  // Reliable writers: every reader has what was sent before the writers go.
  for (const auto& [id, w] : writers) w->wait_for_acks(std::chrono::seconds(5));
  summary.duration_s = seconds_since(start);
  return summary;
}

}  // namespace mvskel::network::recording
