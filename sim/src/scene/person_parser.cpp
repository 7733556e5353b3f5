#include "scene/person_parser.hpp"

#include "scene/camera_parser.hpp"
#include "scene/room_parser.hpp"
#include "scene/scene_paths.hpp"
#include "scene/text_format.hpp"

namespace mvskel::sim::scene {
namespace {

using core::yaml::MapReader;
using core::yaml::Range;
using core::yaml::Value;

// assimp-testmodels' textured human mesh, the `human` body's default asset.
constexpr const char* kDefaultHumanAsset = "assimp:Collada/human.zae";

std::array<std::uint8_t, 3> from_rgb8(const Rgb8& c) { return {c.r, c.g, c.b}; }

humans::BodySpec parse_body(const Value& value, const std::filesystem::path& base_dir) {
  MapReader r = value.as_map({"kind", "asset", "height_m", "girth", "max_triangles"});
  humans::BodySpec b;
  const auto kind_value = r.find("kind");
  if (kind_value)
    b.kind = kind_value->as_enum<humans::BodyKind>({{"mannequin", humans::BodyKind::Mannequin},
                                                    {"human", humans::BodyKind::Human},
                                                    {"asset", humans::BodyKind::Asset}});
  if (auto a = r.find("asset")) {
    if (b.kind == humans::BodyKind::Mannequin)
      a->fail("a mannequin body has no asset (use kind: human or kind: asset)");
    b.asset = resolve_input_path(*a, base_dir, PathKind::File);
  } else if (b.kind == humans::BodyKind::Asset) {
    r.fail("kind: asset needs 'asset: path/to/rigged_model' (FBX, glTF or Collada with a skin)");
  } else if (b.kind == humans::BodyKind::Human) {
    b.asset = resolve_path_text(kDefaultHumanAsset, base_dir);
    if (!std::filesystem::is_regular_file(b.asset))
      kind_value->fail("the human body's mesh " + b.asset.string() +
                       " is missing (install assimp-testmodels or give 'asset:')");
  }
  // 0.5 - 2.5 m covers children to the tallest adults; girth beyond 0.5 - 2 makes limbs intersect.
  b.height_m = r.number_or("height_m", b.height_m, Range::closed(0.5, 2.5));
  b.girth = r.number_or("girth", b.girth, Range::closed(0.5, 2.0));
  b.max_triangles = r.int_or("max_triangles", b.max_triangles, 500, 200000);
  return b;
}

humans::MotionSpec parse_motion(const Value& value, const std::filesystem::path& base_dir) {
  MapReader r = value.as_map({"clip", "rig_map", "time_offset_s", "speed", "loop", "unit_scale"});
  humans::MotionSpec m;
  m.clip = resolve_input_path(r.get("clip"), base_dir, PathKind::File);
  if (auto map = r.find("rig_map")) m.rig_map = resolve_input_path(*map, base_dir, PathKind::File);
  m.time_offset_s = r.number_or("time_offset_s", m.time_offset_s, Range::closed(-3600.0, 3600.0));
  m.speed = r.number_or("speed", m.speed, Range{0.0, 10.0, false, true});
  m.loop = r.boolean_or("loop", m.loop);
  m.unit_scale = r.number_or("unit_scale", m.unit_scale, Range::non_negative());
  return m;
}

humans::Placement parse_placement(const Value& value, const Room& room) {
  MapReader r = value.as_map({"xy_m", "heading_deg", "keep_root_translation", "path"});
  humans::Placement p;
  if (r.has("xy_m") && r.has("path")) r.fail("give either 'xy_m' or 'path' (a path sets where the person is)");
  if (auto xy = r.find("xy_m")) {
    p.xy_m = xy->as_vector<2>();
    if (auto problem = floor_point_problem(room, p.xy_m)) xy->fail(*problem);
  }
  p.heading_deg = r.number_or("heading_deg", p.heading_deg, Range::closed(-360.0, 360.0));
  p.keep_root_translation = r.boolean_or("keep_root_translation", p.keep_root_translation);
  if (auto path = r.find("path")) {
    const std::vector<Value> points = path->as_sequence();
    if (points.size() < 2) path->fail("a path needs at least two waypoints [{t_s, xy_m}, ...]");
    for (const Value& point : points) {
      MapReader w = point.as_map({"t_s", "xy_m"});
      humans::Waypoint wp;
      const Value t = w.get("t_s");
      wp.t_s = t.as_number(Range::non_negative());
      if (!p.path.empty() && wp.t_s <= p.path.back().t_s)
        t.fail("waypoint times must increase (previous t_s " + num(p.path.back().t_s) + ")");
      const Value xy = w.get("xy_m");
      wp.xy_m = xy.as_vector<2>();
      if (auto problem = floor_point_problem(room, wp.xy_m)) xy.fail(*problem);
      p.path.push_back(wp);
    }
    p.xy_m = p.path.front().xy_m;
  }
  return p;
}

humans::Appearance parse_appearance(const Value& value, humans::Appearance a) {
  MapReader r = value.as_map({"skin", "shirt", "trousers", "shoes", "hair"});
  a.skin = to_rgb8(r.rgb_or("skin", from_rgb8(a.skin)));
  a.shirt = to_rgb8(r.rgb_or("shirt", from_rgb8(a.shirt)));
  a.trousers = to_rgb8(r.rgb_or("trousers", from_rgb8(a.trousers)));
  a.shoes = to_rgb8(r.rgb_or("shoes", from_rgb8(a.shoes)));
  a.hair = to_rgb8(r.rgb_or("hair", from_rgb8(a.hair)));
  return a;
}

}  // namespace

humans::Appearance default_appearance(int id) {
  // Shirts of well separated hues, trousers alternating dark tones; skin tones cycle through
  // three shades so that a group does not look cloned.
  static constexpr Rgb8 shirts[] = {{40, 90, 170}, {190, 50, 40}, {50, 150, 60}, {220, 180, 40},
                                    {130, 60, 160}, {230, 120, 30}, {40, 160, 170}, {200, 200, 200}};
  static constexpr Rgb8 trousers[] = {{50, 50, 60}, {30, 40, 80}, {90, 75, 55}, {20, 20, 20}};
  static constexpr Rgb8 skins[] = {{224, 172, 140}, {170, 120, 90}, {110, 75, 55}};
  humans::Appearance a;
  a.shirt = shirts[id % 8];
  a.trousers = trousers[id % 4];
  a.skin = skins[id % 3];
  return a;
}

humans::PersonSpec parse_person(const Value& value, int id, const Room& room, const std::filesystem::path& base_dir) {
  MapReader r = value.as_map({"name", "body", "motion", "placement", "appearance"});
  humans::PersonSpec p;
  p.id = id;
  p.mark = value.mark();
  const Value name = r.get("name");
  p.name = name.as_string();
  check_name(name, p.name);
  if (auto b = r.find("body")) p.body = parse_body(*b, base_dir);
  p.motion = parse_motion(r.get("motion"), base_dir);
  if (auto pl = r.find("placement")) p.placement = parse_placement(*pl, room);
  p.appearance = default_appearance(id);
  if (auto a = r.find("appearance")) p.appearance = parse_appearance(*a, p.appearance);
  return p;
}

}  // namespace mvskel::sim::scene
