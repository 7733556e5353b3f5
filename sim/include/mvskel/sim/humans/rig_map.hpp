#pragma once
// Rig mapping files (docs/rig-map.md): which bone of a clip's skeleton carries each of the paper's
// 15 joints, where the COCO-17 face points sit on the head bone, the clip's units and axes.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "mvskel/core/error.hpp"
#include "mvskel/core/joints.hpp"

namespace mvskel::sim::humans {

// A point carried by a bone: the bone's origin plus an offset given in the rest-pose body frame
// (x forward, y left, z up; metres at the clip's own size), so offsets read the same in any rig.
struct BonePoint {
  std::string bone;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  core::SourceMark mark;  // where in the map file this entry is
};

// COCO-17 face points 0..4 (nose, left_eye, right_eye, left_ear, right_ear) on the face bone.
inline constexpr int kNumFacePoints = 5;

struct RigMap {
  std::filesystem::path file;
  double unit_scale_m = 1.0;          // metres per clip unit (`units_m`)
  Eigen::Vector3d up_clip = Eigen::Vector3d::UnitY();       // clip axis that points up
  Eigen::Vector3d forward_clip = Eigen::Vector3d::UnitZ();  // clip axis the rest pose faces
  // Leading animation frames that hold a reference pose rather than motion (`reference_frames`):
  // the cgspeed CMU conversions start with one T-pose frame for retargeting tools. They are
  // dropped when a person is built, so clip time 0 is the first frame of motion.
  int reference_frames = 0;
  core::JointArray<BonePoint> joints;
  std::string face_bone;
  std::array<Eigen::Vector3d, kNumFacePoints> face_offsets_m{};
  core::SourceMark face_mark;
  // Optional body landmarks (empty bone: estimated from the joints): top of the head, tips of
  // the toes. The procedural body uses them for its head and feet.
  std::optional<BonePoint> head_top, r_toe, l_toe;
};

// Reads a rig map. Malformed YAML, an unknown key, an unknown joint name, a missing joint or a bad
// axis is an InputError naming the file, line and column.
RigMap load_rig_map(const std::filesystem::path& file);
RigMap parse_rig_map(const std::string& yaml_text, const std::string& file_label);

// The shipped rig maps (scenes/rigs/): $MVSKEL_RIGS_DIR when set, else the source tree's folder.
std::filesystem::path default_rigs_dir();

}  // namespace mvskel::sim::humans
