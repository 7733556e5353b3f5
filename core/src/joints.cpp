#include "mvskel/core/joints.hpp"

#include <Eigen/Geometry>

#include "mvskel/core/ground_truth.hpp"

namespace mvskel::core {
namespace {

constexpr std::array<std::string_view, kNumJoints> kPaperNames = {
    "head", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow", "l_wrist",
    "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "chest"};

// COCO-17 keypoint order (cocodataset.org keypoints task; MoveNet and PoseNet use it).
constexpr std::array<std::string_view, 17> kCocoNames = {
    "nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip", "right_hip", "left_knee",
    "right_knee", "left_ankle", "right_ankle"};

// OpenPose BODY_25 order (openpose doc/02_output.md).
constexpr std::array<std::string_view, 25> kBody25Names = {
    "nose", "neck", "right_shoulder", "right_elbow", "right_wrist", "left_shoulder", "left_elbow",
    "left_wrist", "mid_hip", "right_hip", "right_knee", "right_ankle", "left_hip", "left_knee",
    "left_ankle", "right_eye", "left_eye", "right_ear", "left_ear", "left_big_toe",
    "left_small_toe", "left_heel", "right_big_toe", "right_small_toe", "right_heel"};

std::string valid_names() {
  std::string s;
  for (auto n : kPaperNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace

std::string_view joint_name(Joint j) { return kPaperNames[index(j)]; }

std::optional<Joint> joint_from_name(std::string_view name) {
  for (int i = 0; i < kNumJoints; ++i)
    if (kPaperNames[i] == name) return static_cast<Joint>(i);
  return std::nullopt;
}

Joint parse_joint(std::string_view name, const SourceMark& where) {
  if (auto j = joint_from_name(name)) return *j;
  throw InputError(where, "unknown joint name '" + std::string(name) + "' (valid: " + valid_names() + ")");
}

int joint_count(JointSet set) {
  switch (set) {
    case JointSet::Paper15: return kNumJoints;
    case JointSet::Coco17: return 17;
    case JointSet::Body25: return 25;
  }
  return 0;
}

std::string_view joint_set_name(JointSet set) {
  switch (set) {
    case JointSet::Paper15: return "paper15";
    case JointSet::Coco17: return "coco17";
    case JointSet::Body25: return "body25";
  }
  return "";
}

std::optional<JointSet> joint_set_from_name(std::string_view name) {
  for (JointSet s : {JointSet::Paper15, JointSet::Coco17, JointSet::Body25})
    if (joint_set_name(s) == name) return s;
  return std::nullopt;
}

std::string_view joint_name(JointSet set, int i) {
  switch (set) {
    case JointSet::Paper15: return kPaperNames.at(i);
    case JointSet::Coco17: return kCocoNames.at(i);
    case JointSet::Body25: return kBody25Names.at(i);
  }
  return "";
}

std::optional<int> joint_index(JointSet set, std::string_view name) {
  for (int i = 0; i < joint_count(set); ++i)
    if (joint_name(set, i) == name) return i;
  return std::nullopt;
}

std::optional<Joint> coco17_to_paper(int c) {
  switch (c) {
    case 0: return Joint::Head;
    case 5: return Joint::LShoulder;
    case 6: return Joint::RShoulder;
    case 7: return Joint::LElbow;
    case 8: return Joint::RElbow;
    case 9: return Joint::LWrist;
    case 10: return Joint::RWrist;
    case 11: return Joint::LHip;
    case 12: return Joint::RHip;
    case 13: return Joint::LKnee;
    case 14: return Joint::RKnee;
    case 15: return Joint::LAnkle;
    case 16: return Joint::RAnkle;
    default: return std::nullopt;  // eyes and ears
  }
}

std::optional<Joint> body25_to_paper(int b) {
  if (b >= 0 && b <= 7) return static_cast<Joint>(b);
  if (b == 8) return Joint::Chest;
  if (b >= 9 && b <= 14) return static_cast<Joint>(b - 1);
  return std::nullopt;
}

KeypointSet<2> coco17_to_paper15(const std::array<Eigen::Vector2d, 17>& uv, const std::array<float, 17>& conf) {
  KeypointSet<2> out;
  for (int c = 0; c < 17; ++c) {
    if (auto j = coco17_to_paper(c)) {
      out.p[index(*j)] = uv[c];
      out.confidence[index(*j)] = conf[c];
    }
  }
  const int ls = index(Joint::LShoulder), rs = index(Joint::RShoulder);
  if (out.confidence[ls] > 0 && out.confidence[rs] > 0) {
    out.p[index(Joint::Neck)] = 0.5 * (out.p[ls] + out.p[rs]);
    out.confidence[index(Joint::Neck)] = std::min(out.confidence[ls], out.confidence[rs]);
  }
  JointArray<bool> valid{};
  for (int i = 0; i < kNumJoints; ++i) valid[i] = out.confidence[i] > 0;
  if (auto chest = chest_2d(out.p, valid)) {
    out.p[index(Joint::Chest)] = *chest;
    float c = 1.0f;
    for (Joint j : {Joint::LHip, Joint::RHip, Joint::LShoulder, Joint::RShoulder}) c = std::min(c, out.confidence[index(j)]);
    out.confidence[index(Joint::Chest)] = c;
  }
  return out;
}

namespace {

// The original's first CHEST rule, shared by both 3D rules: with NECK and both hips valid,
// q + normalize(neck - q)/6 for the hip centre q.
std::optional<Eigen::Vector3d> sixth_of_a_metre_towards_neck(const JointArray<Eigen::Vector3d>& p,
                                                             const JointArray<bool>& valid) {
  if (!valid[index(Joint::Neck)] || !valid[index(Joint::RHip)] || !valid[index(Joint::LHip)]) return std::nullopt;
  const Eigen::Vector3d q = 0.5 * (p[index(Joint::RHip)] + p[index(Joint::LHip)]);
  const Eigen::Vector3d up = p[index(Joint::Neck)] - q;
  if (!(up.norm() > 1e-9)) return std::nullopt;
  return Eigen::Vector3d(q + up.normalized() / 6.0);
}

bool hips_and_shoulders(const JointArray<bool>& valid) {
  return valid[index(Joint::RHip)] && valid[index(Joint::LHip)] && valid[index(Joint::RShoulder)] &&
         valid[index(Joint::LShoulder)];
}

}  // namespace

std::optional<Eigen::Vector3d> chest_rule(const JointArray<Eigen::Vector3d>& p, const JointArray<bool>& valid) {
  const auto at = [&](Joint j) -> const Eigen::Vector3d& { return p[index(j)]; };
  if (auto chest = sixth_of_a_metre_towards_neck(p, valid)) {
    chest->z() = 0.5 * (0.5 * (at(Joint::RHip).z() + at(Joint::LHip).z()) + at(Joint::Neck).z());
    return chest;
  }
  if (hips_and_shoulders(valid))
    return 0.4 * (at(Joint::RHip) + at(Joint::LHip)) + 0.1 * (at(Joint::LShoulder) + at(Joint::RShoulder));
  return std::nullopt;
}

std::optional<Eigen::Vector3d> chest_along_spine(const JointArray<Eigen::Vector3d>& p, const JointArray<bool>& valid) {
  if (auto chest = sixth_of_a_metre_towards_neck(p, valid)) return chest;
  if (hips_and_shoulders(valid))
    return Eigen::Vector3d((p[index(Joint::RHip)] + p[index(Joint::LHip)]) / 3.0 +
                           (p[index(Joint::LShoulder)] + p[index(Joint::RShoulder)]) / 6.0);
  return std::nullopt;
}

std::optional<Eigen::Vector2d> chest_2d(const JointArray<Eigen::Vector2d>& uv, const JointArray<bool>& valid) {
  if (hips_and_shoulders(valid))
    return (uv[index(Joint::RHip)] + uv[index(Joint::LHip)]) / 3.0 +
           (uv[index(Joint::LShoulder)] + uv[index(Joint::RShoulder)]) / 6.0;
  return std::nullopt;
}

Joint mirror(Joint j) {
  switch (j) {
    case Joint::RShoulder: return Joint::LShoulder;
    case Joint::RElbow: return Joint::LElbow;
    case Joint::RWrist: return Joint::LWrist;
    case Joint::LShoulder: return Joint::RShoulder;
    case Joint::LElbow: return Joint::RElbow;
    case Joint::LWrist: return Joint::RWrist;
    case Joint::RHip: return Joint::LHip;
    case Joint::RKnee: return Joint::LKnee;
    case Joint::RAnkle: return Joint::LAnkle;
    case Joint::LHip: return Joint::RHip;
    case Joint::LKnee: return Joint::RKnee;
    case Joint::LAnkle: return Joint::RAnkle;
    default: return j;
  }
}

std::string_view visibility_name(Visibility v) {
  switch (v) {
    case Visibility::Visible: return "visible";
    case Visibility::OutOfView: return "out_of_view";
    case Visibility::OccludedByOther: return "occluded";
    case Visibility::SelfOccluded: return "self_occluded";
  }
  return "";
}

}  // namespace mvskel::core
