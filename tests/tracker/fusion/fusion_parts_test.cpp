// The fusion node's parts on their own: the stamp-ordered buffer, the track pool's life cycle, the
// gated association, a track's update and its output. (fusion_test.cpp pins the node as a whole.)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/association.hpp"
#include "fusion/detection_buffer.hpp"
#include "fusion/track_output.hpp"
#include "fusion/track_pool.hpp"
#include "fusion/track_update.hpp"
#include "support/alloc_counter.hpp"

namespace mvskel::tracker::fusion {
namespace {

core::Detection detection(double stamp_s, int camera, std::uint64_t frame) {
  core::Detection d;
  d.stamp_s = stamp_s;
  d.camera_index = camera;
  d.frame_index = frame;
  return d;
}

std::vector<std::pair<int, std::uint64_t>> drained(DetectionBuffer& b, double until) {
  std::vector<std::pair<int, std::uint64_t>> out;
  b.drain(until, [&](const core::Detection& d) { out.emplace_back(d.camera_index, d.frame_index); });
  return out;
}

// A skeleton whose every joint is observed at `xy` (ground plane) + a fixed body offset.
WorldSkeleton skeleton_at(const Eigen::Vector2d& xy, double sigma_m = 0.02) {
  WorldSkeleton w;
  for (int i = 0; i < core::kNumJoints; ++i) {
    w.joints[i].valid = true;
    w.joints[i].p_world_m = {xy.x(), xy.y(), 0.1 * i};
    w.joints[i].R_world_m2 = Eigen::Matrix3d::Identity() * sigma_m * sigma_m;
  }
  w.confidence = 0.9f;
  w.valid_joints = core::kNumJoints;
  w.has_centroid = true;
  w.centroid_xy_m = xy;
  w.centroid_R_m2 = Eigen::Matrix2d::Identity() * 0.01;
  return w;
}

// A started track whose centroid and joints sit at `xy` at time t.
TrackState& started(TrackPool& pool, TrackUpdater& updater, const FusionSettings& s, const Eigen::Vector2d& xy,
                    double t, FusionStats& stats) {
  TrackState* tr = pool.start(t);
  EXPECT_NE(tr, nullptr);
  WorldSkeleton w = skeleton_at(xy);
  tr->centroid.initialise(t, xy, w.centroid_R_m2, s.association.centroid_velocity_variance_m2ps2);
  updater.update_joints(*tr, w, t, stats);
  return *tr;
}

// The paper's measurement model (3D positions, isotropic noise): what the tests below were
// written for; the bearing model, the default, has its own tests (bearing_test.cpp).
FusionSettings position_model() {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  s.joint_filter.noise.joint = MeasurementNoise::isotropic_paper_noise();
  return s;
}

TEST(DetectionBuffer, ReleasesInStampThenCameraThenFrameOrder) {
  DetectionBuffer b(0.2);
  for (const auto& d : {detection(1.0, 1, 7), detection(0.9, 2, 3), detection(1.0, 0, 9), detection(1.0, 0, 8)})
    EXPECT_TRUE(b.push(d));
  EXPECT_EQ(b.size(), 4u);
  const auto order = drained(b, 2.0);
  EXPECT_EQ(order, (std::vector<std::pair<int, std::uint64_t>>{{2, 3}, {0, 8}, {0, 9}, {1, 7}}));
  EXPECT_EQ(b.size(), 0u);
}

TEST(DetectionBuffer, RefusesWhatIsOlderThanTheWindowAndReleasesStrictlyBeforeTheWatermark) {
  DetectionBuffer b(0.15);
  EXPECT_TRUE(b.push(detection(1.0, 0, 1)));
  EXPECT_DOUBLE_EQ(b.watermark(), 1.0 - 0.15);
  EXPECT_TRUE(b.push(detection(0.9, 1, 1)));   // within the window
  EXPECT_FALSE(b.push(detection(0.8, 1, 2)));  // 0.2 s before the newest: late
  EXPECT_EQ(b.size(), 2u);
  EXPECT_TRUE(drained(b, 0.9).empty());  // one at exactly `until` stays
  EXPECT_EQ(drained(b, 0.95).size(), 1u);
}

TEST(DetectionBuffer, SteadyPushAndDrainAllocateNothingAfterWarmUp) {
  DetectionBuffer b(0.15);
  core::Detection d = detection(0.0, 0, 0);
  d.skeletons.resize(3);
  const auto run = [&](int from, int to) {
    for (int k = from; k < to; ++k) {
      d.stamp_s = k / 30.0;
      d.frame_index = static_cast<std::uint64_t>(k);
      b.push(d);
      b.drain(b.watermark(), [](const core::Detection&) {});
    }
  };
  run(0, 60);
  const std::size_t before = test::allocations();
  run(60, 600);
  EXPECT_EQ(test::allocations(), before);
}

TEST(TrackPool, IdsFollowCreationAndTimeoutsDependOnValidation) {
  FusionSettings s;
  s.life_cycle.max_tracks = 3;
  s.life_cycle.validate_after = 2;
  TrackPool pool(s);
  TrackState* a = pool.start(0.0);
  TrackState* b = pool.start(0.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->id, 1u);
  EXPECT_EQ(b->id, 2u);
  a->validated = true;
  std::vector<std::uint64_t> removed;
  pool.remove_timed_out(s.life_cycle.timeout_unvalidated_s + 0.1, removed);
  EXPECT_EQ(removed, std::vector<std::uint64_t>{2u});  // b never validated: the shorter timeout
  EXPECT_EQ(pool.alive().size(), 1u);
  EXPECT_TRUE(pool.alive_at(*a, 1.0));
  EXPECT_FALSE(pool.alive_at(*a, -0.5));  // not created yet
  EXPECT_FALSE(pool.alive_at(*a, s.life_cycle.timeout_validated_s + 0.1));
  TrackState* c = pool.start(5.0);  // the freed slot, with a new id
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 3u);
  EXPECT_FALSE(c->validated);
  EXPECT_EQ(c->detections, 0);
}

TEST(TrackPool, RefusesNewTracksWhenFull) {
  FusionSettings s;
  s.life_cycle.max_tracks = 2;
  TrackPool pool(s);
  EXPECT_NE(pool.start(0.0), nullptr);
  EXPECT_NE(pool.start(0.0), nullptr);
  EXPECT_EQ(pool.start(0.0), nullptr);
  EXPECT_EQ(pool.alive().size(), 2u);
}

TEST(Associator, ForbidsPairsOverTheGateEvenWhenTheyWouldBeCheapestInTotal) {
  FusionSettings s;
  const FusionGates g = FusionGates::of(s);
  TrackPool pool(s);
  TrackUpdater updater(s, g, 2);
  FusionStats stats;
  started(pool, updater, s, {0.0, 0.0}, 0.0, stats);
  started(pool, updater, s, {3.0, 0.0}, 0.0, stats);
  Associator assoc(s.association, g.association, s.life_cycle.max_tracks);
  // Skeleton 0 near track 2, skeleton 1 far from both, skeleton 2 without a centroid.
  std::vector<WorldSkeleton> w = {skeleton_at({3.05, 0.0}), skeleton_at({10.0, 10.0}), skeleton_at({0.0, 0.0})};
  w[2].has_centroid = false;
  assoc.associate(pool, w, 0.1);
  EXPECT_EQ(assoc.assigned(0), -1);
  EXPECT_EQ(assoc.assigned(1), 0);
  EXPECT_TRUE(std::isinf(assoc.cost(0, 1)));
  EXPECT_GT(assoc.mahalanobis_sq(0, 1), g.association);
  EXPECT_LT(assoc.cost(1, 0), assoc.mahalanobis_sq(1, 0) + 0.0);  // ln det S < 0 for a tight filter
  EXPECT_NEAR(assoc.predicted_xy(1).x(), 3.0, 1e-9);
}

TEST(Associator, CrossingPeopleGetTheOptimalAssignment) {
  FusionSettings s;
  const FusionGates g = FusionGates::of(s);
  TrackPool pool(s);
  TrackUpdater updater(s, g, 2);
  FusionStats stats;
  started(pool, updater, s, {0.0, 0.0}, 0.0, stats);
  started(pool, updater, s, {0.6, 0.0}, 0.0, stats);
  Associator assoc(s.association, g.association, s.life_cycle.max_tracks);
  // Listed in the other order: the assignment follows the positions, not the order.
  const std::vector<WorldSkeleton> w = {skeleton_at({0.62, 0.0}), skeleton_at({0.03, 0.0})};
  assoc.associate(pool, w, 0.05);
  EXPECT_EQ(assoc.assigned(0), 1);
  EXPECT_EQ(assoc.assigned(1), 0);
}

TEST(TrackUpdater, GatesAWildJointUntilItPersistsThenRestartsItsFilter) {
  FusionSettings s = position_model();
  s.joint_filter.outlier_reset_after = 3;
  const FusionGates g = FusionGates::of(s);
  TrackPool pool(s);
  TrackUpdater updater(s, g, 2);
  FusionStats stats;
  TrackState& tr = started(pool, updater, s, {0.0, 0.0}, 0.0, stats);
  const int wrist = core::index(core::Joint::RWrist);
  const Eigen::Vector3d before = tr.ukf[wrist].x().head<3>();
  for (int k = 1; k <= 3; ++k) {
    WorldSkeleton w = skeleton_at({0.0, 0.0});
    w.joints[wrist].p_world_m += Eigen::Vector3d(1.0, 0.0, 0.0);  // 1 m off
    updater.update(tr, w, k / 30.0, stats);
    if (k < 3) {
      EXPECT_EQ(stats.joints_gated_out, static_cast<std::uint64_t>(k));
      EXPECT_LT((tr.ukf[wrist].x().head<3>() - before).norm(), 1e-6) << "a refused observation moved the filter";
      EXPECT_EQ(tr.maf[0][wrist].count(), 1) << "the baseline saw a refused observation";
    }
  }
  EXPECT_EQ(stats.joints_reset_by_gate, 1u);
  EXPECT_NEAR((tr.ukf[wrist].x().head<3>() - (before + Eigen::Vector3d(1.0, 0.0, 0.0))).norm(), 0.0, 1e-9);
  EXPECT_EQ(tr.maf[0][wrist].count(), 1);  // the baselines restart with the filter
  EXPECT_EQ(tr.detections, 4);
  EXPECT_TRUE(tr.validated);  // validate_after = 3 detections
}

TEST(TrackOutput, LeavesOutJointsNotRunningOrTooUncertain) {
  FusionSettings s = position_model();
  const FusionGates g = FusionGates::of(s);
  TrackPool pool(s);
  TrackUpdater updater(s, g, 2);
  FusionStats stats;
  TrackState& tr = started(pool, updater, s, {1.0, 2.0}, 0.0, stats);
  core::TrackEstimate e;
  estimate_track(tr, 0.0, s, g, e);
  EXPECT_EQ(e.id, tr.id);
  for (const core::JointEstimate& j : e.joints) {
    EXPECT_TRUE(j.present);
    EXPECT_GT(j.confidence, 0.5);
  }
  EXPECT_NEAR(e.centroid_xy_m.x(), 1.0, 1e-12);
  ASSERT_EQ(e.baselines.size(), s.maf_windows.size());
  EXPECT_TRUE(e.baselines[0].joints[0].present);
  // Unseen for a while: the predicted sigma passes max_output_sigma_m before reset_after_s.
  estimate_track(tr, 0.9 * s.joint_filter.reset_after_s, s, g, e);
  for (const core::JointEstimate& j : e.joints) EXPECT_FALSE(j.present);
  EXPECT_FALSE(e.baselines[0].joints[0].present);
  // With the bound off, reset_after_s alone decides.
  FusionSettings loose = s;
  loose.joint_filter.max_output_sigma_m = 1e9;
  const FusionGates lg = FusionGates::of(loose);
  estimate_track(tr, 0.9 * s.joint_filter.reset_after_s, loose, lg, e);
  EXPECT_TRUE(e.joints[0].present);
  estimate_track(tr, 1.1 * s.joint_filter.reset_after_s, loose, lg, e);
  EXPECT_FALSE(e.joints[0].present);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
