// Joint sets: the paper's 15-joint model, COCO-17 and BODY_25, names in files, mappings, CHEST.
#include <map>
#include <random>
#include <set>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "mvskel/core/joints.hpp"

namespace mvskel::core {
namespace {

TEST(JointNames, PaperOrderIsTheOriginalImplementations) {
  // shared/notes/original-implementation.md: HEAD, NECK, RSHOULDER, ... LANKLE, CHEST.
  const std::vector<std::string> expected = {"head",  "neck",   "r_shoulder", "r_elbow", "r_wrist",
                                             "l_shoulder", "l_elbow", "l_wrist", "r_hip", "r_knee",
                                             "r_ankle", "l_hip", "l_knee", "l_ankle", "chest"};
  ASSERT_EQ(kNumJoints, 15);
  for (int i = 0; i < kNumJoints; ++i) EXPECT_EQ(joint_name(static_cast<Joint>(i)), expected[i]);
  EXPECT_EQ(index(Joint::Chest), 14);
}

TEST(JointNames, EveryNameOfEverySetRoundTripsAndIsUnique) {
  for (JointSet set : {JointSet::Paper15, JointSet::Coco17, JointSet::Body25}) {
    ASSERT_EQ(joint_set_from_name(joint_set_name(set)), set);
    std::set<std::string_view> seen;
    for (int i = 0; i < joint_count(set); ++i) {
      const std::string_view name = joint_name(set, i);
      EXPECT_TRUE(seen.insert(name).second) << "duplicate " << name;
      EXPECT_EQ(joint_index(set, name), i);
      for (char c : name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << name << " is not snake_case";
    }
  }
  EXPECT_EQ(joint_count(JointSet::Coco17), 17);
  EXPECT_EQ(joint_count(JointSet::Body25), 25);
  EXPECT_FALSE(joint_set_from_name("coco18"));
  EXPECT_FALSE(joint_index(JointSet::Coco17, "neck"));  // COCO-17 has no neck
  for (int i = 0; i < kNumJoints; ++i)
    EXPECT_EQ(joint_from_name(joint_name(static_cast<Joint>(i))), static_cast<Joint>(i));
}

TEST(JointNames, ParseJointNamesTheValidOnesAndThePosition) {
  EXPECT_EQ(parse_joint("l_knee", {"rig.yaml", 3, 7}), Joint::LKnee);
  try {
    parse_joint("left_knee", {"rig.yaml", 3, 7});
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("rig.yaml:3:7: ", 0), 0u) << what;
    EXPECT_NE(what.find("'left_knee'"), std::string::npos) << what;
    EXPECT_NE(what.find("l_knee"), std::string::npos) << what;
  }
}

TEST(JointMappings, Coco17ToPaper) {
  const auto coco = [](std::string_view n) { return *joint_index(JointSet::Coco17, n); };
  EXPECT_EQ(coco17_to_paper(coco("nose")), Joint::Head);  // the original's COCO-18 nose became HEAD
  EXPECT_EQ(coco17_to_paper(coco("left_shoulder")), Joint::LShoulder);
  EXPECT_EQ(coco17_to_paper(coco("right_shoulder")), Joint::RShoulder);
  EXPECT_EQ(coco17_to_paper(coco("left_wrist")), Joint::LWrist);
  EXPECT_EQ(coco17_to_paper(coco("right_knee")), Joint::RKnee);
  EXPECT_EQ(coco17_to_paper(coco("left_ankle")), Joint::LAnkle);
  for (auto n : {"left_eye", "right_eye", "left_ear", "right_ear"}) EXPECT_FALSE(coco17_to_paper(coco(n))) << n;
  // Every paper joint but NECK and CHEST (synthesised) has exactly one COCO source, and the names
  // agree on the side ("left_x" -> "l_x").
  std::map<Joint, int> sources;
  for (int c = 0; c < 17; ++c)
    if (auto j = coco17_to_paper(c)) {
      ++sources[*j];
      const std::string coco_name(joint_name(JointSet::Coco17, c));
      const std::string paper_name(joint_name(*j));
      if (coco_name.rfind("left_", 0) == 0) {
        EXPECT_EQ(paper_name, "l_" + coco_name.substr(5));
      } else if (coco_name.rfind("right_", 0) == 0) {
        EXPECT_EQ(paper_name, "r_" + coco_name.substr(6));
      }
    }
  for (int i = 0; i < kNumJoints; ++i) {
    const Joint j = static_cast<Joint>(i);
    EXPECT_EQ(sources[j], (j == Joint::Neck || j == Joint::Chest) ? 0 : 1) << joint_name(j);
  }
}

TEST(JointMappings, Body25ToPaperIsTheOriginalsMapping) {
  for (int b = 0; b < 8; ++b) EXPECT_EQ(body25_to_paper(b), static_cast<Joint>(b));
  EXPECT_EQ(body25_to_paper(*joint_index(JointSet::Body25, "mid_hip")), Joint::Chest);
  for (int b = 9; b <= 14; ++b) EXPECT_EQ(body25_to_paper(b), static_cast<Joint>(b - 1));
  for (int b = 15; b < 25; ++b) EXPECT_FALSE(body25_to_paper(b));
  // The names agree: BODY_25 right_knee -> r_knee, etc.
  EXPECT_EQ(body25_to_paper(*joint_index(JointSet::Body25, "right_knee")), Joint::RKnee);
  EXPECT_EQ(body25_to_paper(*joint_index(JointSet::Body25, "left_ankle")), Joint::LAnkle);
  EXPECT_EQ(body25_to_paper(*joint_index(JointSet::Body25, "neck")), Joint::Neck);
}

TEST(JointMappings, Coco17ToPaper15SynthesisesNeckAndChest) {
  std::array<Eigen::Vector2d, 17> uv;
  std::array<float, 17> conf;
  for (int c = 0; c < 17; ++c) {
    uv[c] = Eigen::Vector2d(10.0 * c, 100.0 + c);
    conf[c] = 0.5f + 0.02f * c;
  }
  const auto coco = [](std::string_view n) { return *joint_index(JointSet::Coco17, n); };
  const KeypointSet<2> k = coco17_to_paper15(uv, conf);
  const int ls = coco("left_shoulder"), rs = coco("right_shoulder"), lh = coco("left_hip"), rh = coco("right_hip");
  EXPECT_LT((k.p[index(Joint::Neck)] - 0.5 * (uv[ls] + uv[rs])).norm(), 1e-12);
  EXPECT_FLOAT_EQ(k.confidence[index(Joint::Neck)], std::min(conf[ls], conf[rs]));
  // A third of the way from the hip centre to the shoulder centre (chest_2d).
  const Eigen::Vector2d hip_centre = 0.5 * (uv[lh] + uv[rh]), shoulder_centre = 0.5 * (uv[ls] + uv[rs]);
  EXPECT_LT((k.p[index(Joint::Chest)] - (hip_centre + (shoulder_centre - hip_centre) / 3.0)).norm(), 1e-12);
  EXPECT_FLOAT_EQ(k.confidence[index(Joint::Chest)], std::min({conf[ls], conf[rs], conf[lh], conf[rh]}));
  EXPECT_LT((k.p[index(Joint::Head)] - uv[coco("nose")]).norm(), 1e-12);

  conf[rs] = 0;  // a missing shoulder: no neck, no chest
  const KeypointSet<2> missing = coco17_to_paper15(uv, conf);
  EXPECT_EQ(missing.confidence[index(Joint::Neck)], 0.0f);
  EXPECT_EQ(missing.confidence[index(Joint::Chest)], 0.0f);
  EXPECT_EQ(missing.confidence[index(Joint::RShoulder)], 0.0f);
}

TEST(ChestRule, FirstRuleWithNeckAndHipsAndItsPointIn3D) {
  JointArray<Eigen::Vector3d> p{};
  JointArray<bool> valid{};
  p[index(Joint::RHip)] = {0.1, 0.0, 2.0};
  p[index(Joint::LHip)] = {-0.1, 0.0, 2.2};
  p[index(Joint::Neck)] = {0.0, -0.5, 2.4};
  valid[index(Joint::RHip)] = valid[index(Joint::LHip)] = valid[index(Joint::Neck)] = true;
  const auto chest = chest_rule(p, valid);
  ASSERT_TRUE(chest);
  const Eigen::Vector3d q(0.0, 0.0, 2.1);
  const Eigen::Vector3d dir = (p[index(Joint::Neck)] - q).normalized();
  EXPECT_NEAR(chest->x(), q.x() + dir.x() / 6, 1e-12);
  EXPECT_NEAR(chest->y(), q.y() + dir.y() / 6, 1e-12);
  EXPECT_NEAR(chest->z(), 0.5 * (2.1 + 2.4), 1e-12);  // z is the mean of q.z and neck.z
  // chest_along_spine: the same point in 3D, no coordinate replaced.
  const auto spine = chest_along_spine(p, valid);
  ASSERT_TRUE(spine);
  EXPECT_LT((*spine - (q + dir / 6.0)).norm(), 1e-12);
}

TEST(ChestRule, SecondRuleWithoutNeckAndNoneWithoutHips) {
  JointArray<Eigen::Vector3d> p{};
  JointArray<bool> valid{};
  for (Joint j : {Joint::RHip, Joint::LHip, Joint::RShoulder, Joint::LShoulder}) valid[index(j)] = true;
  p[index(Joint::RHip)] = {0.1, 0.0, 2.0};
  p[index(Joint::LHip)] = {-0.1, 0.0, 2.0};
  p[index(Joint::RShoulder)] = {0.2, -0.5, 2.0};
  p[index(Joint::LShoulder)] = {-0.2, -0.5, 2.0};
  const auto chest = chest_rule(p, valid);
  ASSERT_TRUE(chest);
  EXPECT_LT((*chest - Eigen::Vector3d(0.0, -0.1, 2.0)).norm(), 1e-12);  // 0.4 (sum hips) + 0.1 (sum shoulders)
  valid[index(Joint::LHip)] = false;
  EXPECT_FALSE(chest_rule(p, valid));
  EXPECT_FALSE(chest_2d({}, valid));
}

TEST(ChestAlongSpine, MovesWithTheBodyUnderEveryRigidTransform) {
  // A property the original's rule lacks (its z is a camera-frame coordinate): the chest of a
  // moved body is the moved chest, for random rotations and translations.
  JointArray<Eigen::Vector3d> p{};
  JointArray<bool> valid{};
  p[index(Joint::RHip)] = {0.1, 0.0, 2.0};
  p[index(Joint::LHip)] = {-0.1, 0.05, 2.2};
  p[index(Joint::Neck)] = {0.02, -0.5, 2.4};
  p[index(Joint::RShoulder)] = {0.2, -0.45, 2.3};
  p[index(Joint::LShoulder)] = {-0.2, -0.47, 2.5};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (bool with_neck : {true, false}) {
    for (Joint j : {Joint::RHip, Joint::LHip, Joint::RShoulder, Joint::LShoulder}) valid[index(j)] = true;
    valid[index(Joint::Neck)] = with_neck;
    const Eigen::Vector3d base = *chest_along_spine(p, valid);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Matrix3d R =
          Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
      const Eigen::Vector3d t(u(rng), u(rng), 3.0 + u(rng));
      JointArray<Eigen::Vector3d> moved = p;
      for (auto& x : moved) x = R * x + t;
      const auto chest = chest_along_spine(moved, valid);
      ASSERT_TRUE(chest);
      EXPECT_LT((*chest - (R * base + t)).norm(), 1e-9) << "neck " << with_neck << ", trial " << trial;
    }
  }
  // Without the neck: a third of the way from the hip centre to the shoulder centre.
  const Eigen::Vector3d hips = 0.5 * (p[index(Joint::RHip)] + p[index(Joint::LHip)]);
  const Eigen::Vector3d shoulders = 0.5 * (p[index(Joint::RShoulder)] + p[index(Joint::LShoulder)]);
  EXPECT_LT((*chest_along_spine(p, valid) - (hips + (shoulders - hips) / 3.0)).norm(), 1e-12);
  valid[index(Joint::LHip)] = false;
  EXPECT_FALSE(chest_along_spine(p, valid));
}

TEST(Mirror, IsAnInvolutionThatSwapsSides) {
  for (int i = 0; i < kNumJoints; ++i) {
    const Joint j = static_cast<Joint>(i);
    EXPECT_EQ(mirror(mirror(j)), j);
    const std::string a(joint_name(j)), b(joint_name(mirror(j)));
    if (a.rfind("r_", 0) == 0) {
      EXPECT_EQ(b, "l_" + a.substr(2));
    } else if (a.rfind("l_", 0) == 0) {
      EXPECT_EQ(b, "r_" + a.substr(2));
    } else {
      EXPECT_EQ(a, b);
    }
  }
}

}  // namespace
}  // namespace mvskel::core
