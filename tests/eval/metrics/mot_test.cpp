// CLEAR MOT / identity metrics on hand-made cases. The first cases are py-motmetrics' own tests
// (motmetrics/tests/test_metrics.py: test_mota_motp, test_ids, test_correct_average, the empty
// cases and test_extract_counts), with their published figures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/eval/metrics/mot.hpp"

namespace mvskel::eval::metrics {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd mat(int rows, int cols, std::initializer_list<double> values) {
  Eigen::MatrixXd m(rows, cols);
  auto it = values.begin();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

void update(MotAccumulator& acc, std::int64_t frame, std::vector<int> o, std::vector<int> h,
            const Eigen::MatrixXd& d) {
  acc.update(frame, o, h, d);
}

// py-motmetrics test_mota_motp / test_events (ids 'a', 'b' written as 1, 2).
MotAccumulator motmetrics_mota_motp_case() {
  MotAccumulator acc;
  update(acc, 0, {}, {1, 2}, Eigen::MatrixXd(0, 2));                 // all FP
  update(acc, 1, {1, 2}, {}, Eigen::MatrixXd(2, 0));                 // all miss
  update(acc, 2, {1, 2}, {1, 2}, mat(2, 2, {1, 0.5, 0.3, 1}));       // match
  update(acc, 3, {1, 2}, {1, 2}, mat(2, 2, {0.2, kNaN, kNaN, 0.1})); // switch
  update(acc, 4, {1, 2}, {1, 2}, mat(2, 2, {5, 1, 1, 5}));           // history beats a cheaper pairing
  update(acc, 5, {}, {}, Eigen::MatrixXd(0, 0));                     // no data
  return acc;
}

TEST(MotAccumulator, ReproducesMotmetricsMotaMotp) {
  const MotSummary s = motmetrics_mota_motp_case().summary();
  EXPECT_EQ(s.matches, 4);
  EXPECT_EQ(s.false_positives, 2);
  EXPECT_EQ(s.misses, 2);
  EXPECT_EQ(s.switches, 2);
  EXPECT_EQ(s.matches + s.switches, 6);  // num_detections
  EXPECT_EQ(s.truth_count, 8);
  EXPECT_EQ(s.track_count, 8);
  EXPECT_DOUBLE_EQ(s.mota, 1.0 - (2.0 + 2.0 + 2.0) / 8.0);
  EXPECT_NEAR(s.motp, 11.1 / 6.0, 1e-12);
  EXPECT_EQ(s.frames, 6);
  // test_extract_counts: co-occurrences (1,1)=3, (1,2)=2, (2,1)=2, (2,2)=3 -> IDTP 6 of 8 + 8.
  EXPECT_EQ(s.idtp, 6);
  EXPECT_EQ(s.idfp, 2);
  EXPECT_EQ(s.idfn, 2);
  EXPECT_DOUBLE_EQ(s.idf1, 0.75);
}

TEST(MotAccumulator, ReproducesMotmetricsEventSequence) {
  const auto acc = motmetrics_mota_motp_case();
  struct E { std::int64_t f; MotEventType t; int o, h; double d; };
  using T = MotEventType;
  // test_events' expectation, plus the TRANSFER events later py-motmetrics versions add at frame 3.
  const std::vector<E> expected = {
      {0, T::FalsePositive, -1, 1, kNaN}, {0, T::FalsePositive, -1, 2, kNaN},
      {1, T::Miss, 1, -1, kNaN},          {1, T::Miss, 2, -1, kNaN},
      {2, T::Match, 1, 2, 0.5},           {2, T::Match, 2, 1, 0.3},
      {3, T::Transfer, 1, 1, 0.2},        {3, T::Switch, 1, 1, 0.2},
      {3, T::Transfer, 2, 2, 0.1},        {3, T::Switch, 2, 2, 0.1},
      {4, T::Match, 1, 1, 5.0},           {4, T::Match, 2, 2, 5.0}};
  ASSERT_EQ(acc.events().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const MotEvent& e = acc.events()[i];
    EXPECT_EQ(e.frame, expected[i].f) << i;
    EXPECT_EQ(e.type, expected[i].t) << i << " " << mot_event_name(e.type);
    EXPECT_EQ(e.truth_id, expected[i].o) << i;
    EXPECT_EQ(e.track_id, expected[i].h) << i;
    if (std::isnan(expected[i].d)) EXPECT_TRUE(std::isnan(e.distance)) << i;
    else EXPECT_DOUBLE_EQ(e.distance, expected[i].d) << i;
  }
}

TEST(MotAccumulator, ReproducesMotmetricsIdsCase) {
  MotAccumulator acc;
  update(acc, 0, {}, {}, Eigen::MatrixXd(0, 0));
  update(acc, 1, {1, 2}, {1, 2}, mat(2, 2, {1, 0, 0, 1}));
  update(acc, 2, {1, 2}, {1, 2}, mat(2, 2, {0.4, kNaN, kNaN, 0.4}));  // switch and transfer
  update(acc, 3, {1, 2}, {1, 2}, mat(2, 2, {0, 1, 1, 0}));
  update(acc, 4, {1, 2}, {2, 3}, mat(2, 2, {1, 0, 0.4, 0.7}));        // ascend
  update(acc, 5, {1, 3}, {2, 3}, mat(2, 2, {1, 0, 0.4, 0.7}));        // migrate
  update(acc, 6, {}, {}, Eigen::MatrixXd(0, 0));
  const MotSummary s = acc.summary();
  EXPECT_EQ(s.matches, 7);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.misses, 0);
  EXPECT_EQ(s.switches, 3);
  EXPECT_EQ(s.transfers, 3);
  EXPECT_EQ(s.ascends, 1);
  EXPECT_EQ(s.migrates, 1);
  EXPECT_EQ(s.matches + s.switches, 10);
  EXPECT_EQ(s.truth_count, 10);
  EXPECT_EQ(s.track_count, 10);
  EXPECT_DOUBLE_EQ(s.mota, 1.0 - 3.0 / 10.0);
  EXPECT_NEAR(s.motp, 1.6 / 10.0, 1e-12);
  EXPECT_EQ(s.frames, 7);
}

TEST(MotAccumulator, ReproducesMotmetricsCorrectAverage) {
  // Figure 3 of Bernardin & Stiefelhagen: MOTA averages over object-frames, not frames.
  MotAccumulator acc;
  std::int64_t f = 0;
  for (int i = 0; i < 4; ++i) update(acc, f++, {1, 2, 3, 4}, {}, Eigen::MatrixXd(4, 0));
  for (int i = 0; i < 4; ++i) update(acc, f++, {4}, {4}, mat(1, 1, {0}));
  EXPECT_NEAR(acc.summary().mota, 0.2, 1e-12);
}

TEST(MotAccumulator, ReproducesMotmetricsEmptyCases) {
  MotAccumulator no_truth, no_tracks, nothing;
  for (int f = 0; f < 4; ++f) {
    update(no_truth, f, {}, {1, 2, 3, 4}, Eigen::MatrixXd(0, 4));
    update(no_tracks, f, {1, 2, 3, 4}, {}, Eigen::MatrixXd(4, 0));
    update(nothing, f, {}, {}, Eigen::MatrixXd(0, 0));
  }
  const MotSummary a = no_truth.summary(), b = no_tracks.summary(), c = nothing.summary();
  EXPECT_EQ(a.matches, 0);
  EXPECT_EQ(a.false_positives, 16);
  EXPECT_EQ(a.misses, 0);
  EXPECT_EQ(a.idtp, 0);
  EXPECT_EQ(a.idfp, 16);
  EXPECT_EQ(a.idfn, 0);
  EXPECT_EQ(b.misses, 16);
  EXPECT_EQ(b.false_positives, 0);
  EXPECT_EQ(b.idfn, 16);
  EXPECT_EQ(b.idfp, 0);
  EXPECT_EQ(c.frames, 4);
  EXPECT_TRUE(std::isnan(c.mota));
  EXPECT_TRUE(std::isnan(c.motp));
}

// One GT person walking along x at 1 m/frame-index/10; tracks given per frame as (id, offset).
struct Case {
  MotAccumulator acc;
  void frame(std::int64_t f, const std::vector<std::pair<int, double>>& tracks, double gate_m = 0.5) {
    const std::vector<int> truth_ids = {1};
    const std::vector<Eigen::Vector3d> truth = {Eigen::Vector3d(0.1 * static_cast<double>(f), 0, 1)};
    std::vector<int> ids;
    std::vector<Eigen::Vector3d> pos;
    for (auto [id, offset] : tracks) {
      ids.push_back(id);
      pos.push_back(truth[0] + Eigen::Vector3d(0, offset, 0));
    }
    acc.update_positions(f, truth_ids, truth, ids, pos, gate_m);
  }
};

TEST(MotAccumulator, PerfectTrackingScoresOne) {
  Case c;
  for (int f = 0; f < 10; ++f) c.frame(f, {{7, 0.05}});
  const MotSummary s = c.acc.summary();
  EXPECT_DOUBLE_EQ(s.mota, 1.0);
  EXPECT_DOUBLE_EQ(s.idf1, 1.0);
  EXPECT_NEAR(s.motp, 0.05, 1e-12);  // metres
  EXPECT_EQ(s.switches, 0);
  EXPECT_EQ(s.fragmentations, 0);
  EXPECT_EQ(s.mostly_tracked, 1);
  ASSERT_EQ(s.id_assignment.size(), 1u);
  EXPECT_EQ(s.id_assignment[0], std::make_pair(1, 7));
}

TEST(MotAccumulator, OneIdSwitch) {
  Case c;
  for (int f = 0; f < 10; ++f) c.frame(f, {{f < 5 ? 7 : 9, 0.0}});
  const MotSummary s = c.acc.summary();
  EXPECT_EQ(s.switches, 1);
  EXPECT_EQ(s.ascends, 1);
  EXPECT_DOUBLE_EQ(s.mota, 0.9);
  EXPECT_EQ(s.idtp, 5);
  EXPECT_DOUBLE_EQ(s.idf1, 0.5);
  EXPECT_EQ(s.fragmentations, 0);
}

TEST(MotAccumulator, MissedFrameIsAMissAndAFragmentation) {
  Case c;
  for (int f = 0; f < 10; ++f) c.frame(f, f == 4 ? std::vector<std::pair<int, double>>{} : std::vector<std::pair<int, double>>{{7, 0}});
  const MotSummary s = c.acc.summary();
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_EQ(s.switches, 0);
  EXPECT_DOUBLE_EQ(s.mota, 0.9);
  EXPECT_DOUBLE_EQ(s.idf1, 18.0 / 19.0);
}

TEST(MotAccumulator, FalsePositiveAndGate) {
  Case c;
  for (int f = 0; f < 10; ++f) {
    std::vector<std::pair<int, double>> tracks = {{7, 0.1}};
    if (f == 2 || f == 3) tracks.push_back({8, 3.0});  // far from anyone: a false positive
    if (f == 6) tracks = {{7, 0.6}};                    // beyond the 0.5 m gate: miss + FP
    c.frame(f, tracks);
  }
  const MotSummary s = c.acc.summary();
  EXPECT_EQ(s.false_positives, 3);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_DOUBLE_EQ(s.mota, 1.0 - 4.0 / 10.0);
  EXPECT_NEAR(s.motp, 0.1, 1e-12);
}

TEST(MotAccumulator, FragmentationsCountMissRunsBetweenTrackedFrames) {
  Case c;
  // Missed at 0 (before first track: not a fragmentation), 3-4 (one run), 7, 9 (end: not one).
  const std::set<int> missed = {0, 3, 4, 7, 9};
  for (int f = 0; f < 10; ++f)
    c.frame(f, missed.contains(f) ? std::vector<std::pair<int, double>>{} : std::vector<std::pair<int, double>>{{7, 0}});
  const MotSummary s = c.acc.summary();
  EXPECT_EQ(s.fragmentations, 2);
  EXPECT_EQ(s.misses, 5);
  EXPECT_EQ(s.partially_tracked, 1);  // tracked 5 of 10 frames
}

TEST(MotAccumulator, SwitchOnlyWithinMaxSwitchTime) {
  // The object leaves for frames 3-9, comes back with a new track at 10.
  for (double max_switch : {3.0, 100.0}) {
    MotAccumulator acc(max_switch);
    for (int f = 0; f < 3; ++f) update(acc, f, {1}, {7}, mat(1, 1, {0.1}));
    for (int f = 10; f < 12; ++f) update(acc, f, {1}, {9}, mat(1, 1, {0.1}));
    EXPECT_EQ(acc.summary().switches, max_switch < 7 ? 0 : 1) << max_switch;
  }
}

TEST(MotAccumulator, RejectsBadInput) {
  MotAccumulator acc;
  const std::vector<int> two = {1, 2}, dup = {3, 3};
  EXPECT_THROW(acc.update(0, two, two, Eigen::MatrixXd(1, 2)), core::InputError);
  EXPECT_THROW(acc.update(0, dup, two, Eigen::MatrixXd(2, 2)), core::InputError);
  acc.update(5, two, two, Eigen::MatrixXd::Zero(2, 2));
  EXPECT_THROW(acc.update(5, two, two, Eigen::MatrixXd::Zero(2, 2)), core::InputError);
}

// Random scenes: counting identities hold and a relabelling of track ids changes nothing.
TEST(MotAccumulator, CountsAreConsistentAndIdLabelsDoNotMatter) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    core::Rng rng(seed);
    MotAccumulator acc, relabelled;
    for (int f = 0; f < 30; ++f) {
      std::vector<int> o, h, h2;
      for (int id = 0; id < 4; ++id)
        if (rng.bernoulli(0.8)) o.push_back(id);
      for (int id = 0; id < 5; ++id)
        if (rng.bernoulli(0.7)) {
          h.push_back(10 + id);
          h2.push_back(100 - 7 * id);
        }
      Eigen::MatrixXd d(o.size(), h.size());
      for (int i = 0; i < d.rows(); ++i)
        for (int k = 0; k < d.cols(); ++k) d(i, k) = rng.bernoulli(0.4) ? kNaN : rng.uniform(0, 1);
      acc.update(f, o, h, d);
      relabelled.update(f, o, h2, d);
    }
    const MotSummary s = acc.summary(), r = relabelled.summary();
    EXPECT_EQ(s.matches + s.switches + s.misses, s.truth_count);
    EXPECT_EQ(s.matches + s.switches + s.false_positives, s.track_count);
    EXPECT_LE(s.idtp, std::min(s.truth_count, s.track_count));
    EXPECT_LE(s.mota, 1.0);
    EXPECT_EQ(s.mostly_tracked + s.partially_tracked + s.mostly_lost, s.unique_truth);
    EXPECT_EQ(s.matches, r.matches);
    EXPECT_EQ(s.switches, r.switches);
    EXPECT_EQ(s.fragmentations, r.fragmentations);
    EXPECT_EQ(s.idtp, r.idtp);
    EXPECT_DOUBLE_EQ(s.motp, r.motp);
  }
}

}  // namespace
}  // namespace mvskel::eval::metrics

namespace mvskel::eval::metrics {
namespace {

TEST(MotAccumulator, UpdatePeopleMatchesOnCentroids) {
  MotAccumulator acc;
  core::PersonPose a, b;
  EstimatedPerson near_b, empty;
  // Eigen leaves vectors uninitialised: start every joint at the origin.
  for (int j = 0; j < core::kNumJoints; ++j)
    a.p_world_m[j] = b.p_world_m[j] = near_b.p_world_m[j] = empty.p_world_m[j] = Eigen::Vector3d::Zero();
  a.person_id = 1;
  b.person_id = 2;
  a.p_world_m[core::index(core::Joint::Chest)] = {0, 0, 1.3};
  b.p_world_m[core::index(core::Joint::Chest)] = {2, 0, 1.3};
  near_b.id = 5;
  near_b.valid[core::index(core::Joint::Chest)] = true;
  near_b.p_world_m[core::index(core::Joint::Chest)] = {2.1, 0, 1.3};
  empty.id = 6;  // no valid joint: not a track at this frame
  const std::vector<core::PersonPose> truth = {a, b};
  const std::vector<EstimatedPerson> est = {near_b, empty};
  acc.update_people(0, truth, est, 0.5);
  const MotSummary s = acc.summary();
  EXPECT_EQ(s.matches, 1);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.false_positives, 0);
  EXPECT_EQ(s.track_count, 1);
  EXPECT_NEAR(s.motp, 0.1, 1e-12);
}

}  // namespace
}  // namespace mvskel::eval::metrics
