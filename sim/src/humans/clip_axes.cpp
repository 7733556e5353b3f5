#include "humans/clip_axes.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace mvskel::sim::humans {
namespace {

Eigen::Vector3d parse_axis(const core::yaml::Value& v) {
  static const std::vector<std::string> kNames = {"+x", "-x", "+y", "-y", "+z", "-z"};
  const std::size_t i = v.as_choice(kNames, "axis");
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[static_cast<int>(i / 2)] = i % 2 == 0 ? 1.0 : -1.0;
  return axis;
}

}  // namespace

ClipAxes read_clip_axes(core::yaml::MapReader& r) {
  const core::yaml::Value up = r.get("up", "the clip axis pointing up");
  const core::yaml::Value forward = r.get("forward", "the clip axis the rest pose faces");
  const ClipAxes axes{parse_axis(up), parse_axis(forward)};
  if (std::abs(axes.up.dot(axes.forward)) > 0.5)
    forward.fail("must be perpendicular to up, got " + forward.as_string() + " with up " + up.as_string());
  return axes;
}

}  // namespace mvskel::sim::humans
