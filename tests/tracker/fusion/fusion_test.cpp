// Behaviour of the fusion node on synthetic detections (synthetic.hpp): identities through a
// crossing, life cycle, asynchrony, output hygiene, bounded memory, the MAF baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "support/alloc_counter.hpp"
#include "mvskel/core/io/jsonl.hpp"
#include "mvskel/tracker/fusion/fusion.hpp"
#include "support/synthetic.hpp"

namespace mvskel::tracker::fusion {
namespace {

using test::synthetic::Walker;

// Every applied update as its JSON line (the tracks just after it): a complete, byte-comparable
// record of what the node produced.
void record_lines(Fusion& fusion, std::vector<std::string>& lines) {
  fusion.set_hooks({nullptr, [&fusion, &lines](const FusionUpdate& u) {
                      core::io::TrackFrame f{u.detection->stamp_s, u.detection->camera_index, u.detection->frame_index,
                                   fusion.tracks_at(u.detection->stamp_s)};
                      lines.push_back(core::io::format_track_line(f));
                    }});
}

std::vector<std::string> run_recording(Fusion& fusion, const std::vector<core::Detection>& detections) {
  std::vector<std::string> lines;
  record_lines(fusion, lines);
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  return lines;
}

// The paper's measurement and process model (3D positions, isotropic noise, its acceleration
// density): what the tests below were written for, on walkers that move at constant velocity;
// the bearing model, the default, has its own tests (bearing_test.cpp).
FusionSettings position_model() {
  FusionSettings s;
  s.joint_filter.noise.kind = MeasurementKind::Position;
  s.joint_filter.noise.joint = MeasurementNoise::isotropic_paper_noise();
  s.joint_filter.accel_psd_m2ps3 = kPaperAccelPsd_m2ps3;
  return s;
}

TEST(Fusion, TwoPeopleCrossingSeenByTwoCamerasKeepTheirIds) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker a, b;
  a.start_xy_m = {-2.0, 0.0};
  a.velocity_mps = {1.0, 0.0};
  b.start_xy_m = {0.5, -2.0};
  b.velocity_mps = {0.0, 1.0};  // paths cross at right angles; closest approach ~0.35 m at t ~2.25 s
  test::synthetic::Options o;
  o.duration_s = 4.5;
  o.seed = 3;
  const auto detections = test::synthetic::generate(rig, {a, b}, o);
  Fusion fusion(rig, position_model());
  std::map<int, std::set<std::uint64_t>> ids_of_person;  // skeleton index = person index here
  fusion.set_hooks({nullptr, [&](const FusionUpdate& u) {
                      for (const Association& as : u.associations) ids_of_person[as.skeleton_index].insert(as.track_id);
                      for (std::uint64_t id : u.created_track_ids) (void)id;
                    }});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  ASSERT_EQ(ids_of_person.size(), 2u);
  EXPECT_EQ(ids_of_person[0].size(), 1u) << "person A changed id";
  EXPECT_EQ(ids_of_person[1].size(), 1u) << "person B changed id";
  EXPECT_NE(*ids_of_person[0].begin(), *ids_of_person[1].begin());
  EXPECT_EQ(fusion.stats().tracks_created, 2u);
  // The joint estimates follow the truth (noise 2 cm per observation, 60 observations a second).
  const double t = 4.52;  // just after the last frame: tracks_at predicts forward, never back
  for (const core::TrackEstimate& e : fusion.tracks_at(t)) {
    const Walker& w = e.id == *ids_of_person[0].begin() ? a : b;
    EXPECT_TRUE(e.validated);
    for (int i = 0; i < core::kNumJoints; ++i) {
      ASSERT_TRUE(e.joints[i].present);
      EXPECT_LT((e.joints[i].p_world_m - w.joint_world(static_cast<core::Joint>(i), t)).norm(), 0.05);
    }
  }
}

TEST(Fusion, APersonBackAfterTheTimeoutGetsANewIdButNotAfterAShortGap) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker p;
  p.start_xy_m = {0.5, 0.5};
  p.visible = [](double t) { return t < 3.0 || (t >= 4.0 && t < 6.0) || t >= 15.0; };  // gaps 1 s, 9 s
  test::synthetic::Options o;
  o.duration_s = 17.0;
  const auto detections = test::synthetic::generate(rig, {p}, o);
  FusionSettings s;
  ASSERT_EQ(s.life_cycle.timeout_validated_s, 8.0);
  Fusion fusion(rig, s);
  std::vector<std::pair<double, std::uint64_t>> seen;
  fusion.set_hooks({nullptr, [&](const FusionUpdate& u) {
                      for (const Association& as : u.associations) seen.emplace_back(u.detection->stamp_s, as.track_id);
                      for (std::uint64_t id : u.created_track_ids) seen.emplace_back(u.detection->stamp_s, id);
                    }});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  std::set<std::uint64_t> before_gap, after_short_gap, after_long_gap;
  for (auto [t, id] : seen) (t < 3.0 ? before_gap : t < 6.0 ? after_short_gap : after_long_gap).insert(id);
  ASSERT_EQ(before_gap.size(), 1u);
  EXPECT_EQ(after_short_gap, before_gap) << "a 1 s gap must keep the id";
  ASSERT_EQ(after_long_gap.size(), 1u);
  EXPECT_NE(*after_long_gap.begin(), *before_gap.begin()) << "a 9 s gap (> 8 s timeout) must give a new id";
  EXPECT_EQ(fusion.stats().tracks_removed, 1u);
  EXPECT_EQ(fusion.tracks_at(10.0).size(), 0u) << "a track past its timeout is not output";
}

TEST(Fusion, DetectionsOutOfOrderWithinTheWindowGiveExactlyTheInOrderResult) {
  const core::CameraRig rig = test::synthetic::ring_rig(3);
  Walker a, b;
  a.start_xy_m = {-1.5, -0.5};
  a.velocity_mps = {0.8, 0.2};
  b.start_xy_m = {1.0, 1.0};
  b.velocity_mps = {-0.3, -0.6};
  test::synthetic::Options o;
  o.duration_s = 2.0;
  o.false_positives_per_frame = 0.2;
  const auto in_order = test::synthetic::generate(rig, {a, b}, o);
  // Arrival = capture + a random transport delay under the window, then sorted by arrival.
  FusionSettings s;
  s.late_window_s = 0.15;
  core::Rng rng(9);
  std::vector<std::pair<double, std::size_t>> arrival;
  for (std::size_t i = 0; i < in_order.size(); ++i) arrival.emplace_back(in_order[i].stamp_s + rng.uniform(0.0, 0.14), i);
  std::sort(arrival.begin(), arrival.end());
  std::vector<core::Detection> shuffled;
  std::size_t displaced = 0;
  for (std::size_t k = 0; k < arrival.size(); ++k) {
    shuffled.push_back(in_order[arrival[k].second]);
    displaced += arrival[k].second != k;
  }
  ASSERT_GT(displaced, in_order.size() / 2) << "the test must actually reorder";
  Fusion f1(rig, s), f2(rig, s);
  const auto lines1 = run_recording(f1, in_order);
  const auto lines2 = run_recording(f2, shuffled);
  EXPECT_EQ(f2.stats().detections_dropped_late, 0u);
  ASSERT_EQ(lines1.size(), in_order.size());
  EXPECT_EQ(lines1, lines2);
  EXPECT_EQ(f1.stats().tracks_created, f2.stats().tracks_created);
}

TEST(Fusion, QueriesAtAnyTimeDoNotChangeTheState) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker p;
  p.velocity_mps = {0.5, 0.5};
  test::synthetic::Options o;
  o.duration_s = 2.0;
  const auto detections = test::synthetic::generate(rig, {p}, o);
  Fusion quiet(rig, FusionSettings{}), queried(rig, FusionSettings{});
  const auto want = run_recording(quiet, detections);
  std::vector<std::string> got;
  core::Rng rng(4);
  queried.set_hooks({[&](double next) { (void)queried.tracks_at(next + rng.uniform(-1.0, 3.0)); },
                     [&](const FusionUpdate& u) {
                       (void)queried.tracks_at(u.detection->stamp_s + rng.uniform(0.0, 2.0));
                       got.push_back(core::io::format_track_line({u.detection->stamp_s, u.detection->camera_index,
                                                        u.detection->frame_index, queried.tracks_at(u.detection->stamp_s)}));
                     }});
  for (const core::Detection& d : detections) queried.push(d);
  queried.flush();
  EXPECT_EQ(got, want);
}

// The late window's tests: one person walking at velocity_mps before two cameras for duration_s,
// and what the fusion makes of it in arrival order with a window of 0.1 s.
struct LateWindowCase {
  core::CameraRig rig = test::synthetic::ring_rig(2);
  std::vector<core::Detection> detections;
  FusionSettings settings;
  std::vector<std::string> want;
};
LateWindowCase late_window_case(const Eigen::Vector2d& velocity_mps, double duration_s) {
  LateWindowCase c;
  Walker p;
  p.velocity_mps = velocity_mps;
  test::synthetic::Options o;
  o.duration_s = duration_s;
  c.detections = test::synthetic::generate(c.rig, {p}, o);
  c.settings.late_window_s = 0.1;
  Fusion reference(c.rig, c.settings);
  c.want = run_recording(reference, c.detections);
  return c;
}

TEST(Fusion, TooLateDetectionsAreDroppedAndCountedWithoutEffect) {
  const LateWindowCase c = late_window_case({0.3, 0.0}, 3.0);
  const auto& detections = c.detections;
  const auto& want = c.want;
  Fusion late(c.rig, c.settings);
  std::vector<std::string> got;
  record_lines(late, got);
  int dropped = 0;
  for (const core::Detection& d : detections) {
    late.push(d);
    if (d.stamp_s > 2.0 && dropped < 5) {  // replay an old frame, shifted so it is not a duplicate
      core::Detection old = detections[static_cast<std::size_t>(10 + dropped)];
      old.skeletons[0].joints[0].p_camera_m.x() += 1.0;
      EXPECT_FALSE(late.push(old));
      ++dropped;
    }
  }
  late.flush();
  EXPECT_EQ(late.stats().detections_dropped_late, 5u);
  EXPECT_EQ(late.stats().detections_received, detections.size() + 5);
  EXPECT_EQ(got, want);
}

// A live node tells the fusion the time (advance_to): each detection is applied once the clock
// is more than the window past it, whether or not a newer detection has come, in the same order
// as the data-driven release, and one arriving after its slot was released is refused.
TEST(Fusion, AdvanceToReleasesExactlyWhatTheClockMadeFinalInTheSameOrder) {
  const LateWindowCase c = late_window_case({0.3, 0.2}, 2.0);
  const auto& detections = c.detections;
  const auto& want = c.want;
  const FusionSettings& s = c.settings;
  Fusion clocked(c.rig, s);
  std::vector<std::string> got;
  record_lines(clocked, got);
  // The clock runs 40 ms ahead of the newest capture (its transport), so it, not the data, is
  // what releases: after each advance exactly the detections older than now - window are applied.
  const double transport_s = 0.04;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    ASSERT_TRUE(clocked.push(detections[i]));
    const double now_s = detections[i].stamp_s + transport_s;
    clocked.advance_to(now_s);
    std::size_t due = 0;
    for (std::size_t k = 0; k <= i; ++k) due += detections[k].stamp_s < now_s - s.late_window_s;
    ASSERT_EQ(clocked.stats().detections_applied, due) << "at detection " << i;
    ASSERT_EQ(clocked.buffered(), i + 1 - due);
    ASSERT_EQ(clocked.next_release_s(), detections[due].stamp_s + s.late_window_s);
  }
  // A clock that stops with nothing newer coming still releases what it has passed.
  const double end_s = detections.back().stamp_s + s.late_window_s + 1e-6;
  clocked.advance_to(end_s);
  EXPECT_EQ(clocked.buffered(), 0u);
  EXPECT_EQ(clocked.next_release_s(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(got, want) << "the clock changes when detections are applied, never which or in what order";

  // A detection the data rule would still take (within the window of the newest stamp) but whose
  // slot the clock has released is refused, counted, and changes nothing.
  core::Detection late = detections.back();
  late.frame_index += 1000;
  late.stamp_s = end_s - s.late_window_s - 0.005;
  ASSERT_GT(late.stamp_s, detections.back().stamp_s - s.late_window_s);
  EXPECT_FALSE(clocked.push(late));
  EXPECT_EQ(clocked.stats().detections_dropped_late, 1u);
  EXPECT_EQ(clocked.stats().detections_received, detections.size() + 1);
  // A clock that goes back changes nothing; one at the window's edge is still accepted.
  clocked.advance_to(0.0);
  late.stamp_s = end_s - s.late_window_s;
  EXPECT_TRUE(clocked.push(late));
  EXPECT_EQ(clocked.buffered(), 1u);
  clocked.flush();
  EXPECT_EQ(got.size(), want.size() + 1);
  EXPECT_THROW(clocked.advance_to(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Fusion, NoJointIsOutputBeforeItsFilterWasInitialised) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker p;
  p.velocity_mps = {0.2, 0.1};
  p.joint_valid = [](core::Joint j, double t) {
    if (j == core::Joint::LWrist) return false;     // never seen
    if (j == core::Joint::RWrist) return t >= 1.0;  // seen from 1 s on
    return true;
  };
  test::synthetic::Options o;
  o.duration_s = 2.0;
  const auto detections = test::synthetic::generate(rig, {p}, o);
  Fusion fusion(rig, position_model());
  int checked = 0;
  fusion.set_hooks({nullptr, [&](const FusionUpdate& u) {
                      const double t = u.detection->stamp_s;
                      for (double q : {t, t + 0.05, t + 0.5}) {  // queries ahead of the data too
                        for (const core::TrackEstimate& e : fusion.tracks_at(q)) {
                          EXPECT_FALSE(e.joints[core::index(core::Joint::LWrist)].present);
                          // Half a second ahead the wrist may be too uncertain to output
                          // (max_output_sigma_m); before 1 s it is never output.
                          if (q < t + 0.1) {
                            EXPECT_EQ(e.joints[core::index(core::Joint::RWrist)].present, t >= 1.0) << "t " << t;
                          }
                          if (t < 1.0) {
                            EXPECT_FALSE(e.joints[core::index(core::Joint::RWrist)].present) << "t " << t;
                          }
                          for (const core::JointEstimate& j : e.joints) {
                            if (!j.present) continue;
                            EXPECT_TRUE(j.p_world_m.allFinite() && j.v_world_mps.allFinite() && j.cov_p_m2.allFinite());
                            EXPECT_GT(j.confidence, 0.0);
                            EXPECT_LE(j.confidence, 1.0);
                          }
                          for (const core::BaselineEstimate& b : e.baselines)
                            EXPECT_FALSE(b.joints[core::index(core::Joint::LWrist)].present);
                          const std::string line = core::io::format_track_line({q, 0, 0, {e}});
                          EXPECT_EQ(line.find("l_wrist"), std::string::npos);
                          EXPECT_EQ(line.find("null"), std::string::npos);  // NaN would be written as null
                          ++checked;
                        }
                      }
                    }});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  // Half a second ahead, no joint may be known to max_output_sigma_m: then there is no track to
  // check (fusion.hpp tracks_at), so about two of the three queries per detection count.
  EXPECT_GT(checked, 200);
}

TEST(Fusion, ConfidenceFallsWhileAJointIsUnseen) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  Walker p;
  test::synthetic::Options o;
  o.duration_s = 1.0;
  // The output bound off: this is about the confidence of a joint still output 0.4 s unseen
  // (with the bound, none is, and the track is left out).
  FusionSettings s = position_model();
  s.joint_filter.max_output_sigma_m = 1e9;
  Fusion fusion(rig, s);
  for (const core::Detection& d : test::synthetic::generate(rig, {p}, o)) fusion.push(d);
  fusion.flush();
  const auto now = fusion.tracks_at(1.0), later = fusion.tracks_at(1.4);
  ASSERT_EQ(now.size(), 1u);
  ASSERT_EQ(later.size(), 1u);
  const double c_now = now[0].joints[0].confidence, c_later = later[0].joints[0].confidence;
  EXPECT_GT(c_now, 0.5);
  EXPECT_LT(c_later, c_now * 0.6);
  EXPECT_FALSE(fusion.tracks_at(2.5)[0].joints[0].present) << "unseen past reset_after_s: not output";
}

// joint_filter.max_output_sigma_m: an unseen joint is output while its predicted position is
// known to that per-axis sigma, then no more; with no bound, until reset_after_s.
TEST(Fusion, UnseenJointsStopBeingOutputOnceTheirPositionIsTooUncertain) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  Walker p;
  p.velocity_mps = {0.5, 0.0};
  test::synthetic::Options o;
  o.duration_s = 1.0;
  const auto detections = test::synthetic::generate(rig, {p}, o);
  for (const double bound_m : {0.15, std::numeric_limits<double>::infinity()}) {
    FusionSettings s = position_model();
    s.joint_filter.max_output_sigma_m = bound_m;
    Fusion fusion(rig, s);
    for (const core::Detection& d : detections) fusion.push(d);
    fusion.flush();
    double last_output_s = -1.0;
    for (double q = 1.0; q < 2.2; q += 0.01) {
      const auto tracks = fusion.tracks_at(q);
      // A track with no joint to output is left out (fusion.hpp tracks_at).
      if (tracks.empty()) continue;
      const core::JointEstimate& j = tracks[0].joints[core::index(core::Joint::Chest)];
      if (!j.present) continue;
      EXPECT_LE(std::sqrt(j.cov_p_m2.trace() / 3.0), bound_m + 1e-12) << "at " << q;
      EXPECT_LT(last_output_s, q);
      EXPECT_NEAR(last_output_s < 0 ? q : last_output_s + 0.01, q, 1e-9) << "output again after a gap, at " << q;
      last_output_s = q;
    }
    if (std::isfinite(bound_m)) {
      EXPECT_GT(last_output_s, 1.05) << "a joint just seen is output";
      EXPECT_LT(last_output_s, 1.6) << "half a second unseen at 30 Hz is past the bound";
    } else {
      EXPECT_NEAR(last_output_s, 1.0 + s.joint_filter.reset_after_s, 0.011) << "without the bound: until reset_after_s";
    }
  }
}

TEST(Fusion, TrackSetStaysBoundedAndMemoryFlatOverALongRunWithFalsePositives) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  std::vector<Walker> people;
  for (int k = 0; k < 8; ++k) {  // people coming and going, one at a time, every 50 s
    Walker w;
    w.start_xy_m = {-2.0 - 0.5 * k * 50, 0.3 * (k % 3)};
    w.velocity_mps = {0.5, 0.0};  // crosses x = -2 .. 2 between t = 50k and 50k + 8
    w.visible_from_s = 50.0 * k;
    w.visible_until_s = 50.0 * k + 8.0;
    people.push_back(w);
  }
  test::synthetic::Options o;
  o.duration_s = 400.0;
  o.false_positives_per_frame = 0.3;
  o.seed = 5;
  FusionSettings s;
  s.life_cycle.max_tracks = 8;
  s.life_cycle.min_confidence = 0.0;  // let every false positive start a track: stress the bound
  Fusion fusion(rig, s);
  const auto detections = test::synthetic::generate(rig, people, o);
  std::size_t max_alive = 0, bytes_at_60s = 0, allocations_at_60s = 0;
  for (const core::Detection& d : detections) {
    fusion.push(d);
    max_alive = std::max(max_alive, fusion.tracks_alive());
    if (bytes_at_60s == 0 && d.stamp_s > 60.0) {
      bytes_at_60s = fusion.reserved_bytes();
      allocations_at_60s = test::allocations();
    }
  }
  EXPECT_LE(max_alive, 8u);
  EXPECT_GT(fusion.stats().tracks_created, 100u) << "false positives must have started tracks";
  EXPECT_GT(fusion.stats().tracks_removed, 100u);
  EXPECT_EQ(fusion.reserved_bytes(), bytes_at_60s) << "memory grew after warm-up";
  EXPECT_EQ(test::allocations(), allocations_at_60s) << "push allocated after warm-up";
}

TEST(Fusion, MovingAverageBaselineIsTheMeanOfTheLastKObservationsOnTheSameAssociations) {
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker p;
  p.velocity_mps = {0.4, -0.2};
  test::synthetic::Options o;
  o.duration_s = 3.0;
  o.noise_sigma_m = 0.05;
  const auto detections = test::synthetic::generate(rig, {p}, o);
  // The per-joint outlier gate off, so the track applies every observation (with it on, the
  // baseline gets exactly the observations the gate lets through: outlier_gate_test.cpp).
  FusionSettings s = position_model();
  s.joint_filter.outlier_gate_probability = 0.0;
  Fusion fusion(rig, s);
  std::vector<Eigen::Vector3d> head;  // every world observation of the head the track received
  int checked = 0;
  fusion.set_hooks({nullptr, [&](const FusionUpdate& u) {
                      const core::Detection& d = *u.detection;
                      const core::Isometry3& T = rig.cameras[d.camera_index].T_world_colour;
                      for (const Association& a : u.associations) head.push_back(T * d.skeletons[a.skeleton_index].joints[0].p_camera_m);
                      if (!u.created_track_ids.empty()) head.push_back(T * d.skeletons[0].joints[0].p_camera_m);
                      const auto tracks = fusion.tracks_at(d.stamp_s);
                      ASSERT_EQ(tracks.size(), 1u);
                      ASSERT_EQ(tracks[0].baselines.size(), 2u);
                      for (const core::BaselineEstimate& b : tracks[0].baselines) {
                        const int n = std::min<int>(b.window, static_cast<int>(head.size()));
                        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
                        for (int i = static_cast<int>(head.size()) - n; i < static_cast<int>(head.size()); ++i) mean += head[i];
                        mean /= n;
                        ASSERT_TRUE(b.joints[0].present);
                        EXPECT_EQ(b.joints[0].samples, n);
                        EXPECT_LT((b.joints[0].p_world_m - mean).norm(), 1e-12);
                        ++checked;
                      }
                    }});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.settings().maf_windows, (std::vector<int>{30, 40}));
  EXPECT_GT(checked, 300);
}

TEST(Fusion, LowConfidenceAndDuplicateSkeletonsDoNotStartTracks) {
  const core::CameraRig rig = test::synthetic::ring_rig(1);
  Walker p;
  test::synthetic::Options o;
  o.duration_s = 0.5;
  auto detections = test::synthetic::generate(rig, {p}, o);
  for (core::Detection& d : detections) {
    core::DetectedSkeleton weak = d.skeletons[0];  // a far-away weak detection
    weak.confidence = 0.1f;
    for (auto& j : weak.joints) j.p_camera_m.x() += 2.0;
    core::DetectedSkeleton twin = d.skeletons[0];  // the same person found twice, 10 cm apart
    for (auto& j : twin.joints) j.p_camera_m.x() += 0.1;
    d.skeletons.push_back(weak);
    d.skeletons.push_back(twin);
  }
  Fusion fusion(rig, FusionSettings{});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().tracks_created, 1u);
  EXPECT_EQ(fusion.stats().skeletons_rejected, detections.size());
  EXPECT_GT(fusion.stats().skeletons_duplicate, 0u);
}

TEST(Fusion, ASkeletonOfTwoTrackedPeoplesJointsStartsNoTrackButANewPersonDoes) {
  // A and B stand 1.2 m apart, seen by two cameras; C walks in at t = 1 s. From t = 0.5 s camera
  // 0 also reports a skeleton with A's upper body, B's legs and a chest between them (a 2D
  // detector joining two overlapping people): its centroid is 0.6 m from both tracks, beyond
  // the centroid check, but its joints are where A's and B's are.
  const core::CameraRig rig = test::synthetic::ring_rig(2);
  Walker a, b, c;
  a.start_xy_m = {-0.6, 0.0};
  b.start_xy_m = {0.6, 0.0};
  c.start_xy_m = {0.0, 1.8};
  c.velocity_mps = {0.0, -0.3};
  c.visible_from_s = 1.0;
  test::synthetic::Options o;
  o.duration_s = 2.0;
  auto detections = test::synthetic::generate(rig, {a, b, c}, o);
  int ghosts = 0;
  for (core::Detection& d : detections) {
    if (d.camera_index != 0 || d.stamp_s < 0.5) continue;
    const core::DetectedSkeleton& sa = d.skeletons.at(0);
    const core::DetectedSkeleton& sb = d.skeletons.at(1);
    core::DetectedSkeleton mixed = sa;
    for (core::Joint j : {core::Joint::RHip, core::Joint::RKnee, core::Joint::RAnkle, core::Joint::LHip,
                          core::Joint::LKnee, core::Joint::LAnkle})
      mixed.joints[core::index(j)] = sb.joints[core::index(j)];
    const int chest = core::index(core::Joint::Chest);
    mixed.joints[chest].p_camera_m = 0.5 * (sa.joints[chest].p_camera_m + sb.joints[chest].p_camera_m);
    mixed.joints[chest].uv_px = core::project(rig.cameras[0].calib.colour, mixed.joints[chest].p_camera_m);
    d.skeletons.push_back(mixed);
    ++ghosts;
  }
  ASSERT_GT(ghosts, 20);
  Fusion fusion(rig, FusionSettings{});
  for (const core::Detection& d : detections) fusion.push(d);
  fusion.flush();
  EXPECT_EQ(fusion.stats().tracks_created, 3u) << "A, B and C; no track from the mixed skeleton";
  EXPECT_EQ(fusion.stats().skeletons_explained, static_cast<std::uint64_t>(ghosts));
  EXPECT_EQ(fusion.tracks_at(2.0).size(), 3u);
}

TEST(Fusion, GateIsTheChiSquareQuantileNotTheProbability) {
  Fusion fusion(test::synthetic::ring_rig(1), FusionSettings{});
  EXPECT_NEAR(fusion.gate(), 13.815510557964274, 1e-9);
}

TEST(Fusion, UnknownCameraIsAnInputError) {
  Fusion fusion(test::synthetic::ring_rig(2), FusionSettings{});
  core::Detection d;
  d.camera_index = 2;
  EXPECT_THROW(fusion.push(d), core::InputError);
}

}  // namespace
}  // namespace mvskel::tracker::fusion
