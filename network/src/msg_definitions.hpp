#pragma once
// The text of every .msg file in network/msg/, compiled in by network/CMakeLists.txt.
#include <string_view>
#include <vector>

namespace mvskel::network::detail {

struct MsgDefinition {
  std::string_view name;  // "sensor_msgs/Image", "mvskel_msgs/SkeletonArray"
  std::string_view text;  // the .msg file, comments included
};
const std::vector<MsgDefinition>& msg_definitions();

}  // namespace mvskel::network::detail
