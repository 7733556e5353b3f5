#pragma once
// The `room:` section and the geometric checks that depend on the room (cameras and people
// inside it).
#include <optional>
#include <string>

#include "mvskel/core/yaml/reader.hpp"
#include "mvskel/sim/mesh.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {

// Cameras must stay this far inside walls, floor and wall top: a Kinect v2 is 6.6 cm deep, and a
// camera centre closer to a wall than this would render the wall's inside.
inline constexpr double kCameraWallMargin_m = 0.05;

Room parse_room(const core::yaml::Value& value);  // null: the default room
Rgb8 to_rgb8(const std::array<std::uint8_t, 3>& c);

// Why `p_world` is not a valid camera position in `room` (nullopt if it is).
std::optional<std::string> camera_position_problem(const Room& room, const Eigen::Vector3d& p_world);
// Why a floor point is not inside the room's walls (nullopt if it is, or if the room has no walls).
std::optional<std::string> floor_point_problem(const Room& room, const Eigen::Vector2d& xy_m);

}  // namespace mvskel::sim::scene
