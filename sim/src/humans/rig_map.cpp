// Strict reading of rig mapping files (docs/rig-map.md).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "mvskel/sim/rig_map.hpp"

#include "mvskel/core/read_file.hpp"

namespace mvskel::sim {
namespace {

constexpr std::array<const char*, kNumFacePoints> kFaceNames = {"nose", "left_eye", "right_eye",
                                                                 "left_ear", "right_ear"};

struct Reader {
  std::string label;

  SourceMark at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return {label, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const { throw InputError(at(n), msg); }

  void only_keys(const YAML::Node& map, std::set<std::string> allowed, const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' in " + what + " (valid: " + list + ")");
      }
    }
  }
  double number(const YAML::Node& n, const std::string& field) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field + " must be a number");
    }
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, field + " must be a non-empty string");
    return n.Scalar();
  }
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, field + " must be a list of 3 numbers");
    return {number(n[0], field), number(n[1], field), number(n[2], field)};
  }
  Eigen::Vector3d axis(const YAML::Node& n, const std::string& field) const {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    static const std::array<std::pair<const char*, Eigen::Vector3d>, 6> kAxes = {{
        {"+x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
        {"+y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()},
        {"+z", Eigen::Vector3d::UnitZ()}, {"-z", -Eigen::Vector3d::UnitZ()}}};
    for (const auto& [name, v] : kAxes)
      if (s == name) return v;
    fail(n, field + " must be one of +x, -x, +y, -y, +z, -z (got '" + s + "')");
  }
  // `Bone` or `{bone: Bone, offset_m: [f, l, u]}`.
  BonePoint bone_point(const YAML::Node& n, const std::string& field) const {
    BonePoint p;
    p.mark = at(n);
    if (n.IsScalar()) {
      p.bone = text(n, field);
      return p;
    }
    only_keys(n, {"bone", "offset_m"}, field);
    if (!n["bone"]) fail(n, field + " needs a 'bone'");
    p.bone = text(n["bone"], field + ".bone");
    if (n["offset_m"]) p.offset_m = vec3(n["offset_m"], field + ".offset_m");
    return p;
  }
};

}  // namespace

RigMap parse_rig_map(const std::string& yaml_text, const std::string& file_label) {
  const Reader r{file_label};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError({file_label, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) throw InputError({file_label, 1, 1}, "a rig map must be a YAML mapping");
  r.only_keys(root, {"units_m", "up", "forward", "reference_frames", "joints", "face", "landmarks"}, "the rig map");

  RigMap map;
  map.file = file_label;
  for (const char* required : {"units_m", "up", "forward", "joints", "face"})
    if (!root[required]) throw InputError({file_label, 1, 1}, std::string("missing key '") + required + "'");
  map.unit_scale_m = r.number(root["units_m"], "units_m");
  if (!(map.unit_scale_m > 0.0)) r.fail(root["units_m"], "units_m must be > 0");
  map.up_clip = r.axis(root["up"], "up");
  map.forward_clip = r.axis(root["forward"], "forward");
  if (std::abs(map.up_clip.dot(map.forward_clip)) > 0.5) r.fail(root["forward"], "forward must be perpendicular to up");
  if (const YAML::Node n = root["reference_frames"]) {
    const double v = r.number(n, "reference_frames");
    if (!(v >= 0.0 && v <= 1000.0 && v == std::floor(v)))
      r.fail(n, "reference_frames must be a whole number in [0, 1000] (got " + n.Scalar() + ")");
    map.reference_frames = static_cast<int>(v);
  }

  const YAML::Node joints = root["joints"];
  if (!joints.IsMap()) r.fail(joints, "joints must be a mapping joint name -> bone");
  JointArray<bool> seen{};
  for (const auto& kv : joints) {
    const std::string name = kv.first.as<std::string>();
    const Joint j = parse_joint(name, r.at(kv.first));
    if (seen[index(j)]) r.fail(kv.first, "joint '" + name + "' is mapped twice");
    seen[index(j)] = true;
    map.joints[index(j)] = r.bone_point(kv.second, "joints." + name);
  }
  for (int i = 0; i < kNumJoints; ++i)
    if (!seen[i]) r.fail(joints, "joint '" + std::string(joint_name(static_cast<Joint>(i))) + "' is not mapped");

  const YAML::Node face = root["face"];
  r.only_keys(face, {"bone", "nose", "left_eye", "right_eye", "left_ear", "right_ear"}, "face");
  map.face_mark = r.at(face);
  if (!face["bone"]) r.fail(face, "face needs a 'bone'");
  map.face_bone = r.text(face["bone"], "face.bone");
  for (int i = 0; i < kNumFacePoints; ++i) {
    if (!face[kFaceNames[i]]) r.fail(face, std::string("face needs '") + kFaceNames[i] + "'");
    map.face_offsets_m[i] = r.vec3(face[kFaceNames[i]], std::string("face.") + kFaceNames[i]);
  }

  if (const YAML::Node lm = root["landmarks"]) {
    r.only_keys(lm, {"head_top", "r_toe", "l_toe"}, "landmarks");
    if (lm["head_top"]) map.head_top = r.bone_point(lm["head_top"], "landmarks.head_top");
    if (lm["r_toe"]) map.r_toe = r.bone_point(lm["r_toe"], "landmarks.r_toe");
    if (lm["l_toe"]) map.l_toe = r.bone_point(lm["l_toe"], "landmarks.l_toe");
  }
  return map;
}

RigMap load_rig_map(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_file(file);
  if (!text) throw InputError({file.string(), 0, 0}, "cannot open rig map");
  RigMap map = parse_rig_map(*text, file.string());
  map.file = file;
  return map;
}

std::filesystem::path default_rigs_dir() {
  if (const char* env = std::getenv("MVSKEL_RIGS_DIR"); env != nullptr && *env != '\0') return env;
  // The shipped maps live in the source tree's scenes/rigs/ (MVSKEL_SOURCE_DIR is set by CMake).
  return std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes" / "rigs";
}

}  // namespace mvskel::sim
