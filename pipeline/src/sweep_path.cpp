// Parameter paths into a scene's YAML tree, and setting a value at one.
#include "sweep_path.hpp"

#include <cctype>

namespace mvskel::pipeline {
namespace {

bool is_key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string prefix_of(const std::vector<ParamStep>& steps, std::size_t upto) {
  std::string s;
  for (std::size_t i = 0; i <= upto && i < steps.size(); ++i) {
    if (i) s += '.';
    s += steps[i].key;
    if (steps[i].index == ParamStep::Index::All) s += "[*]";
    if (steps[i].index == ParamStep::Index::One) {
      s += '[';
      s += std::to_string(steps[i].position);
      s += ']';
    }
  }
  return s;
}

const char* kind_of(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  if (n.IsScalar()) return "a scalar";
  return "empty";
}

struct Applier {
  const std::string& path;
  const std::vector<ParamStep>& steps;
  const YAML::Node& value;
  const core::SourceMark& mark;

  [[noreturn]] void fail(const std::string& message) const {
    throw core::InputError(mark, "path '" + path + "': " + message);
  }

  // `node` is a mapping of the scene (or becomes one); applies steps[i..] below it.
  void into_map(YAML::Node node, std::size_t i) const {
    const ParamStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    if (step.index == ParamStep::Index::None) {
      if (last) {
        node[step.key] = YAML::Clone(value);
        return;
      }
      prepare_map(node, step.key, i);
      into_map(node[step.key], i + 1);
      return;
    }
    const YAML::Node seq = node[step.key];
    if (!seq || !seq.IsSequence())
      fail("'" + prefix_of(steps, i) + "' needs a list in the scene, but '" + step.key + "' is " +
           (seq ? kind_of(seq) : "absent"));
    std::vector<std::size_t> targets;
    if (step.index == ParamStep::Index::All) {
      for (std::size_t k = 0; k < seq.size(); ++k) targets.push_back(k);
    } else {
      if (step.position >= seq.size())
        fail("index " + std::to_string(step.position) + " past the end of '" + step.key + "' (the scene has " +
             std::to_string(seq.size()) + ")");
      targets.push_back(step.position);
    }
    YAML::Node elements = node[step.key];
    for (const std::size_t k : targets) {
      if (last) {
        elements[k] = YAML::Clone(value);
      } else {
        if (!elements[k].IsMap()) fail("entry " + std::to_string(k) + " of '" + step.key + "' is not a mapping");
        into_map(elements[k], i + 1);
      }
    }
  }

  // Makes node[key] a mapping to descend into: created when absent, `{preset: name}` when a name.
  void prepare_map(YAML::Node node, const std::string& key, std::size_t i) const {
    if (!node.IsMap() && !node.IsNull()) fail("'" + prefix_of(steps, i - 1) + "' is " + kind_of(node) + ", not a mapping");
    const YAML::Node existing = node[key];
    if (!existing || existing.IsNull()) {
      node[key] = YAML::Node(YAML::NodeType::Map);
    } else if (existing.IsScalar()) {
      YAML::Node as_preset(YAML::NodeType::Map);
      as_preset["preset"] = YAML::Clone(existing);
      node[key] = as_preset;
    } else if (!existing.IsMap()) {
      fail("'" + prefix_of(steps, i) + "' is " + kind_of(existing) + " in the scene, not a mapping");
    }
  }
};

}  // namespace

std::vector<ParamStep> parse_param_path(const std::string& path, const core::SourceMark& mark) {
  auto bad = [&](const std::string& why) -> core::InputError {
    return core::InputError(mark, "bad parameter path '" + path + "': " + why +
                                " (write e.g. cameras[*].sensor.depth.axial_scale or people[0].motion.speed)");
  };
  std::vector<ParamStep> steps;
  std::size_t i = 0;
  while (true) {
    ParamStep step;
    while (i < path.size() && is_key_char(path[i])) step.key += path[i++];
    if (step.key.empty()) throw bad("empty key");
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("missing ']'");
      const std::string inside = path.substr(i + 1, close - i - 1);
      if (inside == "*") {
        step.index = ParamStep::Index::All;
      } else {
        if (inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos)
          throw bad("an index is a number or *");
        step.index = ParamStep::Index::One;
        step.position = std::stoul(inside);
      }
      i = close + 1;
    }
    steps.push_back(step);
    if (i == path.size()) break;
    if (path[i] != '.') throw bad(std::string("unexpected '") + path[i] + "'");
    ++i;
  }
  return steps;
}

void apply_param(YAML::Node root, const std::string& path, const YAML::Node& value, const core::SourceMark& mark) {
  const std::vector<ParamStep> steps = parse_param_path(path, mark);
  const Applier applier{path, steps, value, mark};
  applier.into_map(root, 0);
}

void apply_camera_count(YAML::Node root, std::size_t count, const core::SourceMark& mark) {
  const YAML::Node cameras = root["cameras"];
  if (!cameras || !cameras.IsSequence())
    throw core::InputError(mark, "camera_count: the base scene has no list of cameras");
  if (count < 1 || count > cameras.size())
    throw core::InputError(mark, "camera_count " + std::to_string(count) + ": the base scene has " +
                               std::to_string(cameras.size()) + " cameras");
  YAML::Node first(YAML::NodeType::Sequence);
  for (std::size_t k = 0; k < count; ++k) first.push_back(cameras[k]);
  root["cameras"] = first;
}

}  // namespace mvskel::pipeline
