#pragma once
// Simulated people: a motion clip, its rig map and a skinned body, placed in the world. Ground
// truth (pose_at) and the posed mesh (pose_mesh) come from the same bone transforms, so the joints
// are exactly where the rendered body has them. docs/humans.md explains frames and conventions.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/sim/humans/person.hpp"
#include "mvskel/sim/mesh.hpp"

namespace mvskel::sim::humans {

struct HumanModel;  // the loaded clip, rig and body (sim/src/humans/human_model.hpp)

// One person ready to pose. Cheap to copy (the model is shared and immutable), safe to pose from
// several threads at once.
struct Human {
  int person_id = 0;
  std::string name;
  std::shared_ptr<const HumanModel> model;
};

// Loads the clip, the rig map (MotionSpec::rig_map, or the first map in default_rigs_dir() whose
// bones all exist in the clip) and builds the body. A missing or unreadable file, a bone the map
// names that the clip lacks, or a body asset that does not fit is an InputError naming the file
// and bone, at PersonSpec::mark for problems in the scene and at the map's line for map problems.
Human make_human(const PersonSpec& spec);

// Exact world positions of the 15 joints at scene time t.
core::PersonPose pose_at(const Human& human, double t_s);
// The same for every human, in their order.
std::vector<core::PersonPose> poses_at(const std::vector<Human>& humans, double t_s);

// COCO-17 keypoints in world coordinates (cocodataset.org order): the face points (nose, eyes,
// ears) from the head bone and the rig map's face offsets, the others at the paper joints.
std::array<Eigen::Vector3d, 17> coco17_at(const Human& human, double t_s);

// The skinned body at scene time t in the world frame: positions, unit normals, per-vertex
// colours from the Appearance and BodyPart labels. `out` keeps its buffers: after the first call
// for this human nothing is reallocated (one mesh may serve several people in turn).
void pose_mesh(const Human& human, double t_s, TriangleMesh& out);

// A bone as a world segment (its origin to its child's origin), for drawing and tests.
struct BoneSegment {
  Eigen::Vector3d a_m, b_m;
};
std::vector<BoneSegment> bone_segments_at(const Human& human, double t_s);

// Facts about a loaded human (what `mvskel pose` prints).
struct HumanInfo {
  double clip_duration_s = 0.0;
  double clip_key_rate_hz = 0.0;
  double unit_scale_m = 0.0;         // metres per clip unit (before height scaling)
  double clip_standing_height_m = 0.0;  // of the clip's rest skeleton at unit_scale_m
  double height_scale = 1.0;         // height_m / clip_standing_height_m
  int vertex_count = 0;
  int triangle_count = 0;
};
HumanInfo describe(const Human& human);

}  // namespace mvskel::sim::humans
