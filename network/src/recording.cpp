#include "mvskel/network/recording.hpp"

#include <set>
#include <stdexcept>

#include "msg_definitions.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/network/messages.hpp"
#include "mvskel/network/topics.hpp"

namespace mvskel::network::recording {
namespace {

template <class T>
TopicSpec spec(std::string dds_topic, const char* ros_type, const Qos& qos) {
  return {std::move(dds_topic), ros_type, TypeSupport<T>::descriptor(), qos};
}

// The network's topics that do not depend on a camera.
std::vector<TopicSpec> shared_topics() {
  return {spec<msg::SkeletonTrackArray>(topics::kTracks, "mvskel_msgs/msg/SkeletonTrackArray", topics::stream_qos()),
          spec<msg::MarkerArray>(topics::kMarkers, "visualization_msgs/msg/MarkerArray", topics::stream_qos()),
          spec<msg::GroundTruth>(topics::kGroundTruth, "mvskel_msgs/msg/GroundTruth", topics::stream_qos()),
          spec<msg::NodeStatus>(topics::kStatus, "mvskel_msgs/msg/NodeStatus", topics::status_qos()),
          spec<msg::Clock>(topics::kClock, "rosgraph_msgs/msg/Clock", topics::stream_qos()),
          spec<msg::TFMessage>(topics::kTfStatic, "tf2_msgs/msg/TFMessage", topics::latched_qos())};
}

std::vector<TopicSpec> camera_topics(const std::string& c) {
  return {spec<msg::Image>(topics::colour_image(c), "sensor_msgs/msg/Image", topics::image_qos()),
          spec<msg::CameraInfo>(topics::colour_info(c), "sensor_msgs/msg/CameraInfo", topics::image_qos()),
          spec<msg::Image>(topics::depth_image(c), "sensor_msgs/msg/Image", topics::image_qos()),
          spec<msg::CameraInfo>(topics::depth_info(c), "sensor_msgs/msg/CameraInfo", topics::image_qos()),
          spec<msg::CaptureInfo>(topics::capture(c), "mvskel_msgs/msg/CaptureInfo", topics::stream_qos()),
          spec<msg::FrameTruth>(topics::frame_truth(c), "mvskel_msgs/msg/FrameTruth", topics::image_qos()),
          spec<msg::SkeletonArray>(topics::skeletons(c), "mvskel_msgs/msg/SkeletonArray", topics::stream_qos())};
}

// "pkg/msg/Name" -> "pkg/Name" (how .msg files and rosbag2's MSG: lines name types).
std::string short_type(std::string_view ros_type) {
  const auto first = ros_type.find('/');
  const auto last = ros_type.rfind('/');
  if (first == std::string_view::npos || first == last) return std::string(ros_type);
  return std::string(ros_type.substr(0, first)) + std::string(ros_type.substr(last));
}

std::string_view definition(const std::string& short_name) {
  for (const detail::MsgDefinition& d : detail::msg_definitions())
    if (d.name == short_name) return d.text;
  throw std::invalid_argument("no .msg definition of " + short_name + " in network/msg/");
}

// The types a .msg text uses, as "pkg/Name", in order (ROS 2's primitive types are not types here).
std::set<std::string> dependencies(std::string_view text, const std::string& package) {
  static const std::set<std::string> primitive = {"bool",   "byte",   "char",    "float32", "float64", "int8",
                                                  "uint8",  "int16",  "uint16",  "int32",   "uint32",  "int64",
                                                  "uint64", "string", "wstring"};
  std::set<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos || line[start] == '#') continue;
    line = line.substr(start);
    std::string type(line.substr(0, line.find_first_of(" \t")));
    type = type.substr(0, type.find('['));       // arrays: T[], T[15], T[<=3]
    type = type.substr(0, type.find("<="));      // bounded strings: string<=10
    if (type.empty() || primitive.count(type)) continue;
    if (line.find('=') != std::string_view::npos && line.find('=') < line.find('#')) {
      // A constant ("int32 ARROW=0") has a primitive type; nothing else uses '='.
      continue;
    }
    out.insert(type.find('/') == std::string::npos ? package + "/" + type : type);
  }
  return out;
}

void append_dependencies(const std::string& short_name, std::set<std::string>& seen, std::string& out) {
  const std::string package = short_name.substr(0, short_name.find('/'));
  for (const std::string& dep : dependencies(definition(short_name), package)) {
    if (!seen.insert(dep).second) continue;
    std::string_view text = definition(dep);
    out += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n";
    out += text;
    append_dependencies(dep, seen, out);
  }
}

}  // namespace

std::vector<TopicSpec> network_topics(const std::vector<std::string>& cameras) {
  std::vector<TopicSpec> out;
  for (const std::string& c : cameras) {
    topics::check_camera_name(c);
    for (TopicSpec& t : camera_topics(c)) out.push_back(std::move(t));
  }
  for (TopicSpec& t : shared_topics()) out.push_back(std::move(t));
  return out;
}

TopicSpec topic_spec(const std::string& dds_topic) {
  for (TopicSpec& t : shared_topics())
    if (t.dds_topic == dds_topic) return t;
  // A camera's topic: the camera is its second ("rt/<cam>/...") or third ("rt/mvskel/<cam>/...")
  // name component.
  for (const std::size_t component : {1u, 2u}) {
    std::size_t at = 0;
    for (std::size_t k = 0; k < component && at != std::string::npos; ++k) at = dds_topic.find('/', at + (k ? 1 : 0));
    if (at == std::string::npos) continue;
    const std::size_t end = dds_topic.find('/', at + 1);
    if (end == std::string::npos) continue;
    const std::string camera = dds_topic.substr(at + 1, end - at - 1);
    if (camera.empty()) continue;
    for (TopicSpec& t : camera_topics(camera))
      if (t.dds_topic == dds_topic) return t;
  }
  throw core::InputError("topic '" + ros_topic_name(dds_topic) + "' is not one of the camera network's (docs/network.md)");
}

std::string ros_topic_name(std::string_view dds_topic) {
  if (dds_topic.substr(0, 3) == "rt/") return std::string(dds_topic.substr(2));
  return std::string(dds_topic);
}

std::string dds_topic_name(std::string_view ros_topic) {
  if (!ros_topic.empty() && ros_topic.front() == '/') return "rt" + std::string(ros_topic);
  return std::string(ros_topic);
}

std::string ros2msg_schema(std::string_view ros_type) {
  const std::string root = short_type(ros_type);
  std::string out(definition(root));
  std::set<std::string> seen = {root};
  append_dependencies(root, seen, out);
  return out;
}

std::string offered_qos_profiles(const Qos& qos) {
  // rmw's enums: history 1 KEEP_LAST; reliability 1 RELIABLE, 2 BEST_EFFORT; durability
  // 1 TRANSIENT_LOCAL, 2 VOLATILE; liveliness 1 AUTOMATIC. Durations not set are "infinite",
  // which rosbag2 writes as the largest rmw_time_t it can (9223372036 s 854775807 ns).
  const std::string infinite = "\n    sec: 9223372036\n    nsec: 854775807";
  return "- history: 1\n  depth: " + std::to_string(qos.depth) + "\n  reliability: " + (qos.reliable ? "1" : "2") +
         "\n  durability: " + (qos.transient_local ? "1" : "2") + "\n  deadline:" + infinite + "\n  lifespan:" + infinite +
         "\n  liveliness: 1\n  liveliness_lease_duration:" + infinite + "\n  avoid_ros_namespace_conventions: false";
}

RecordingWriter::RecordingWriter(const std::filesystem::path& path, const mcap::WriterOptions& options)
    : writer_(path, options) {}

std::uint16_t RecordingWriter::channel(const TopicSpec& topic) {
  const auto it = channels_.find(topic.dds_topic);
  if (it != channels_.end()) return it->second;
  auto schema = schemas_.find(topic.ros_type);
  if (schema == schemas_.end())
    schema = schemas_.emplace(topic.ros_type, writer_.add_schema(topic.ros_type, "ros2msg", ros2msg_schema(topic.ros_type))).first;
  const std::uint16_t id = writer_.add_channel(schema->second, ros_topic_name(topic.dds_topic), "cdr",
                                               {{"offered_qos_profiles", offered_qos_profiles(topic.qos)}});
  channels_.emplace(topic.dds_topic, id);
  return id;
}

void RecordingWriter::write(const TopicSpec& topic, std::span<const std::uint8_t> cdr, mcap::Timestamp log_time_ns,
                            mcap::Timestamp publish_time_ns) {
  const std::uint16_t c = channel(topic);
  writer_.write(c, sequences_[c]++, log_time_ns, publish_time_ns, cdr);
}

std::map<std::string, std::uint64_t> RecordingWriter::message_counts() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [topic, id] : channels_) {
    const auto it = writer_.statistics().channel_message_counts.find(id);
    out[ros_topic_name(topic)] = it == writer_.statistics().channel_message_counts.end() ? 0 : it->second;
  }
  return out;
}

}  // namespace mvskel::network::recording
