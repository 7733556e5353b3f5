#pragma once
// Recording the camera network into an MCAP file (recording.hpp's conventions), and replaying one
// onto the network as if live. `mvskel record` and `mvskel replay` are thin shells around these;
// `launch --record` and a camera node's `--source run.mcap` can call them or the parts they use.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mvskel/network/dds.hpp"
#include "mvskel/network/mcap.hpp"

namespace mvskel::network::recording {

struct RecordOptions {
  DomainSettings domain;
  // The cameras whose topics to record; empty: learnt from the nodes' statuses (each carries the
  // camera names it was started with), so topics of a camera are recorded from its nodes' start.
  std::vector<std::string> cameras;
  // ROS topic names to record ("/mvskel/tracks"); empty: every topic of docs/network.md.
  std::vector<std::string> topics;
  // Once the sim node's status says done, stop after this long without a message (s).
  double after_done_s = 2.0;  // the nodes publish their status at least once a second
  double max_duration_s = 0.0;  // 0: no limit
  mcap::WriterOptions mcap;
  std::function<bool()> stop;      // polled every 50 ms: true ends the recording (SIGINT, SIGTERM)
  std::function<void()> on_ready;  // once subscribed
};

struct RecordSummary {
  std::map<std::string, std::uint64_t> message_counts;  // per ROS topic name
  std::uint64_t messages = 0, bytes = 0, chunks = 0;
  double duration_s = 0.0;
  bool sim_done = false;  // ended because the sim node said done (else: stopped, or the time limit)
};

// Records until `stop`, the sim node's done (plus after_done_s of quiet) or max_duration_s, then
// closes the file (atomically renamed into place). InputError for a topic that is not the
// network's; std::runtime_error when DDS fails.
RecordSummary record(const std::filesystem::path& out, const RecordOptions& options);

struct ReplayOptions {
  DomainSettings domain;
  std::vector<std::string> topics;  // ROS topic names to publish; empty: every recorded channel
  double speed = 1.0;               // recorded log-time seconds per wall second
  // Before the first message, wait until this many readers have matched the writers of the
  // replayed topics (summed over topics), or wait_s passes; then wait settle_s for the rest.
  int expect_readers = 1;
  double wait_s = 10.0, settle_s = 1.0;
  std::function<bool()> stop;
};

struct ReplaySummary {
  std::map<std::string, std::uint64_t> message_counts;  // per ROS topic name
  std::uint64_t messages = 0;
  double duration_s = 0.0;
};

// Publishes the recorded messages of the chosen topics at their log times (scaled by speed),
// each on its topic with the network's QoS. InputError naming the file and the record's byte
// offset for a file that is not valid MCAP, a channel that is not a network topic or not CDR, or
// a message that is not a valid sample of its topic's type.
ReplaySummary replay(const std::filesystem::path& file, const ReplayOptions& options);

}  // namespace mvskel::network::recording
