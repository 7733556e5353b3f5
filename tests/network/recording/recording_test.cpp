// Raw CDR access to a topic (raw_topic.hpp) and the ROS 2 conventions of recordings
// (recording.hpp): the samples a raw reader takes are the wire's CDR with its encapsulation
// header and decode to what was sent; a raw writer's samples reach a typed reader; the ros2msg
// schemas are rosbag2's layout with every dependency once; topics map to their specs.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "mvskel/core/error.hpp"
#include "mvskel/network/convert.hpp"
#include "mvskel/network/mcap.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/raw_topic.hpp"
#include "mvskel/network/recording.hpp"
#include "mvskel/network/topics.hpp"
#include "support/dds_domain.hpp"

namespace mvskel::network {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

template <class F>
bool eventually(F done, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return done();
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

core::Detection detection(int k) {
  core::Detection d;
  d.camera_name = "C0";
  d.camera_index = 0;
  d.frame_index = static_cast<std::uint64_t>(k);
  d.stamp_s = k / 30.0;
  d.skeletons.resize(static_cast<std::size_t>(k % 3));
  for (auto& s : d.skeletons) s.confidence = 0.25f * static_cast<float>(k % 4);
  return d;
}

TEST(RawTopic, TakesTheWiresCdrAndWritesItBack) {
  const DomainSettings domain{test::dds_domain_for(test::kSlotRawTopic), true};
  Participant a(domain), b(domain);
  const dds_topic_descriptor_t* type = TypeSupport<msg::SkeletonArray>::descriptor();
  Writer<msg::SkeletonArray> typed_writer(a, topics::skeletons("C0"), topics::stream_qos());
  RawReader raw_reader(b, topics::skeletons("C0"), type, topics::stream_qos());
  ASSERT_TRUE(eventually([&] { return typed_writer.matched_readers() == 1 && raw_reader.matched_writers() == 1; }));
  SkeletonArrayOut out;
  for (int k = 0; k < 20; ++k) typed_writer.write(out.build(detection(k), 1000.0 + k));
  std::vector<RawSample> raw;
  ASSERT_TRUE(eventually([&] {
    raw_reader.take(raw);
    return raw.size() == 20;
  }));
  for (int k = 0; k < 20; ++k) {
    const RawSample& s = raw[static_cast<std::size_t>(k)];
    // The encapsulation header of little-endian plain CDR, then the header's stamp (int32 sec,
    // uint32 nanosec) of the colour capture at k / 30 s.
    ASSERT_GE(s.cdr.size(), 12u);
    EXPECT_EQ(s.cdr[0], 0x00);
    EXPECT_EQ(s.cdr[1], 0x01);
    EXPECT_GT(s.source_time_ns, 0);
    const Decoded<msg::SkeletonArray> m(s.cdr);
    const core::Detection d = detection_of(*m, topics::skeletons("C0"));
    EXPECT_EQ(d.frame_index, static_cast<std::uint64_t>(k));
    EXPECT_EQ(d.stamp_s, k / 30.0);
    EXPECT_EQ(d.skeletons.size(), static_cast<std::size_t>(k % 3));
    EXPECT_EQ(m->capture_wall_s, 1000.0 + k);
  }
  // Back onto the network: a typed reader gets the same samples, serialized to the same bytes.
  RawWriter raw_writer(b, topics::skeletons("C1"), type, topics::stream_qos());
  Reader<msg::SkeletonArray> typed_reader(a, topics::skeletons("C1"), topics::stream_qos());
  RawReader check_reader(a, topics::skeletons("C1"), type, topics::stream_qos());
  ASSERT_TRUE(eventually([&] { return raw_writer.matched_readers() == 2; }));
  for (const RawSample& s : raw) raw_writer.write(s.cdr);
  std::vector<std::uint64_t> frames;
  std::vector<RawSample> again;
  ASSERT_TRUE(eventually([&] {
    typed_reader.take([&](const msg::SkeletonArray& m) { frames.push_back(m.frame_index); });
    check_reader.take(again);
    return frames.size() == 20 && again.size() == 20;
  }));
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(frames[k], k);
    EXPECT_EQ(again[k].cdr, raw[k].cdr) << k;
  }
}

TEST(RawTopic, BytesThatAreNotASampleAreACdrError) {
  const DomainSettings domain{test::dds_domain_for(test::kSlotRawTopic), true};
  Participant p(domain);
  RawWriter w(p, topics::skeletons("C3"), TypeSupport<msg::SkeletonArray>::descriptor(), topics::stream_qos());
  EXPECT_THROW(w.write(std::vector<std::uint8_t>{0x00, 0x01}), CdrError);                  // no header
  EXPECT_THROW(w.write(std::vector<std::uint8_t>{0x00, 0x07, 0x00, 0x00, 1, 2}), CdrError);  // XCDR2
  // A string length that runs past the end.
  std::vector<std::uint8_t> bad = {0x00, 0x01, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0, 0, 'x'};
  EXPECT_THROW(w.write(bad), CdrError);
}

TEST(Recording, SchemasAreRosbag2sRos2msgLayout) {
  const std::string s = recording::ros2msg_schema("visualization_msgs/msg/MarkerArray");
  // The root's own text first, then each dependency once after its separator.
  const std::string separator = std::string(80, '=') + "\nMSG: ";
  EXPECT_EQ(s.rfind("Marker[] markers\n", 0), 0u) << s.substr(0, 300);  // MarkerArray.msg is that one line
  EXPECT_EQ(s.find(std::string(80, '=')), s.find("\n" + separator) + 1);  // each separator on a line of its own
  for (const char* dep : {"visualization_msgs/Marker", "std_msgs/Header", "builtin_interfaces/Time",
                          "builtin_interfaces/Duration", "geometry_msgs/Pose", "geometry_msgs/Point",
                          "std_msgs/ColorRGBA", "sensor_msgs/CompressedImage", "visualization_msgs/UVCoordinate",
                          "visualization_msgs/MeshFile"})
    EXPECT_EQ(count(s, separator + dep + "\n"), 1u) << dep;
  EXPECT_EQ(count(s, std::string(80, '=')), 12u);  // MarkerArray uses 12 types (Vector3, Quaternion too)
  // mvskel's own types name their package's types without it; the schema spells them out.
  const std::string tracks = recording::ros2msg_schema("mvskel_msgs/msg/SkeletonTrackArray");
  for (const char* dep : {"mvskel_msgs/SkeletonTrack", "mvskel_msgs/JointTrack", "mvskel_msgs/Baseline",
                          "mvskel_msgs/BaselineJoint", "geometry_msgs/Vector3"})
    EXPECT_EQ(count(tracks, separator + dep + "\n"), 1u) << dep;
  // Every topic's type has a schema.
  for (const recording::TopicSpec& t : recording::network_topics({"C0"}))
    EXPECT_FALSE(recording::ros2msg_schema(t.ros_type).empty()) << t.ros_type;
  EXPECT_THROW(recording::ros2msg_schema("nope_msgs/msg/Nothing"), std::invalid_argument);
}

TEST(Recording, TopicsMapToTheirSpecs) {
  const auto all = recording::network_topics({"C0", "cam_2"});
  EXPECT_EQ(all.size(), 2u * 7u + 6u);
  for (const recording::TopicSpec& t : all) {
    const recording::TopicSpec back = recording::topic_spec(t.dds_topic);
    EXPECT_EQ(back.ros_type, t.ros_type) << t.dds_topic;
    EXPECT_EQ(back.descriptor, t.descriptor) << t.dds_topic;
    EXPECT_EQ(back.qos.depth, t.qos.depth) << t.dds_topic;
    EXPECT_EQ(recording::dds_topic_name(recording::ros_topic_name(t.dds_topic)), t.dds_topic);
  }
  EXPECT_EQ(recording::ros_topic_name("rt/mvskel/tracks"), "/mvskel/tracks");
  EXPECT_EQ(recording::topic_spec("rt/mvskel/X9/skeletons").ros_type, "mvskel_msgs/msg/SkeletonArray");
  EXPECT_EQ(recording::topic_spec("rt/K2/depth_registered/image_raw").ros_type, "sensor_msgs/msg/Image");
  EXPECT_THROW(recording::topic_spec("rt/mvskel/nothing"), core::InputError);
  EXPECT_THROW(recording::network_topics({"bad-name"}), core::InputError);
}

TEST(Recording, OfferedQosIsRosbag2sYaml) {
  EXPECT_EQ(recording::offered_qos_profiles(topics::latched_qos()),
            "- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n"
            "  deadline:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  liveliness: 1\n"
            "  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n"
            "  avoid_ros_namespace_conventions: false");
}

TEST(Recording, AWriterMakesOneChannelPerTopicAndOneSchemaPerType) {
  const fs::path file = fs::temp_directory_path() / ("mvskel_recording_test_" + std::to_string(::getpid())) / "r.mcap";
  const auto specs = recording::network_topics({"C0", "C1"});
  const std::vector<std::uint8_t> payload = {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4};
  {
    recording::RecordingWriter w(file, {});
    for (int k = 0; k < 3; ++k)
      for (const recording::TopicSpec& t : specs) w.write(t, payload, 1000u + static_cast<unsigned>(k), 7);
    EXPECT_EQ(w.message_counts().at("/mvskel/C1/skeletons"), 3u);
    w.close();
  }
  const mcap::Reader r(file);
  r.verify();
  EXPECT_EQ(r.header().profile, "ros2");
  EXPECT_EQ(r.channels().size(), specs.size());
  // Image and CameraInfo serve four topics per camera: one schema each.
  std::set<std::string> types;
  for (const auto& t : specs) types.insert(t.ros_type);
  EXPECT_EQ(r.schemas().size(), types.size());
  for (const auto& [id, schema] : r.schemas()) {
    EXPECT_EQ(schema.encoding, "ros2msg");
    EXPECT_EQ(schema.data, recording::ros2msg_schema(schema.name));
  }
  const auto tf = r.channel_of("/tf_static");
  ASSERT_TRUE(tf.has_value());
  const mcap::Channel& c = r.channels().at(*tf);
  EXPECT_EQ(c.message_encoding, "cdr");
  EXPECT_EQ(r.schemas().at(c.schema_id).name, "tf2_msgs/msg/TFMessage");
  EXPECT_EQ(c.metadata.at("offered_qos_profiles"), recording::offered_qos_profiles(topics::latched_qos()));
  EXPECT_EQ(r.statistics().message_count, 3u * specs.size());
  fs::remove_all(file.parent_path());
}

}  // namespace
}  // namespace mvskel::network
