// Joint positions of BVH clips equal those composed by hand from the file's own text: offsets and
// channels parsed here, Euler rotations applied in the file's channel order (BVH: v' = R1 R2 R3 v
// for "CHANNELS ... R1 R2 R3"), globals chained parent by parent.
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "humans/human_model.hpp"
#include "humans_fixtures.hpp"
#include "mvskel/sim/humans/motion.hpp"

namespace mvskel::sim::humans {
namespace {

struct HandJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset;
  std::vector<std::string> channels;
  int first_channel = 0;
};

struct HandBvh {
  std::vector<HandJoint> joints;
  double frame_time = 0;
  std::vector<std::vector<double>> frames;
};

HandBvh parse_bvh(const std::string& path, int max_frames) {
  std::ifstream in(path);
  HandBvh b;
  std::vector<int> stack;
  std::string tok;
  int channel_count = 0;
  bool end_site = false;
  while (in >> tok) {
    if (tok == "ROOT" || tok == "JOINT") {
      HandJoint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      b.joints.push_back(j);
    } else if (tok == "End") {
      in >> tok;  // Site
      end_site = true;
    } else if (tok == "{") {
      stack.push_back(end_site ? -2 : static_cast<int>(b.joints.size()) - 1);
    } else if (tok == "}") {
      if (stack.back() == -2) end_site = false;
      stack.pop_back();
    } else if (tok == "OFFSET") {
      Eigen::Vector3d o;
      in >> o.x() >> o.y() >> o.z();
      if (!end_site) b.joints.back().offset = o;
    } else if (tok == "CHANNELS") {
      int n;
      in >> n;
      b.joints.back().first_channel = channel_count;
      for (int i = 0; i < n; ++i) {
        in >> tok;
        b.joints.back().channels.push_back(tok);
      }
      channel_count += n;
    } else if (tok == "MOTION") {
      int frames;
      in >> tok >> frames >> tok >> tok >> b.frame_time;  // Frames: N Frame Time: dt
      for (int f = 0; f < std::min(frames, max_frames); ++f) {
        std::vector<double> v(channel_count);
        for (double& x : v) in >> x;
        b.frames.push_back(v);
      }
      break;
    }
  }
  return b;
}

std::map<std::string, Eigen::Vector3d> by_hand(const HandBvh& b, int frame) {
  std::vector<Eigen::Affine3d> global(b.joints.size());
  std::map<std::string, Eigen::Vector3d> out;
  for (std::size_t i = 0; i < b.joints.size(); ++i) {
    const HandJoint& j = b.joints[i];
    Eigen::Vector3d t = j.offset;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (std::size_t c = 0; c < j.channels.size(); ++c) {
      const double v = b.frames[frame][j.first_channel + c];
      const std::string& ch = j.channels[c];
      const double a = v * std::numbers::pi / 180.0;
      if (ch == "Xposition") t.x() = v;  // position channels replace the offset (root only here)
      if (ch == "Yposition") t.y() = v;
      if (ch == "Zposition") t.z() = v;
      if (ch == "Xrotation") R = R * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
      if (ch == "Yrotation") R = R * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
      if (ch == "Zrotation") R = R * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.translation() = t;
    local.linear() = R;
    global[i] = j.parent < 0 ? local : global[j.parent] * local;
    out[j.name] = global[i].translation();
  }
  return out;
}

void expect_clip_matches_hand(const std::string& file, const std::vector<int>& frames,
                              const std::vector<std::string>& bones) {
  const HandBvh hand = parse_bvh(file, frames.back() + 1);
  const MotionClip clip = load_motion_clip(file);
  std::vector<Eigen::Affine3d> local, global;
  for (int k : frames) {
    sample_local(clip, k * hand.frame_time, local);
    compose_global(clip.skeleton, local, global);
    const auto expected = by_hand(hand, k);
    for (const auto& name : bones) {
      const int b = clip.skeleton.find(name);
      ASSERT_GE(b, 0) << name;
      const Eigen::Vector3d got = global[b].translation();
      EXPECT_LT((got - expected.at(name)).norm(), 1e-3) << file << " frame " << k << " bone " << name
                                                        << " got " << got.transpose() << " hand "
                                                        << expected.at(name).transpose();
    }
  }
}

TEST(BvhByHand, CmuWalkJointsEqualHandComposedChannels) {
  expect_clip_matches_hand(testing::kBvhDir + "01_01.bvh", {0, 1, 240, 1234},
                           {"Hips", "LeftFoot", "RightLeg", "RightHand", "Head", "LeftForeArm"});
}

TEST(BvhByHand, BoxingClipWithZXYOrderEqualsHandComposedChannels) {
  expect_clip_matches_hand(testing::kBvhDir + "Boxing_Toes.bvh", {0, 57, 500},
                           {"Hips", "LeftWrist", "RightAnkle", "Head", "RightElbow"});
}

TEST(BvhByHand, ClipRatesComeFromTheFiles) {
  EXPECT_NEAR(load_motion_clip(testing::kBvhDir + "01_01.bvh").key_rate_hz, 120.0, 0.01);
  const MotionClip boxing = load_motion_clip(testing::kBvhDir + "Boxing_Toes.bvh");
  EXPECT_NEAR(boxing.key_rate_hz, 100.0, 0.01);
  EXPECT_NEAR(boxing.duration_s, 3068 * 0.01, 1e-6);
}

// pose_at applies only a similarity to the clip: bone lengths in the world are the clip's lengths
// times unit_scale * height_scale.
TEST(BvhByHand, WorldJointDistancesAreScaledClipDistances) {
  const Human h = make_human(testing::cmu_person());
  const HumanModel& m = *h.model;
  const double scale = m.unit_scale_m * m.height_scale;
  const HandBvh hand = parse_bvh(testing::kBvhDir + "01_01.bvh", 602);
  // cmu_bvh.yaml drops the file's reference frame 0, so scene time 600 frames shows file frame 601.
  const auto clip_p = by_hand(hand, 601);
  const core::PersonPose p = pose_at(h, 600 * hand.frame_time);
  const auto dist = [&](core::Joint a, core::Joint b) {
    return (p.p_world_m[core::index(a)] - p.p_world_m[core::index(b)]).norm();
  };
  EXPECT_NEAR(dist(core::Joint::RKnee, core::Joint::RAnkle),
              scale * (clip_p.at("RightLeg") - clip_p.at("RightFoot")).norm(), 1e-6);
  EXPECT_NEAR(dist(core::Joint::LElbow, core::Joint::LWrist),
              scale * (clip_p.at("LeftForeArm") - clip_p.at("LeftHand")).norm(), 1e-6);
  EXPECT_NEAR(dist(core::Joint::RHip, core::Joint::LShoulder),
              scale * (clip_p.at("RightUpLeg") - clip_p.at("LeftArm")).norm(), 1e-6);
}

}  // namespace
}  // namespace mvskel::sim::humans
