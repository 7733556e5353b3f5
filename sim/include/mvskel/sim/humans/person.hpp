#pragma once
// The plain description of one simulated person as a scene file gives it. The humans module
// (motion clips, rigs, bodies, skinning) turns it into a posed mesh and ground-truth joints.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/mesh.hpp"

namespace mvskel::sim::humans {

enum class BodyKind {
  Mannequin,  // procedural mesh built around the skeleton: needs no asset
  Human,      // assimp-testmodels Collada/human.zae, auto-rigged to the motion's skeleton
  Asset,      // any rigged asset assimp reads (FBX / glTF / Collada with skin)
};

struct BodySpec {
  BodyKind kind = BodyKind::Mannequin;
  std::filesystem::path asset;  // for Asset (and Human when not at the default location)
  double height_m = 1.75;       // the skeleton and mesh are scaled to this standing height
  double girth = 1.0;           // limb / torso thickness factor
  int max_triangles = 8000;     // simplification budget for mesh bodies
};

struct MotionSpec {
  std::filesystem::path clip;     // BVH / FBX / glTF / Collada file with an animation
  std::filesystem::path rig_map;  // bone -> joint mapping file (scenes/rigs/*.yaml); empty: by clip
  double time_offset_s = 0.0;     // clip time at scene time 0
  double speed = 1.0;             // clip seconds per scene second
  bool loop = true;               // false: clamp at the last frame
  double unit_scale = 0.0;        // metres per clip unit; 0: from the rig map / detected
};

struct Waypoint {
  double t_s = 0.0;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
};

struct Placement {
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();  // where the clip's root starts on the floor
  double heading_deg = 0.0;                        // rotation about world z
  bool keep_root_translation = true;               // apply the clip's own root motion
  std::vector<Waypoint> path;                      // optional: walk this path instead (root xy overridden)
};

struct Appearance {
  Rgb8 skin{224, 172, 140};
  Rgb8 shirt{40, 90, 170};
  Rgb8 trousers{50, 50, 60};
  Rgb8 shoes{25, 25, 25};
  Rgb8 hair{60, 40, 25};
};

struct PersonSpec {
  std::string name;
  int id = 0;  // stable id used in ground truth (order in the scene file)
  BodySpec body;
  MotionSpec motion;
  Placement placement;
  Appearance appearance;
  core::SourceMark mark;  // where the person is in the scene file, for later errors (missing bone...)
};

}  // namespace mvskel::sim::humans
