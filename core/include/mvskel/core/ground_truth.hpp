#pragma once
// Exact ground truth that the simulator emits with every frame. Only the evaluator and the
// simulated 2D backend (which imitates a detector from it) may read it.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "mvskel/core/joints.hpp"

namespace mvskel::core {

enum class Visibility : std::uint8_t {
  Visible,          // in the colour image, and the pixel belongs to this person
  OutOfView,        // projects outside the colour image or behind the camera
  OccludedByOther,  // the pixel shows another person (or the room)
  SelfOccluded,     // the pixel shows this person, but another body part, in front of the joint
};
std::string_view visibility_name(Visibility v);

// Body-part labels of the part images (FrameTruth::part_colour; 0 = not a person). One per limb
// segment, so the simulated detector and the visibility test can tell self-occlusion from
// occlusion by others. The simulator paints them on its meshes' vertices.
enum class BodyPart : std::uint8_t {
  None = 0, Head, Neck, Torso, Pelvis,
  RUpperArm, RForearm, RHand, LUpperArm, LForearm, LHand,
  RThigh, RShin, RFoot, LThigh, LShin, LFoot,
  Count
};

// One person at one instant in the world.
struct PersonPose {
  int person_id = 0;
  JointArray<Eigen::Vector3d> p_world_m = zero_joints<Eigen::Vector3d>();
};

// One person as one camera saw it at one capture. Every field is at the colour stamp
// (FrameTruth::stamp_s) except uv_depth_px, which is at the depth stamp (the capture's
// RgbdFrame::stamp_s): a Kinect v2 captures colour and depth at different instants.
struct PersonView {
  int person_id = 0;
  JointArray<Eigen::Vector3d> p_world_m = zero_joints<Eigen::Vector3d>();     // colour stamp
  JointArray<Eigen::Vector3d> p_colour_m = zero_joints<Eigen::Vector3d>();    // colour camera frame
  JointArray<Eigen::Vector2d> uv_colour_px = zero_joints<Eigen::Vector2d>();  // colour image (distorted)
  JointArray<Eigen::Vector2d> uv_depth_px = zero_joints<Eigen::Vector2d>();   // depth image, depth stamp
  JointArray<Visibility> visibility{};        // in the colour image, colour stamp
  int mask_area_px = 0;                       // pixels of this person in the colour image
};

struct FrameTruth {
  int camera_index = -1;
  std::uint64_t frame_index = 0;
  double stamp_s = 0.0;            // colour capture time: the instant of every field but uv_depth_px
  std::vector<PersonView> people;
  // Per-pixel person id + 1 in the colour image (0 = background), CV_16UC1; body-part labels
  // (sim::BodyPart values, 0 = none), CV_8UC1. Used by the simulated detector for occluders.
  cv::Mat instance_colour;
  cv::Mat part_colour;
};

}  // namespace mvskel::core
