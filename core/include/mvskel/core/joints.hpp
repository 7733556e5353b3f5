#pragma once
// Joint sets. Internally everything uses the paper's 15-joint model in the order of the original
// implementation (MPI-style, CHEST last); COCO-17 and BODY_25 appear only at the edges (CNN
// outputs, rig mapping files). Names in files are the lower-case snake_case names below.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "mvskel/core/error.hpp"

namespace mvskel::core {

enum class Joint : std::uint8_t {
  Head, Neck, RShoulder, RElbow, RWrist, LShoulder, LElbow, LWrist,
  RHip, RKnee, RAnkle, LHip, LKnee, LAnkle, Chest
};
inline constexpr int kNumJoints = 15;

template <class T>
using JointArray = std::array<T, kNumJoints>;

// Every joint at zero. For default member initialisers of Eigen arrays: `JointArray<Vector3d> a{}`
// leaves the vectors uninitialised (Eigen's default constructor does not zero).
template <class Vec>
JointArray<Vec> zero_joints() {
  JointArray<Vec> a;
  a.fill(Vec::Zero());
  return a;
}

constexpr int index(Joint j) { return static_cast<int>(j); }

std::string_view joint_name(Joint j);                        // "head", "r_shoulder", ...
std::optional<Joint> joint_from_name(std::string_view name);
// As joint_from_name, but an unknown name is an InputError at `where` listing the valid names.
Joint parse_joint(std::string_view name, const SourceMark& where);

enum class JointSet { Paper15, Coco17, Body25 };
int joint_count(JointSet set);
std::string_view joint_set_name(JointSet set);               // "paper15", "coco17", "body25"
std::optional<JointSet> joint_set_from_name(std::string_view name);
std::string_view joint_name(JointSet set, int i);            // "nose", "left_eye", "mid_hip"...
std::optional<int> joint_index(JointSet set, std::string_view name);

// Where a joint of COCO-17 / BODY_25 goes in the 15-joint model (nullopt: dropped).
// COCO-17 nose -> HEAD as in the original (its network was COCO-18, nose became HEAD). COCO-17 has
// no neck: NECK is synthesised as the shoulders' midpoint (see to_paper15).
std::optional<Joint> coco17_to_paper(int coco_index);
// BODY_25: 0-7 -> 0-7, 8 (MidHip) -> CHEST, 9-14 -> 8-13, rest dropped (the original's mapping).
std::optional<Joint> body25_to_paper(int body25_index);

// A skeleton of 2D or 3D points with a per-joint confidence (0 = missing).
template <int Dim>
struct KeypointSet {
  JointArray<Eigen::Matrix<double, Dim, 1>> p = zero_joints<Eigen::Matrix<double, Dim, 1>>();
  JointArray<float> confidence{};
};

// COCO-17 keypoints (17 points, confidence 0 = missing) -> the 15-joint model, with NECK as the
// shoulders' midpoint when both are present, and CHEST by chest_2d. Confidence of a synthesised
// joint is the minimum of its sources.
KeypointSet<2> coco17_to_paper15(const std::array<Eigen::Vector2d, 17>& uv_px,
                                 const std::array<float, 17>& confidence);

// The original's CHEST rule (shared/notes/original-implementation.md), on camera-frame points in
// metres: with NECK and both hips valid, q = (rhip + lhip)/2 and chest = q + normalize(neck - q)/6
// with z = mean(q.z, neck.z); otherwise, with both hips and both shoulders valid,
// 0.4 (rhip + lhip) + 0.1 (lshoulder + rshoulder). Returns nullopt when neither applies.
std::optional<Eigen::Vector3d> chest_rule(const JointArray<Eigen::Vector3d>& p_camera,
                                          const JointArray<bool>& valid);
// CHEST where the ground truth puts it (scenes/rigs: 1/6 m above the hip centre along the spine),
// in 3D on camera-frame points in metres: with NECK and both hips valid, q + normalize(neck - q)/6;
// otherwise, with both hips and both shoulders, chest_2d's weights, a third of the way from the hip
// centre to the shoulder centre. Unlike chest_rule no coordinate is replaced: the original's
// z = mean(q.z, neck.z) puts CHEST at the depth half-way to the neck's while it lies a third of the
// way there, an error along the ray of a sixth of the hip-to-neck depth difference, which a camera
// looking down on a person makes large (docs/detector.md). Returns nullopt when neither applies.
std::optional<Eigen::Vector3d> chest_along_spine(const JointArray<Eigen::Vector3d>& p_camera,
                                                 const JointArray<bool>& valid);
// The 2D counterpart used to place CHEST in the image, with both hips and both shoulders: the
// first rule's point, 1/6 m from the hip centre towards the shoulders, taking the hip-centre to
// shoulder-centre distance as 0.5 m (0.288 of the standing height by Drillis & Contini's segment
// proportions, at 1.75 m), i.e. a third of the way: 1/3 (rhip + lhip) + 1/6 (rshoulder + lshoulder).
// (The second rule's weights, 0.8 / 0.2 of the way, put it 10 cm up, 15-35 px below the ground
// truth's CHEST on the default scene's QHD frames.)
std::optional<Eigen::Vector2d> chest_2d(const JointArray<Eigen::Vector2d>& uv_px,
                                        const JointArray<bool>& valid);

// Left/right mirror of a joint (RShoulder <-> LShoulder...); Head, Neck, Chest map to themselves.
Joint mirror(Joint j);

}  // namespace mvskel::core
