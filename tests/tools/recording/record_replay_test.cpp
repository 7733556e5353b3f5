// Recording and replay end to end, as processes over DDS on loopback: a recording made by
// `mvskel launch scenes/ci_tiny.yaml --lockstep --record` is read back whole by mvskel's reader and
// by an independent one (Foxglove's @mcap/core under Node: every channel, schema and message
// count, every CRC), and replaying its skeletons into a fresh fusion node gives the recorded
// tracks, byte for byte. One DDS domain of its own; every process it starts is stopped.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "mvskel/network/convert.hpp"
#include "mvskel/network/mcap.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/raw_topic.hpp"
#include "mvskel/network/recording.hpp"
#include "mvskel/pipeline/child_process.hpp"
#include "support/cli_run.hpp"
#include "support/dds_domain.hpp"
#include "support/owned_process.hpp"

namespace mvskel::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using network::mcap::Reader;

using test::kTinyScene;
const std::vector<std::string> kCameras = {"C0", "C2"};  // scenes/ci_tiny.yaml's

fs::path fresh_dir(const std::string& name) { return test::fresh_output_dir("recording", name); }

// Waits until `log` holds `text` (a process saying it is ready), at most `limit`.
bool log_says(const fs::path& log, const std::string& text, std::chrono::seconds limit = 30s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (test::read_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// The CDR of every track output that follows a detection (camera_index >= 0) on /mvskel/tracks.
std::vector<std::vector<std::uint8_t>> track_outputs(const Reader& r) {
  std::vector<std::vector<std::uint8_t>> out;
  const auto channel = r.channel_of("/mvskel/tracks");
  if (!channel) return out;
  network::mcap::MessageCursor c = r.messages({*channel});
  while (c.next()) {
    const network::Decoded<network::msg::SkeletonTrackArray> m(c.message().data);
    if (m->camera_index >= 0) out.emplace_back(c.message().data.begin(), c.message().data.end());
  }
  return out;
}

// A lockstep launch of ci_tiny recorded by `mvskel record`, then each check in turn: one test, as
// ctest runs every test in a process of its own and the checks share the recording and the domain.
class RecordReplay {
 public:
  void record_launch() {
    dir_ = fresh_dir("launch");
    domain_ = std::to_string(test::dds_domain_for(test::kSlotRecordReplay));
    const test::CommandResult launch = test::run("launch " + test::shell_arg(kTinyScene) + " --lockstep --domain " +
                                                 domain_ + " --record " + test::shell_arg(dir_ / "run.mcap") + " -o " +
                                                 test::shell_arg(dir_ / "launch"));
    ASSERT_EQ(launch.exit_code, 0) << launch.output;
    record_log_ = launch.output;
    report_ = test::read_json(dir_ / "launch" / "report.json");
  }
  void the_recording_holds_every_topic_of_the_run();
  bool foxgloves_reader_reads_it_back_whole();  // false: no Node.js here
  void replayed_skeletons_give_the_recorded_tracks();
  void replayed_images_give_the_recorded_skeletons();

 private:
  fs::path dir_;
  std::string domain_, record_log_;
  nlohmann::json report_;
};

void RecordReplay::the_recording_holds_every_topic_of_the_run() {
  ASSERT_TRUE(fs::exists(dir_ / "run.mcap")) << record_log_;
  const Reader r(dir_ / "run.mcap");
  r.verify();
  EXPECT_NE(record_log_.find("recorded "), std::string::npos) << record_log_;
  EXPECT_EQ(report_["info"]["network"]["recording"]["messages"], r.statistics().message_count);
  for (const std::string& c : kCameras)
    for (const std::string& topic : {"/" + c + "/color/image_raw", "/" + c + "/depth_registered/image_raw",
                                     "/" + c + "/color/camera_info", "/mvskel/" + c + "/capture",
                                     "/mvskel/" + c + "/skeletons"}) {
      const auto channel = r.channel_of(topic);
      ASSERT_TRUE(channel.has_value()) << topic;
      EXPECT_GT(r.statistics().channel_message_counts.at(*channel), 0u) << topic;
    }
  for (const char* topic : {"/mvskel/tracks", "/mvskel/markers", "/tf_static", "/mvskel/status", "/mvskel/ground_truth"}) {
    const auto channel = r.channel_of(topic);
    ASSERT_TRUE(channel.has_value()) << topic;
    EXPECT_GT(r.statistics().channel_message_counts.at(*channel), 0u) << topic;
  }
  // Every capture of the 2 s scene at each camera's rate reached the recording: one skeleton
  // message per capture the camera nodes saw (the launch report counts them).
  const auto c0 = r.channel_of("/mvskel/C0/skeletons");
  const auto cap0 = r.channel_of("/mvskel/C0/capture");
  EXPECT_EQ(r.statistics().channel_message_counts.at(*c0), r.statistics().channel_message_counts.at(*cap0));
  EXPECT_FALSE(track_outputs(r).empty());
}

bool RecordReplay::foxgloves_reader_reads_it_back_whole() {
  if (std::system("command -v node >/dev/null 2>&1") != 0) return false;
  const fs::path check = fs::path(MVSKEL_SOURCE_DIR) / "tools" / "mcap-check" / "check.cjs";
  const std::string cmd = "node " + test::shell_arg(check) + " " + test::shell_arg(dir_ / "run.mcap") + " 2>&1";
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (!pipe) return true;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 0) << out << "\n(tools/install-deps.sh installs @mcap/core into ~/.cache/mvskel/npm)";
  if (WEXITSTATUS(status) != 0) return true;
  const nlohmann::json j = nlohmann::json::parse(out);
  const Reader r(dir_ / "run.mcap");
  EXPECT_EQ(j["profile"], "ros2");
  EXPECT_EQ(j["library"], r.header().library);
  EXPECT_EQ(j["schemas"].size(), r.schemas().size());
  for (const auto& s : j["schemas"]) {
    const network::mcap::Schema& mine = r.schemas().at(s["id"].get<std::uint16_t>());
    EXPECT_EQ(s["name"], mine.name);
    EXPECT_EQ(s["encoding"], "ros2msg");
    EXPECT_EQ(s["data"], mine.data);
  }
  EXPECT_EQ(j["channels"].size(), r.channels().size());
  for (const auto& c : j["channels"]) {
    const network::mcap::Channel& mine = r.channels().at(c["id"].get<std::uint16_t>());
    EXPECT_EQ(c["topic"], mine.topic);
    EXPECT_EQ(c["schema_id"], mine.schema_id);
    EXPECT_EQ(c["message_encoding"], "cdr");
    EXPECT_EQ(c["metadata"]["offered_qos_profiles"], mine.metadata.at("offered_qos_profiles"));
    const std::uint64_t count = r.statistics().channel_message_counts.at(mine.id);
    EXPECT_EQ(j["message_counts"].value(std::to_string(mine.id), 0u), count) << mine.topic;
    EXPECT_EQ(j["statistics"]["channel_message_counts"].value(std::to_string(mine.id), 0u), count) << mine.topic;
  }
  EXPECT_EQ(j["messages"], r.statistics().message_count);
  EXPECT_EQ(j["chunks"], r.chunk_indexes().size());
  EXPECT_EQ(j["log_time_ordered"], true);
  EXPECT_EQ(j["data_section_crc_ok"], true);
  return true;
}

void RecordReplay::replayed_skeletons_give_the_recorded_tracks() {
  const fs::path dir = fresh_dir("replay");
  std::string topics = "/mvskel/status";
  for (const std::string& c : kCameras) topics += ",/mvskel/" + c + "/skeletons";
  test::OwnedProcess recorder, fusion;
  recorder.pid = pipeline::spawn_logged({test::kMvskelBinary, "record", "-o", (dir / "tracks.mcap").string(), "--topics",
                                         "/mvskel/tracks", "--domain", domain_, "--loopback", "--duration", "120"},
                                        dir / "record.log");
  ASSERT_TRUE(log_says(dir / "record.log", "record: recording into")) << test::read_text(dir / "record.log");
  // The replay is paced by the wall clock, and the fusion node then releases detections by it: on
  // a loaded machine a stall longer than the late window (0.15 s) would make it refuse detections
  // the recorded run applied. The window decides when detections are applied, never which or in
  // what order (docs/fusion.md section 1), so a wide one leaves the tracks as recorded.
  const fs::path settings = dir / "settings.yaml";
  std::ofstream(settings) << "tracker: {late_window_s: 2.0}\n";
  fusion.pid = pipeline::spawn_logged({test::kMvskelBinary, "fusion-node", kTinyScene, "--settings", settings.string(),
                                       "--domain", domain_, "--loopback"},
                                      dir / "fusion.log");
  // The fusion node's skeleton readers (one per camera) and status reader, and the recorder's
  // status reader.
  const test::CommandResult replay =
      test::run("replay " + test::shell_arg(dir_ / "run.mcap") + " --topics " + topics + " --domain " + domain_ +
                " --loopback --speed 0.5 --expect-readers " + std::to_string(kCameras.size() + 2));
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_EQ(exit_code(fusion.wait(30s)), 0) << test::read_text(dir / "fusion.log");
  EXPECT_EQ(exit_code(recorder.wait(30s)), 0) << test::read_text(dir / "record.log");
  const auto recorded = track_outputs(Reader(dir_ / "run.mcap"));
  const auto replayed = track_outputs(Reader(dir / "tracks.mcap"));
  ASSERT_EQ(replayed.size(), recorded.size()) << replay.output << test::read_text(dir / "fusion.log");
  for (std::size_t k = 0; k < recorded.size(); ++k) EXPECT_EQ(replayed[k], recorded[k]) << "track output " << k;
}

// Camera C0's detections of each recorded capture, by frame index.
std::map<std::uint64_t, core::Detection> detections_of(const Reader& r, const std::string& camera) {
  std::map<std::uint64_t, core::Detection> out;
  const auto channel = r.channel_of("/mvskel/" + camera + "/skeletons");
  if (!channel) return out;
  network::mcap::MessageCursor c = r.messages({*channel});
  while (c.next()) {
    const network::Decoded<network::msg::SkeletonArray> m(c.message().data);
    core::Detection d = network::detection_of(*m, "rt/mvskel/" + camera + "/skeletons");
    out[d.frame_index] = std::move(d);
  }
  return out;
}

// `camera-node --source run.mcap` plays the recorded images of C0 through the same detector: each
// capture gives the skeletons the live run gave it (the simulated detector draws by camera and
// frame), and the captures whose images the recording lacks (best effort) are skipped.
void RecordReplay::replayed_images_give_the_recorded_skeletons() {
  const fs::path dir = fresh_dir("camera_source");
  test::OwnedProcess recorder, camera;
  recorder.pid = pipeline::spawn_logged({test::kMvskelBinary, "record", "-o", (dir / "skeletons.mcap").string(), "--topics",
                                         "/mvskel/C0/skeletons", "--domain", domain_, "--loopback", "--duration", "120"},
                                        dir / "record.log");
  ASSERT_TRUE(log_says(dir / "record.log", "record: recording into")) << test::read_text(dir / "record.log");
  camera.pid = pipeline::spawn_logged({test::kMvskelBinary, "camera-node", kTinyScene, "--camera", "C0", "--source",
                                       (dir_ / "run.mcap").string(), "--speed", "0", "--domain", domain_, "--loopback"},
                                      dir / "camera.log");
  EXPECT_EQ(exit_code(camera.wait(60s)), 0) << test::read_text(dir / "camera.log");
  std::this_thread::sleep_for(1s);  // the last skeletons reach the recorder
  EXPECT_EQ(exit_code(recorder.stop(SIGINT, 30s)), 0) << test::read_text(dir / "record.log");
  const auto live = detections_of(Reader(dir_ / "run.mcap"), "C0");
  const auto played = detections_of(Reader(dir / "skeletons.mcap"), "C0");
  ASSERT_FALSE(played.empty()) << test::read_text(dir / "camera.log");
  EXPECT_LE(played.size(), live.size());
  for (const auto& [frame, d] : played) {
    ASSERT_TRUE(live.count(frame)) << "frame " << frame;
    const core::Detection& l = live.at(frame);
    EXPECT_EQ(d.stamp_s, l.stamp_s) << "frame " << frame;
    ASSERT_EQ(d.skeletons.size(), l.skeletons.size()) << "frame " << frame;
    for (std::size_t s = 0; s < d.skeletons.size(); ++s)
      for (std::size_t j = 0; j < core::kNumJoints; ++j) {
        EXPECT_EQ(d.skeletons[s].joints[j].valid, l.skeletons[s].joints[j].valid) << "frame " << frame;
        EXPECT_EQ(d.skeletons[s].joints[j].p_camera_m, l.skeletons[s].joints[j].p_camera_m) << "frame " << frame;
      }
  }
}

TEST(RecordReplay, ALaunchIsRecordedReadBackWholeAndReplayedToTheSameTracks) {
  RecordReplay r;
  r.record_launch();
  if (::testing::Test::HasFatalFailure()) return;
  r.the_recording_holds_every_topic_of_the_run();
  const bool node = r.foxgloves_reader_reads_it_back_whole();
  r.replayed_skeletons_give_the_recorded_tracks();
  r.replayed_images_give_the_recorded_skeletons();
  if (!node) GTEST_SKIP() << "Node.js is not installed: the recording was not read by the independent reader";
}

TEST(RecordReplay, BadInputIsAnInputErrorNamingTheFile) {
  const fs::path dir = fresh_dir("bad");
  const std::string domain_ = std::to_string(test::dds_domain_for(test::kSlotRecordReplay));
  std::ofstream(dir / "junk.mcap") << std::string(100, 'x');
  const test::CommandResult r = test::run("replay " + test::shell_arg(dir / "junk.mcap") + " --domain " + domain_ + " --loopback");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "junk.mcap").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not an MCAP file"), std::string::npos) << r.output;
  const test::CommandResult t = test::run("record -o " + test::shell_arg(dir / "x.mcap") + " --topics /nothing --domain " + domain_ +
                                          " --loopback --duration 1");
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("/nothing"), std::string::npos) << t.output;
  EXPECT_FALSE(fs::exists(dir / "x.mcap"));
  EXPECT_EQ(test::run("record --help").exit_code, 0);
  EXPECT_EQ(test::run("replay --help").exit_code, 0);
}

}  // namespace
}  // namespace mvskel::cli
