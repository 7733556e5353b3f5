#include "mvskel/sim/truth/frame_truth.hpp"

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "mvskel/sim/mesh.hpp"

namespace mvskel::sim::truth {
namespace {

// The body parts whose surface a joint sits under: the two segments it connects (plus the torso
// for the shoulder and hip joints, whose surface there is the torso's).
bool adjacent(core::Joint j, core::BodyPart p) {
  using B = core::BodyPart;
  const auto any = [p](std::initializer_list<B> parts) {
    for (B q : parts)
      if (q == p) return true;
    return false;
  };
  switch (j) {
    case core::Joint::Head: return any({B::Head});
    case core::Joint::Neck: return any({B::Neck, B::Head, B::Torso});
    case core::Joint::Chest: return any({B::Torso});
    case core::Joint::RShoulder: return any({B::Torso, B::Neck, B::RUpperArm});
    case core::Joint::LShoulder: return any({B::Torso, B::Neck, B::LUpperArm});
    case core::Joint::RElbow: return any({B::RUpperArm, B::RForearm});
    case core::Joint::LElbow: return any({B::LUpperArm, B::LForearm});
    case core::Joint::RWrist: return any({B::RForearm, B::RHand});
    case core::Joint::LWrist: return any({B::LForearm, B::LHand});
    case core::Joint::RHip: return any({B::Pelvis, B::Torso, B::RThigh});
    case core::Joint::LHip: return any({B::Pelvis, B::Torso, B::LThigh});
    case core::Joint::RKnee: return any({B::RThigh, B::RShin});
    case core::Joint::LKnee: return any({B::LThigh, B::LShin});
    case core::Joint::RAnkle: return any({B::RShin, B::RFoot});
    case core::Joint::LAnkle: return any({B::LShin, B::LFoot});
  }
  return false;
}

const core::PersonPose& depth_pose_of(int person_id, std::span<const core::PersonPose> depth_poses) {
  for (const core::PersonPose& p : depth_poses)
    if (p.person_id == person_id) return p;
  throw std::invalid_argument("make_frame_truth: person " + std::to_string(person_id) +
                              " has a colour-stamp pose but no depth-stamp pose");
}

}  // namespace

core::FrameTruth make_frame_truth(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                            const CapturePoses& poses, const render::ColourView& view) {
  core::FrameTruth truth;
  truth.camera_index = camera_index;
  truth.frame_index = frame_index;
  truth.stamp_s = poses.colour_stamp_s;
  truth.instance_colour = view.instance;
  truth.part_colour = view.part;

  const core::Isometry3 T_colour_world = camera.T_world_colour.inverse();
  const core::Isometry3 T_depth_world = camera.T_world_depth().inverse();
  const core::PinholeCamera& colour = camera.calib.colour;
  const core::PinholeCamera& depth = camera.calib.depth;

  for (const core::PersonPose& pose : poses.colour) {
    // The depth image was captured at the depth stamp: its projections come from the pose then.
    const core::PersonPose& depth_pose = depth_pose_of(pose.person_id, poses.depth);
    core::PersonView pv;
    pv.person_id = pose.person_id;
    pv.p_world_m = pose.p_world_m;
    const auto instance_id = static_cast<std::uint16_t>(pose.person_id + 1);
    for (int i = 0; i < core::kNumJoints; ++i) {
      const Eigen::Vector3d p_c = T_colour_world * pose.p_world_m[i];
      const Eigen::Vector3d p_d = T_depth_world * depth_pose.p_world_m[i];
      pv.p_colour_m[i] = p_c;
      pv.uv_colour_px[i] = p_c.z() > 1e-6 ? core::project(colour, p_c) : Eigen::Vector2d(-1, -1);
      pv.uv_depth_px[i] = p_d.z() > 1e-6 ? core::project(depth, p_d) : Eigen::Vector2d(-1, -1);
      if (p_c.z() <= 1e-6 || !colour.contains(pv.uv_colour_px[i])) {
        pv.visibility[i] = core::Visibility::OutOfView;
        continue;
      }
      const int u = static_cast<int>(std::floor(pv.uv_colour_px[i].x()));
      const int v = static_cast<int>(std::floor(pv.uv_colour_px[i].y()));
      const std::uint16_t seen = view.instance.empty() ? 0 : view.instance.at<std::uint16_t>(v, u);
      if (seen == instance_id) {
        const auto part = static_cast<core::BodyPart>(view.part.at<std::uint8_t>(v, u));
        pv.visibility[i] =
            adjacent(static_cast<core::Joint>(i), part) ? core::Visibility::Visible : core::Visibility::SelfOccluded;
      } else {
        pv.visibility[i] = core::Visibility::OccludedByOther;
      }
    }
    if (!view.instance.empty()) pv.mask_area_px = cv::countNonZero(view.instance == instance_id);
    truth.people.push_back(pv);
  }
  return truth;
}

core::FrameTruth make_frame_truth(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                            double stamp_s, std::span<const core::PersonPose> poses, const render::ColourView& view) {
  return make_frame_truth(camera, camera_index, frame_index, CapturePoses{stamp_s, poses, poses}, view);
}

}  // namespace mvskel::sim::truth
