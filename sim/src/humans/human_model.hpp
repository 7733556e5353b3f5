#pragma once
// What make_human loads and derives, shared by the posing, skinning and body code (private).
//
// Frames: "clip" = the file's own units and axes; "body" = metres, x forward / y left / z up of
// the rest pose, scaled to the person's height, feet on the floor (z = 0) at the clip's lowest
// instant; "world" = the scene, after the placement (xy, heading, path).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "mvskel/sim/humans/human.hpp"
#include "mvskel/sim/humans/motion.hpp"
#include "mvskel/sim/humans/rig_map.hpp"

namespace mvskel::sim::humans {

// Up to four bone influences per vertex (linear-blend skinning). Indices are into
// SkinnedBody::skin_bones; unused slots have weight 0.
struct SkinInfluence {
  std::array<std::uint16_t, 4> bone{};
  std::array<float, 4> weight{};
};

struct SkinnedBody {
  TriangleMesh rest;                      // body frame, rest pose
  std::vector<SkinInfluence> influence;   // per vertex
  std::vector<int> skin_bones;            // skeleton bone of each skin bone
  // Per skin bone: body-frame rest transform of that bone, inverted (the bind matrix). For bodies
  // retargeted to another rest pose it is the target's rest, not the clip's.
  std::vector<Eigen::Affine3d> inverse_bind;
};

struct Retarget;  // a body with its own rest pose (human_body.cpp)

struct HumanModel {
  PersonSpec spec;
  MotionClip clip;
  RigMap rig;
  core::JointArray<int> joint_bone{};               // skeleton bone carrying each joint
  core::JointArray<Eigen::Vector3d> joint_local =
      core::zero_joints<Eigen::Vector3d>();  // in that bone's frame, clip units
  int face_bone = -1;
  std::array<Eigen::Vector3d, kNumFacePoints> face_local{};
  int root_bone = -1;                         // topmost bone with position keys (root motion)
  double unit_scale_m = 1.0, height_scale = 1.0, clip_standing_height_m = 0.0;
  Eigen::Affine3d T_body_clip = Eigen::Affine3d::Identity();
  Eigen::Vector2d root_start_xy = Eigen::Vector2d::Zero();  // body frame, at scene time 0
  std::vector<Eigen::Affine3d> rest_global_body;            // T_body_clip * rest globals
  SkinnedBody body;
  // Set for bodies rigged to their own rest skeleton (BodyKind::Human): the ground truth and the
  // skin then follow the retargeted skeleton, whose bone lengths are the body's.
  std::shared_ptr<const Retarget> retarget;
};

// Bone transforms of one instant: clip-local, clip-global, and the world placement.
struct BonePose {
  std::vector<Eigen::Affine3d> local, global;  // global: clip frame
  Eigen::Affine3d T_world_clip = Eigen::Affine3d::Identity();
};
void pose_bones(const HumanModel& model, double t_s, BonePose& out);

// Root xy at scene time t when following a path (piecewise linear in time, clamped at its ends),
// and the heading along it (radians about z), smoothed over a +-0.25 s window so corners turn.
Eigen::Vector2d path_xy(const std::vector<Waypoint>& path, double t_s);
double path_heading_rad(const std::vector<Waypoint>& path, double t_s);

// World pose of a point carried by a bone (clip units in the bone's frame).
inline Eigen::Vector3d carried_point(const BonePose& pose, int bone, const Eigen::Vector3d& local) {
  return pose.T_world_clip * (pose.global[bone] * local);
}

// Linear-blend skinning of `body` with the posed bones into `out` (buffers reused).
void skin_body(const SkinnedBody& body, const BonePose& pose, TriangleMesh& out);
using SkinMatrix = Eigen::Matrix<float, 3, 4>;  // world from body rest, per skin bone
void skin_with(const SkinnedBody& body, const SkinMatrix* bone_matrices, TriangleMesh& out);

// The retargeted skeleton at one instant (world frame).
struct RetargetPose {
  std::vector<SkinMatrix> skin;                      // per skin bone of the body
  core::JointArray<Eigen::Vector3d> joint_world = core::zero_joints<Eigen::Vector3d>();
  std::array<Eigen::Vector3d, kNumFacePoints> face_world{};
  std::vector<BoneSegment> segments;
};
void retarget_pose(const HumanModel& model, const BonePose& pose, RetargetPose& out);

// The bodies (mannequin.cpp, asset_body.cpp, human_body.cpp): built from a model whose clip, rig
// and frames are set up, in the body frame's rest pose.
SkinnedBody build_mannequin(const HumanModel& model);
SkinnedBody build_asset_body(const HumanModel& model);
// Builds the body and sets model.retarget.
SkinnedBody build_human_zae_body(HumanModel& model);

// Rest-pose body-frame landmarks the bodies are built around (human.cpp).
struct RestLandmarks {
  core::JointArray<Eigen::Vector3d> joint;  // the 15 joints
  Eigen::Vector3d head_base, head_top, r_toe, l_toe, r_heel, l_heel;
  double size = 1.0;                  // height_m / 1.75: scales the body's radii
};
RestLandmarks rest_landmarks(const HumanModel& model);

}  // namespace mvskel::sim::humans
