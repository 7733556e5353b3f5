#include "scene/room_parser.hpp"

#include <cmath>

#include "scene/text_format.hpp"

namespace mvskel::sim::scene {
namespace {

std::array<std::uint8_t, 3> from_rgb8(const Rgb8& c) { return {c.r, c.g, c.b}; }

Box parse_box(const core::yaml::Value& value, const Room& room) {
  core::yaml::MapReader r = value.as_map({"centre_xy_m", "size_m", "heading_deg", "colour"});
  Box b;
  const core::yaml::Value centre = r.get("centre_xy_m");
  b.centre_xy_m = centre.as_vector<2>();
  b.size_m = r.get("size_m").as_vector<3>(core::yaml::Range::positive());
  b.heading_deg = r.number_or("heading_deg", b.heading_deg, core::yaml::Range::closed(-360.0, 360.0));
  b.colour = to_rgb8(r.rgb_or("colour", from_rgb8(b.colour)));
  if (b.size_m.z() > room.wall_height_m && room.walls)
    r.get("size_m").fail("furniture taller than the walls (" + num(room.wall_height_m) + " m)");
  if (auto problem = floor_point_problem(room, b.centre_xy_m)) centre.fail(*problem);
  return b;
}

}  // namespace

Rgb8 to_rgb8(const std::array<std::uint8_t, 3>& c) { return {c[0], c[1], c[2]}; }

Room parse_room(const core::yaml::Value& value) {
  Room room;
  core::yaml::MapReader r =
      value.as_map_or_empty({"size_m", "wall_height_m", "walls", "floor_colour", "wall_colour", "furniture"});
  // 0.5 m: nobody fits in less; 100 m: beyond any Kinect network (4.5 m range) and float precision games.
  room.size_m = r.vector_or<2>("size_m", room.size_m, core::yaml::Range::closed(0.5, 100.0));
  room.wall_height_m = r.number_or("wall_height_m", room.wall_height_m, core::yaml::Range{0.5, 20.0, true, true});
  room.walls = r.boolean_or("walls", room.walls);
  room.floor_colour = to_rgb8(r.rgb_or("floor_colour", from_rgb8(room.floor_colour)));
  room.wall_colour = to_rgb8(r.rgb_or("wall_colour", from_rgb8(room.wall_colour)));
  if (auto f = r.find("furniture"))
    for (const core::yaml::Value& box : f->as_sequence()) room.furniture.push_back(parse_box(box, room));
  return room;
}

std::optional<std::string> camera_position_problem(const Room& room, const Eigen::Vector3d& p) {
  const double m = kCameraWallMargin_m;
  if (!room.walls) {
    if (p.z() < m) return "camera at " + xyz(p) + " m is below the floor (z must be >= " + num(m) + " m)";
    return std::nullopt;
  }
  const double hx = room.size_m.x() / 2, hy = room.size_m.y() / 2;
  if (std::abs(p.x()) <= hx - m && std::abs(p.y()) <= hy - m && p.z() >= m && p.z() <= room.wall_height_m - m)
    return std::nullopt;
  const bool outside = std::abs(p.x()) > hx || std::abs(p.y()) > hy || p.z() < 0 || p.z() > room.wall_height_m;
  const char* where = outside                                ? "outside the room"
                      : p.z() < m                            ? "in the floor"
                      : p.z() > room.wall_height_m - m       ? "at the top of the walls"
                                                             : "inside a wall";
  return "camera at " + xyz(p) + " m is " + where +
         ": keep it at least " + num(m) + " m inside x in [" + num(-hx) + ", " + num(hx) + "], y in [" + num(-hy) +
         ", " + num(hy) + "], z in [0, " + num(room.wall_height_m) + "]";
}

std::optional<std::string> floor_point_problem(const Room& room, const Eigen::Vector2d& p) {
  if (!room.walls) return std::nullopt;
  const double hx = room.size_m.x() / 2, hy = room.size_m.y() / 2;
  if (std::abs(p.x()) < hx && std::abs(p.y()) < hy) return std::nullopt;
  return "point " + xy(p) + " m is outside the room's walls (x in (" + num(-hx) + ", " + num(hx) + "), y in (" +
         num(-hy) + ", " + num(hy) + "))";
}

}  // namespace mvskel::sim::scene
