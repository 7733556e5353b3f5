// Strict parsing of the scene's `detector:` section. Every error names file:line:col (1-based)
// of the offending node. Range checks are the ones of validate(SimulatedBackendParams) and
// validate(LifterSettings), run after each field is set, so that limits are written only once.
#include "mvskel/tracker/detector_settings.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <string>

#include "detector/simulated_fields.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel {
namespace {

class SectionParser {
 public:
  explicit SectionParser(std::string file) : file_(std::move(file)) {}

  SourceMark mark(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const { throw InputError(mark(n), msg); }

  void expect_map(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n, path + ": expected a mapping");
  }

  // Calls on_key(key, value_node) for each entry, refusing duplicate keys (yaml-cpp keeps the
  // last silently) and non-scalar keys.
  void for_each(const YAML::Node& map, const std::string& path,
                const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& on_key) const {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, path + ": keys must be plain names");
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) fail(kv.first, path + ": duplicate key '" + key + "'");
      on_key(key, kv.first, kv.second);
    }
  }

  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path + ": expected a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, path + ": expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, path + ": expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }

  int integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path + ": expected an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      fail(n, path + ": expected an integer, got '" + n.Scalar() + "'");
    }
  }

  std::uint64_t unsigned64(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-') fail(n, path + ": expected a non-negative integer");
    try {
      return n.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      fail(n, path + ": expected a non-negative integer, got '" + n.Scalar() + "'");
    }
  }

  bool boolean(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path + ": expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, path + ": expected true or false, got '" + n.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path + ": expected a string");
    return n.Scalar();
  }

  // {joint_name: number, ...} into `table`, each entry checked by `check` at its own node.
  void joint_table(const YAML::Node& n, const std::string& path, JointArray<double>& table,
                   const std::function<void()>& check) const {
    expect_map(n, path);
    for_each(n, path, [&](const std::string& key, const YAML::Node& key_node, const YAML::Node& value) {
      const Joint j = parse_joint(key, mark(key_node));
      table[index(j)] = number(value, path + "." + key);
      checked(value, check);
    });
  }

  // Runs a validate() call, moving its message to `where`.
  void checked(const YAML::Node& where, const std::function<void()>& check) const {
    try {
      check();
    } catch (const InputError& e) {
      fail(where, e.message());
    }
  }

 private:
  std::string file_;
};

std::string known_keys(std::initializer_list<const char*> fixed, bool with_sim_fields) {
  std::string s;
  for (const char* k : fixed) s += (s.empty() ? "" : ", ") + std::string(k);
  if (with_sim_fields)
    for (const auto& f : detail::kSimDoubleFields) s += ", " + std::string(f.name);
  return s;
}

void parse_simulated(const SectionParser& P, const YAML::Node& n, SimulatedBackendParams& out) {
  const std::string path = "detector.simulated";
  P.expect_map(n, path);
  // The preset first, whatever its position: the other keys override it.
  if (const YAML::Node preset = n["preset"]) {
    const std::string name = P.text(preset, path + ".preset");
    const auto p = simulated_backend_preset(name);
    if (!p) P.fail(preset, path + ".preset: unknown preset '" + name + "' (valid: perfect, openpose_like, harsh)");
    out = *p;
  }
  const auto check = [&] { validate(out); };
  P.for_each(n, path, [&](const std::string& key, const YAML::Node& key_node, const YAML::Node& value) {
    const std::string field = path + "." + key;
    if (key == "preset") return;
    if (key == "joint_sigma_factor") return P.joint_table(value, field, out.joint_sigma_factor, check);
    if (key == "min_joints_in_view") {
      out.min_joints_in_view = P.integer(value, field);
    } else if (key == "emit_chest") {
      out.emit_chest = P.boolean(value, field);
    } else {
      const detail::SimDoubleField* hit = nullptr;
      for (const auto& f : detail::kSimDoubleFields)
        if (key == f.name) hit = &f;
      if (!hit)
        P.fail(key_node, path + ": unknown key '" + key + "' (valid: " +
                             known_keys({"preset", "joint_sigma_factor", "min_joints_in_view", "emit_chest"}, true) + ")");
      out.*(hit->member) = P.number(value, field);
    }
    P.checked(value, check);
  });
}

void parse_lifting(const SectionParser& P, const YAML::Node& n, LifterSettings& out) {
  const std::string path = "detector.lifting";
  P.expect_map(n, path);
  const auto check = [&] { validate(out); };
  P.for_each(n, path, [&](const std::string& key, const YAML::Node& key_node, const YAML::Node& value) {
    const std::string field = path + "." + key;
    if (key == "epsilon_px_at_1080p") {
      out.epsilon_px_at_1080p = P.number(value, field);
    } else if (key == "window") {
      const std::string w = P.text(value, field);
      if (w == "disc") out.window = DepthWindow::Disc;
      else if (w == "square") out.window = DepthWindow::Square;
      else P.fail(value, field + ": unknown window '" + w + "' (valid: disc, square)");
    } else if (key == "min_confidence") {
      out.min_confidence = P.number(value, field);
    } else if (key == "min_depth_m") {
      out.min_depth_m = P.number(value, field);
    } else if (key == "max_depth_deviation_m") {
      out.max_depth_deviation_m = P.number(value, field);
    } else if (key == "min_valid_joints") {
      out.min_valid_joints = P.integer(value, field);
    } else if (key == "chest_rule") {
      out.chest_rule = P.boolean(value, field);
    } else if (key == "inward_offsets") {
      out.inward_offsets = P.boolean(value, field);
    } else if (key == "inward_offset_m") {
      return P.joint_table(value, field, out.inward_offset_m, check);
    } else {
      P.fail(key_node, path + ": unknown key '" + key + "' (valid: " +
                           known_keys({"epsilon_px_at_1080p", "window", "min_confidence", "min_depth_m",
                                       "max_depth_deviation_m", "min_valid_joints", "chest_rule", "inward_offsets",
                                       "inward_offset_m"},
                                      false) +
                           ")");
    }
    P.checked(value, check);
  });
}

}  // namespace

DetectorSettings parse_detector_settings(const YAML::Node& node, const std::string& file) {
  DetectorSettings out;
  if (!node || node.IsNull()) return out;
  const SectionParser P(file);
  P.expect_map(node, "detector");
  P.for_each(node, "detector", [&](const std::string& key, const YAML::Node& key_node, const YAML::Node& value) {
    if (key == "backend") {
      out.backend = P.text(value, "detector.backend");
      // cnn: the model is `cnn.model`; movenet / posenet / openpose name it here.
      static const std::set<std::string> kBackends = {"simulated", "cnn", "movenet", "posenet", "openpose"};
      if (!kBackends.count(out.backend))
        P.fail(value, "detector.backend: unknown backend '" + out.backend +
                          "' (valid: simulated, cnn, movenet, posenet, openpose)");
    } else if (key == "seed") {
      out.seed = P.unsigned64(value, "detector.seed");
    } else if (key == "simulated") {
      parse_simulated(P, value, out.simulated);
    } else if (key == "cnn") {
      P.expect_map(value, "detector.cnn");
      out.cnn = value;  // the CNN backend's parser validates it
    } else if (key == "lifting") {
      parse_lifting(P, value, out.lifting);
    } else {
      P.fail(key_node, "detector: unknown key '" + key + "' (valid: backend, seed, simulated, cnn, lifting)");
    }
  });
  return out;
}

}  // namespace mvskel
