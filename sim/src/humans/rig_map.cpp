// Strict reading of rig mapping files (docs/rig-map.md) with core's YAML reader: every error is an
// InputError at the offending node's file:line:col, prefixed with its dotted key.
#include <array>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "mvskel/sim/humans/rig_map.hpp"

#include "humans/clip_axes.hpp"
#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::sim::humans {
namespace {

using core::yaml::MapReader;
using core::yaml::Value;

constexpr std::array<const char*, kNumFacePoints> kFaceNames = {"nose", "left_eye", "right_eye",
                                                                 "left_ear", "right_ear"};

std::string parse_bone_name(const Value& v) {
  const std::string bone = v.as_string();
  if (bone.empty()) v.fail("expected a bone name, got an empty string");
  return bone;
}

// `Bone` or `{bone: Bone, offset_m: [f, l, u]}`; the mark is the entry's own (human.cpp names it
// when the clip lacks the bone).
BonePoint parse_bone_point(const Value& v) {
  BonePoint p;
  p.mark = v.mark();
  if (!v.is_map()) {
    if (v.is_sequence()) v.fail("expected a bone name or {bone: <name>, offset_m: [f, l, u]}, got a sequence");
    p.bone = parse_bone_name(v);
    return p;
  }
  MapReader r = v.as_map({"bone", "offset_m"});
  p.bone = parse_bone_name(r.get("bone"));
  p.offset_m = r.vector_or<3>("offset_m", p.offset_m);
  return p;
}

std::vector<std::string> paper_joint_names() {
  std::vector<std::string> names;
  for (int i = 0; i < core::kNumJoints; ++i) names.emplace_back(core::joint_name(static_cast<core::Joint>(i)));
  return names;
}

// joint name -> bone point, all 15 joints, each once. The keys are read one by one (rather than
// through MapReader's key check) so that a wrong one reads "unknown joint name".
core::JointArray<BonePoint> parse_joints(const Value& joints) {
  joints.expect_map();
  const std::vector<std::string> names = paper_joint_names();
  core::JointArray<BonePoint> out;
  core::JointArray<std::optional<core::SourceMark>> first;  // where each joint was mapped
  for (const auto& kv : joints.node()) {
    const Value key(kv.first, joints.file(), joints.path(), joints.mark());
    const std::size_t j = key.as_choice(names, "joint name");
    if (first[j]) key.fail("joint '" + names[j] + "' is mapped twice (first at line " + std::to_string(first[j]->line) + ")");
    first[j] = key.mark();
    out[j] = parse_bone_point(Value(kv.second, joints.file(), joints.path() + "." + names[j], key.mark()));
  }
  for (std::size_t j = 0; j < names.size(); ++j)
    if (!first[j]) joints.fail("joint '" + names[j] + "' is not mapped (all 15 joints need a bone)");
  return out;
}

RigMap parse_root(const YAML::Node& root, const std::string& file) {
  const Value doc(root, file, "", core::SourceMark{file, 1, 1});
  MapReader r = doc.as_map({"units_m", "up", "forward", "reference_frames", "joints", "face", "landmarks"});
  RigMap map;
  map.file = file;
  map.unit_scale_m = r.get("units_m", "metres per clip unit").as_number(core::yaml::Range::positive());
  const ClipAxes axes = read_clip_axes(r);
  map.up_clip = axes.up;
  map.forward_clip = axes.forward;
  // The cgspeed CMU conversions hold one reference frame; 1000 only catches a misplaced number.
  map.reference_frames = r.int_or("reference_frames", map.reference_frames, 0, 1000);
  map.joints = parse_joints(r.get("joints", "joint name -> bone, all 15 joints"));

  const Value face = r.get("face", "the face bone and its 5 COCO points");
  MapReader f = face.as_map({"bone", "nose", "left_eye", "right_eye", "left_ear", "right_ear"});
  map.face_mark = face.mark();
  map.face_bone = parse_bone_name(f.get("bone"));
  for (int i = 0; i < kNumFacePoints; ++i) map.face_offsets_m[i] = f.get(kFaceNames[i]).as_vector<3>();

  if (auto lm = r.find("landmarks")) {
    MapReader l = lm->as_map({"head_top", "r_toe", "l_toe"});
    if (auto v = l.find("head_top")) map.head_top = parse_bone_point(*v);
    if (auto v = l.find("r_toe")) map.r_toe = parse_bone_point(*v);
    if (auto v = l.find("l_toe")) map.l_toe = parse_bone_point(*v);
  }
  return map;
}

}  // namespace

RigMap parse_rig_map(const std::string& yaml_text, const std::string& file_label) {
  return parse_root(core::yaml::parse_document(yaml_text, file_label), file_label);
}

RigMap load_rig_map(const std::filesystem::path& file) {
  RigMap map = parse_root(core::yaml::load_document(file), file.string());
  map.file = file;
  return map;
}

std::filesystem::path default_rigs_dir() {
  if (const char* env = std::getenv("MVSKEL_RIGS_DIR"); env != nullptr && *env != '\0') return env;
  // The shipped maps live in the source tree's scenes/rigs/ (MVSKEL_SOURCE_DIR is set by CMake).
  return std::filesystem::path(MVSKEL_SOURCE_DIR) / "scenes" / "rigs";
}

}  // namespace mvskel::sim::humans
