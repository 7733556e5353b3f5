#pragma once
// Recordings of the camera network as MCAP files with ROS 2's conventions (the "ros2" profile, as
// rosbag2's MCAP storage writes them), so that Foxglove, Lichtblick and `ros2 bag` open them:
//  - one Channel per topic, named by its ROS name ("/mvskel/tracks" for DDS "rt/mvskel/tracks"),
//    message encoding "cdr", metadata "offered_qos_profiles" (the writer's QoS as rosbag2's YAML);
//  - one Schema per type, named "pkg/msg/Name", encoding "ros2msg": the type's .msg text, then
//    each type it uses once, each after a line of 80 '=' and "MSG: pkg/Name" (network/msg/);
//  - each Message's data the serialized sample as it travelled (CDR, 4-byte header included), its
//    log time the recorder's wall clock on arrival, its publish time the writer's source stamp
//    (nanoseconds since the Unix epoch).
// docs/recording.md describes the files and the commands.
//
// For a reader of a recording: open it with mcap::Reader, find a topic's channel with
// channel_of("/mvskel/<cam>/skeletons"), iterate reader.messages({channel}) (log-time order), and
// decode each message's data with Decoded<msg::SkeletonArray> (raw_topic.hpp) and convert.hpp.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <dds/dds.h>

#include "mvskel/network/dds.hpp"
#include "mvskel/network/mcap.hpp"

namespace mvskel::network::recording {

// One topic of the network: its DDS name, ROS 2 type, IDL descriptor and the QoS its writer offers.
struct TopicSpec {
  std::string dds_topic;  // "rt/mvskel/C0/skeletons"
  std::string ros_type;   // "mvskel_msgs/msg/SkeletonArray"
  const dds_topic_descriptor_t* descriptor = nullptr;
  Qos qos;
};

// Every topic of docs/network.md for these cameras: per camera its images, camera infos, capture,
// frame truth and skeletons; then tracks, markers, ground truth, status, clock and tf_static.
// InputError when a camera name cannot name a topic.
std::vector<TopicSpec> network_topics(const std::vector<std::string>& cameras);

// The spec of a DDS topic name of the network, for any camera name ("rt/mvskel/X/skeletons").
// InputError naming the topic when it is not one of docs/network.md's.
TopicSpec topic_spec(const std::string& dds_topic);

// "rt/x/y" <-> "/x/y" (ROS 2's mapping of topic names onto DDS).
std::string ros_topic_name(std::string_view dds_topic);
std::string dds_topic_name(std::string_view ros_topic);

// The type's ros2msg schema text (see above). std::invalid_argument for a type without a .msg.
std::string ros2msg_schema(std::string_view ros_type);

// rosbag2's YAML of one offered QoS profile (a list of one), as its MCAP storage puts in
// "offered_qos_profiles": history, depth, reliability, durability, deadline, lifespan, liveliness,
// liveliness_lease_duration, avoid_ros_namespace_conventions (enums as rmw's integers).
std::string offered_qos_profiles(const Qos& qos);

// A recording being written: channels and schemas as the topics arrive, messages as they come.
class RecordingWriter {
 public:
  RecordingWriter(const std::filesystem::path& path, const mcap::WriterOptions& options);

  // The channel of a topic, added (with its schema) on first use.
  std::uint16_t channel(const TopicSpec& topic);
  void write(const TopicSpec& topic, std::span<const std::uint8_t> cdr, mcap::Timestamp log_time_ns,
             mcap::Timestamp publish_time_ns);
  void close() { writer_.close(); }

  const mcap::Statistics& statistics() const { return writer_.statistics(); }
  std::uint64_t bytes_written() const { return writer_.bytes_written(); }
  // Messages written per ROS topic name.
  std::map<std::string, std::uint64_t> message_counts() const;

 private:
  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> schemas_, channels_;  // by ROS type, by DDS topic
  std::map<std::uint16_t, std::uint32_t> sequences_;
};

}  // namespace mvskel::network::recording
