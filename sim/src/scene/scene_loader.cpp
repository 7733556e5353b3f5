// Scene files (docs/scene-format.md): the top level, cross-entry checks, and the two entry points
// of scene_loader.hpp. The sections have their own parsers in this folder.
#include "mvskel/sim/scene/scene_loader.hpp"

#include "mvskel/core/yaml/reader.hpp"
#include "scene/camera_parser.hpp"
#include "scene/person_parser.hpp"
#include "scene/room_parser.hpp"

namespace mvskel::sim::scene {
namespace {

using core::yaml::MapReader;
using core::yaml::Range;
using core::yaml::Value;

// The tracker's parsers (tracker/detector_settings, tracker/fusion_settings) check what is inside;
// here it only has to be a mapping, so that a stray scalar is caught at the scene's own line.
YAML::Node settings_section(MapReader& r, const char* key) {
  if (auto v = r.find(key)) {
    if (v->is_null()) return YAML::Node();
    if (!v->is_map()) v->fail("expected a mapping of settings");
    return v->node();
  }
  return YAML::Node();
}

// The `name:` value of a camera or person entry that has already been parsed (so it has one).
Value name_value(const Value& entry) {
  return Value(entry.node()["name"], entry.file(), entry.path() + ".name", entry.mark());
}

Scene parse_root(const YAML::Node& root, const std::string& file, const std::filesystem::path& base_dir) {
  const Value doc(root, file, "", core::SourceMark{file, 1, 1});
  MapReader r = doc.as_map(
      {"duration_s", "seed", "room", "camera_defaults", "cameras", "people", "detector", "tracker"});
  Scene s;
  s.duration_s = r.number_or("duration_s", s.duration_s, Range::left_open(0.0, kMaxSceneDuration_s));
  s.seed = r.unsigned_or("seed", s.seed);
  s.room = scene::parse_room(r.find("room").value_or(Value()));

  scene::CameraDefaults defaults;
  if (auto d = r.find("camera_defaults")) defaults = scene::parse_camera_defaults(*d, base_dir);
  const auto cameras = r.find("cameras");
  if (!cameras) r.fail("missing required key 'cameras' (a scene needs at least one camera)");
  const std::vector<Value> camera_values = cameras->as_sequence();
  if (camera_values.empty()) cameras->fail("a scene needs at least one camera");
  for (const Value& c : camera_values) {
    SceneCamera cam = scene::parse_camera(c, defaults, s.room, base_dir);
    for (const auto& other : s.cameras)
      if (other.name == cam.name)
        name_value(c).fail("duplicate camera name '" + cam.name + "' (first at line " + std::to_string(other.mark.line) + ")");
    s.cameras.push_back(std::move(cam));
  }

  if (auto people = r.find("people")) {
    const std::vector<Value> person_values = people->as_sequence();
    if (person_values.size() > kMaxScenePeople)
      people->fail(std::to_string(person_values.size()) + " people, more than the limit of " +
                   std::to_string(kMaxScenePeople));
    for (const Value& p : person_values) {
      humans::PersonSpec person = scene::parse_person(p, static_cast<int>(s.people.size()), s.room, base_dir);
      for (const auto& other : s.people)
        if (other.name == person.name)
          name_value(p).fail("duplicate person name '" + person.name + "' (first at line " + std::to_string(other.mark.line) +
                    ")");
      s.people.push_back(std::move(person));
    }
  }
  s.detector = settings_section(r, "detector");
  s.tracker = settings_section(r, "tracker");
  return s;
}

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& file_label, const std::filesystem::path& base_dir) {
  const YAML::Node root = core::yaml::parse_document(yaml_text, file_label);
  Scene s = parse_root(root, file_label, base_dir);
  s.path = file_label;
  return s;
}

Scene load_scene(const std::filesystem::path& file) {
  const YAML::Node root = core::yaml::load_document(file);
  const std::filesystem::path base_dir = std::filesystem::absolute(file).parent_path();
  Scene s = parse_root(root, file.string(), base_dir);
  s.path = file;
  return s;
}

}  // namespace mvskel::sim::scene
