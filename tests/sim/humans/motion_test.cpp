// Sampling by time: slerp continuity, looping and clamping, placement, paths, determinism.
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>

#include "humans/human_model.hpp"
#include "humans_fixtures.hpp"
#include "mvskel/sim/humans/motion.hpp"

namespace mvskel::sim::humans {
namespace {

using testing::cmu_person;

double max_joint_gap(const core::PersonPose& a, const core::PersonPose& b) {
  double d = 0;
  for (int j = 0; j < core::kNumJoints; ++j) d = std::max(d, (a.p_world_m[j] - b.p_world_m[j]).norm());
  return d;
}

TEST(Slerp, EndpointsMidpointAndShortestArc) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1.4, Eigen::Vector3d::UnitX()));
  EXPECT_LT(slerp_shortest(a, b, 0.0).angularDistance(a), 1e-12);
  EXPECT_LT(slerp_shortest(a, b, 1.0).angularDistance(b), 1e-12);
  EXPECT_NEAR(slerp_shortest(a, b, 0.5).angularDistance(a), 0.6, 1e-9);
  const Eigen::Quaterniond minus_b(-b.w(), -b.x(), -b.y(), -b.z());  // same rotation as b
  EXPECT_NEAR(slerp_shortest(a, minus_b, 0.5).angularDistance(a), 0.6, 1e-9);
}

// Between keys the sampled rotation moves at constant angular speed and never jumps: for every
// bone, the rotation change over a small step is at most the keys' change scaled to that step.
TEST(Slerp, SampledRotationsAreContinuousAcrossKeys) {
  const MotionClip clip = load_motion_clip(testing::kBvhDir + "Boxing_Toes.bvh");
  std::vector<Eigen::Affine3d> prev, cur;
  const double key_dt = 1.0 / clip.key_rate_hz, step = key_dt / 7.0;
  sample_local(clip, 10.0, prev);
  for (int i = 1; i <= 70; ++i) {
    sample_local(clip, 10.0 + i * step, cur);
    for (const BoneTrack& tr : clip.tracks) {
      const Eigen::Quaterniond qa(prev[tr.bone].linear()), qb(cur[tr.bone].linear());
      const int k = static_cast<int>((10.0 + i * step) / key_dt);
      // A step may straddle key k: bound it by the faster of the two intervals it touches.
      const double key_step = std::max(tr.rotation[k].angularDistance(tr.rotation[k + 1]),
                                       tr.rotation[k - 1].angularDistance(tr.rotation[k]));
      EXPECT_LE(qa.angularDistance(qb), key_step / 7.0 * 1.5 + 1e-9) << "bone " << tr.bone << " step " << i;
    }
    prev = cur;
  }
}

TEST(ClipTime, LoopsAndClamps) {
  MotionSpec s;
  s.time_offset_s = 1.0;
  s.speed = 2.0;
  EXPECT_DOUBLE_EQ(clip_time_s(s, 10.0, 2.0), 5.0);
  EXPECT_DOUBLE_EQ(clip_time_s(s, 10.0, 6.0), 3.0);  // 13 wraps to 3
  s.time_offset_s = -3.0;
  s.speed = 1.0;
  EXPECT_DOUBLE_EQ(clip_time_s(s, 10.0, 0.0), 7.0);
  s.loop = false;
  EXPECT_DOUBLE_EQ(clip_time_s(s, 10.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(clip_time_s(s, 10.0, 100.0), 10.0);
}

// The cgspeed CMU clips begin with one reference T-pose frame (all rotations zero); the rig map's
// reference_frames drops it, so clip time t shows the file's frame at t + 1 / key rate.
TEST(ReferenceFrames, DroppedFramesShiftTheClipByWholeFrames) {
  const MotionClip raw = load_motion_clip(testing::kBvhDir + "01_01.bvh");
  MotionClip cut = raw;
  drop_leading_frames(cut, 1);
  const double frame_s = 1.0 / raw.key_rate_hz;
  EXPECT_NEAR(cut.duration_s, raw.duration_s - frame_s, 1e-9);
  std::vector<Eigen::Affine3d> a, b;
  for (const double t : {0.0, 0.004, 1.7, cut.duration_s}) {
    sample_local(cut, t, a);
    sample_local(raw, t + frame_s, b);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].isApprox(b[i], 1e-9)) << "bone " << i << " at " << t;
  }
  MotionClip all = raw;
  try {
    drop_leading_frames(all, 100000, {"scene.yaml", 4, 3});
    ADD_FAILURE() << "dropping every frame must be an error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.yaml:4:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("01_01.bvh"), std::string::npos) << e.what();
  }
}

TEST(ReferenceFrames, CmuPeopleStartInMotionNotInTheTPose) {
  // Frame 0 of 01_01 holds the arms out level and faces another way; with it dropped, scene time 0
  // is one frame (8.3 ms) from the next sample, so no joint may jump there (it jumped 0.8 m).
  const Human h = make_human(cmu_person());
  EXPECT_LT(max_joint_gap(pose_at(h, 0.0), pose_at(h, 1.0 / 120.0)), 0.02);
  const core::PersonPose p = pose_at(h, 0.0);
  EXPECT_LT(p.p_world_m[core::index(core::Joint::RWrist)].z(),
            p.p_world_m[core::index(core::Joint::RShoulder)].z() - 0.3)
      << "the right wrist hangs below the shoulder at the start of 01_01, not level with it";
}

TEST(PoseAt, LoopingRepeatsAndClampingHolds) {
  PersonSpec spec = cmu_person();
  spec.placement.keep_root_translation = false;
  const Human looped = make_human(spec);
  const double d = describe(looped).clip_duration_s;
  EXPECT_LT(max_joint_gap(pose_at(looped, 1.3), pose_at(looped, 1.3 + d)), 1e-6);
  spec.motion.loop = false;
  const Human clamped = make_human(spec);
  EXPECT_EQ(max_joint_gap(pose_at(clamped, d + 1.0), pose_at(clamped, d + 50.0)), 0.0);
  EXPECT_GT(max_joint_gap(pose_at(clamped, 1.3), pose_at(clamped, 3.3)), 0.05);
}

TEST(PoseAt, SamplingIsByTimeNotFrames) {
  // Speed 2 at scene time t shows clip time 2t.
  PersonSpec spec = cmu_person();
  spec.placement.keep_root_translation = false;
  const Human normal = make_human(spec);
  spec.motion.speed = 2.0;
  const Human fast = make_human(spec);
  EXPECT_LT(max_joint_gap(pose_at(fast, 2.5), pose_at(normal, 5.0)), 1e-9);
}

TEST(Placement, HeadingRotatesAboutTheStartPointAndXyTranslates) {
  PersonSpec spec = cmu_person();
  spec.placement.xy_m = {1.0, -2.0};
  const Human h0 = make_human(spec);
  spec.placement.heading_deg = 90.0;
  const Human h90 = make_human(spec);
  const Eigen::Vector3d c(1.0, -2.0, 0.0);
  for (double t : {0.0, 2.0, 7.5}) {
    const core::PersonPose a = pose_at(h0, t), b = pose_at(h90, t);
    for (int j = 0; j < core::kNumJoints; ++j) {
      const Eigen::Vector3d want = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) * (a.p_world_m[j] - c) + c;
      EXPECT_LT((b.p_world_m[j] - want).norm(), 1e-9);
    }
  }
  // At scene time 0 the root stands on xy_m.
  const HumanModel& m = *h0.model;
  BonePose bp;
  pose_bones(m, 0.0, bp);
  EXPECT_LT((carried_point(bp, m.root_bone, Eigen::Vector3d::Zero()).head<2>() - spec.placement.xy_m).norm(), 1e-9);
}

TEST(Placement, WithoutRootTranslationTheRootStaysOnXy) {
  PersonSpec spec = cmu_person();
  spec.placement.xy_m = {0.5, 0.5};
  spec.placement.keep_root_translation = false;
  const Human h = make_human(spec);
  BonePose bp;
  for (double t : {0.0, 3.0, 11.0}) {
    pose_bones(*h.model, t, bp);
    EXPECT_LT((carried_point(bp, h.model->root_bone, Eigen::Vector3d::Zero()).head<2>() - spec.placement.xy_m).norm(), 1e-9);
  }
}

TEST(Placement, PathIsFollowedByTimeFacingAlongIt) {
  PersonSpec spec = cmu_person();
  spec.placement.path = {{0.0, {0.0, 0.0}}, {4.0, {2.0, 0.0}}, {8.0, {2.0, 2.0}}};
  const Human h = make_human(spec);
  BonePose bp;
  for (const auto& [t, xy] : std::vector<std::pair<double, Eigen::Vector2d>>{{0.0, {0, 0}}, {2.0, {1, 0}}, {6.0, {2, 1}}, {9.0, {2, 2}}}) {
    pose_bones(*h.model, t, bp);
    EXPECT_LT((carried_point(bp, h.model->root_bone, Eigen::Vector3d::Zero()).head<2>() - xy).norm(), 1e-9) << t;
  }
  EXPECT_NEAR(path_heading_rad(spec.placement.path, 2.0), 0.0, 1e-12);
  EXPECT_NEAR(path_heading_rad(spec.placement.path, 6.0), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(path_heading_rad(spec.placement.path, 4.0), std::numbers::pi / 4, 1e-9);  // turning
  EXPECT_NEAR(path_heading_rad(spec.placement.path, 20.0), std::numbers::pi / 2, 1e-12);  // stopped
}

TEST(PoseAt, IsDeterministic) {
  const Human a = make_human(cmu_person()), b = make_human(cmu_person());
  TriangleMesh ma, mb;
  for (double t : {0.0, 4.2}) {
    EXPECT_EQ(max_joint_gap(pose_at(a, t), pose_at(b, t)), 0.0);
    pose_mesh(a, t, ma);
    pose_mesh(b, t, mb);
    ASSERT_EQ(ma.positions_m.size(), mb.positions_m.size());
    EXPECT_EQ(0, std::memcmp(ma.positions_m.data(), mb.positions_m.data(), ma.positions_m.size() * sizeof(Eigen::Vector3f)));
  }
}

TEST(PoseAt, StandsOnTheFloorAtTheRightHeight) {
  for (const PersonSpec& spec : {cmu_person(), testing::boxing_person()}) {
    const Human h = make_human(spec);
    double lowest = 1e9;
    const double d = describe(h).clip_duration_s;
    TriangleMesh mesh;
    for (double t = 0; t < d; t += 1.0 / 30.0) {  // the rate make_human scans the clip at
      pose_mesh(h, t, mesh);
      for (const auto& p : mesh.positions_m) lowest = std::min<double>(lowest, p.z());
    }
    EXPECT_NEAR(lowest, 0.0, 0.03) << spec.motion.clip;
    // Head (nose) about 0.93 of the height above the floor at some instant of standing.
    const core::PersonPose p = pose_at(h, 0.0);
    EXPECT_NEAR(p.p_world_m[core::index(core::Joint::Head)].z() / spec.body.height_m, 0.92, 0.06) << spec.motion.clip;
  }
}

// CHEST follows the original's rule: 1/6 m above the hip centre along the spine, in every shipped
// rig and posture (cmu_bvh.yaml once took Spine's origin, which put it 0.30 m up).
TEST(PoseAt, ChestIsASixthOfAMetreAboveTheHipCentre) {
  for (const PersonSpec& spec : {cmu_person(), cmu_person("01_03.bvh"), testing::boxing_person()}) {
    const Human h = make_human(spec);
    for (const double t : {0.0, 1.0, 2.5, 6.0}) {
      const core::PersonPose p = pose_at(h, t);
      const Eigen::Vector3d hip_centre =
          0.5 * (p.p_world_m[core::index(core::Joint::RHip)] + p.p_world_m[core::index(core::Joint::LHip)]);
      EXPECT_NEAR((p.p_world_m[core::index(core::Joint::Chest)] - hip_centre).norm(), 1.0 / 6.0, 0.025)
          << spec.motion.clip << " at " << t;
    }
  }
}

TEST(Coco17, FacePointsSitOnTheHead) {
  const Human h = make_human(cmu_person());
  const auto c = coco17_at(h, 2.0);
  const core::PersonPose p = pose_at(h, 2.0);
  EXPECT_LT((c[0] - p.p_world_m[core::index(core::Joint::Head)]).norm(), 1e-9);  // nose == HEAD in this map
  EXPECT_NEAR((c[1] - c[2]).norm(), 0.064 * h.model->height_scale, 1e-6);  // eye distance
  EXPECT_NEAR((c[3] - c[4]).norm(), 0.150 * h.model->height_scale, 1e-6);
  EXPECT_LT((c[5] - p.p_world_m[core::index(core::Joint::LShoulder)]).norm(), 1e-12);
  EXPECT_LT((c[16] - p.p_world_m[core::index(core::Joint::RAnkle)]).norm(), 1e-12);
}

}  // namespace
}  // namespace mvskel::sim::humans
