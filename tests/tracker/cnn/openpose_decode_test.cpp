// OpenPose's PAF grouping on synthesised network outputs (no model needed): three people, two of
// whose left forearms cross, the third without legs, and a lone wrist peak belonging to nobody,
// for BODY_25 and COCO-18. Every person must come out once, each part within half the stride of
// its true position and grouped with its own person, and nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "detector/cnn/openpose_decode.hpp"
#include "mvskel/core/error.hpp"
#include "openpose_synthetic.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

using test::OpenPoseTruth;

constexpr double kTolerancePx = 4.0;  // half the stride (8 input px per output cell)

// P0 and P1 (seen from the back: its left at -x) reach across each other: their left forearms
// cross near (319, 149). P2 has no hips, legs or feet.
std::vector<OpenPoseTruth> scene_body25() {
  OpenPoseTruth p0 = test::standing_body25(200, 30, 300);
  p0[6] = Eigen::Vector2d(265, 120);  // LElbow
  p0[7] = Eigen::Vector2d(340, 160);  // LWrist
  OpenPoseTruth p1 = test::standing_body25(430, 30, 300, /*mirrored=*/true);
  p1[6] = Eigen::Vector2d(370, 110);
  p1[7] = Eigen::Vector2d(290, 170);
  OpenPoseTruth p2 = test::standing_body25(575, 40, 240);
  for (int part : {8, 9, 10, 11, 12, 13, 14, 19, 20, 21, 22, 23, 24}) p2[part].reset();
  return {p0, p1, p2};
}

const Eigen::Vector2d kLoneWrist(612, 330);

// The decoded person whose part `anchor` is nearest to the truth's, and that distance.
const OpenPosePerson* nearest(const std::vector<OpenPosePerson>& people, const OpenPoseTruth& truth, int anchor) {
  const OpenPosePerson* best = nullptr;
  double best_d = 1e9;
  for (const OpenPosePerson& p : people) {
    if (p.part_score[anchor] <= 0) continue;
    const double d = (p.uv_in[anchor] - *truth[anchor]).norm();
    if (d < best_d) best_d = d, best = &p;
  }
  return best_d < kTolerancePx ? best : nullptr;
}

void expect_recovered(OpenPoseModel model, const std::vector<OpenPoseTruth>& truth) {
  test::SyntheticOpenPose net;
  const int wrist = 4;  // RWrist in both models
  net.make(model, truth, {{wrist, kLoneWrist, 0.9f}});
  const std::vector<OpenPosePerson> people = decode_openpose(net.view(), model, OpenPoseSettings{});
  ASSERT_EQ(people.size(), truth.size());
  double worst = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    SCOPED_TRACE("person " + std::to_string(i));
    const OpenPosePerson* p = nearest(people, truth[i], /*neck=*/1);
    ASSERT_NE(p, nullptr);
    for (std::size_t part = 0; part < truth[i].size(); ++part) {
      SCOPED_TRACE("part " + std::to_string(part));
      if (!truth[i][part]) {
        EXPECT_EQ(p->part_score[part], 0.0f);  // absent parts stay absent (not taken from someone else)
        continue;
      }
      ASSERT_GT(p->part_score[part], 0.5f);
      const double err = (p->uv_in[part] - *truth[i][part]).norm();
      EXPECT_LT(err, kTolerancePx);
      worst = std::max(worst, err);
    }
    EXPECT_GT(p->score(), 0.5f);
  }
  for (const OpenPosePerson& p : people) {
    if (p.part_score[wrist] > 0) {
      EXPECT_GT((p.uv_in[wrist] - kLoneWrist).norm(), 50.0) << "the lone wrist was grouped";
    }
  }
  std::printf("[ openpose ] %s: %zu people, worst part error %.2f input px\n",
              model == OpenPoseModel::Body25 ? "body_25" : "coco", people.size(), worst);
}

TEST(OpenPoseDecode, Body25ThreePeopleCrossingLimbsMissingLegsAndASpuriousPeak) {
  expect_recovered(OpenPoseModel::Body25, scene_body25());
}

TEST(OpenPoseDecode, Coco18ThreePeopleCrossingLimbsMissingLegsAndASpuriousPeak) {
  std::vector<OpenPoseTruth> coco;
  for (const OpenPoseTruth& t : scene_body25()) coco.push_back(test::to_coco18(t));
  expect_recovered(OpenPoseModel::Coco18, coco);
}

TEST(OpenPoseDecode, CrossingForearmsKeepTheirOwners) {
  // The crossing pair is where a wrong grouping would show: each left wrist must stay with the
  // elbow of its own person.
  test::SyntheticOpenPose net;
  const std::vector<OpenPoseTruth> truth = scene_body25();
  net.make(OpenPoseModel::Body25, truth);
  const auto people = decode_openpose(net.view(), OpenPoseModel::Body25, OpenPoseSettings{});
  for (int i : {0, 1}) {
    const OpenPosePerson* p = nearest(people, truth[i], /*LElbow=*/6);
    ASSERT_NE(p, nullptr);
    EXPECT_LT((p->uv_in[7] - *truth[i][7]).norm(), kTolerancePx) << "person " << i;
  }
}

TEST(OpenPoseDecode, CloseParallelPeopleTakeTheBestPairs) {
  // Two people 24 px apart sideways and 20 px in height: their limbs run parallel about a limb
  // width apart, so wrong pairs (one person's elbow, the other's wrist) are candidates too, with
  // a lower line integral; the greedy matching must take the better pairs first. (Exactly
  // collinear limbs, e.g. both hips on one horizontal line, are ambiguous to PAFs themselves.)
  test::SyntheticOpenPose net;
  const std::vector<OpenPoseTruth> truth = {test::standing_body25(300, 30, 300), test::standing_body25(324, 50, 300)};
  net.make(OpenPoseModel::Body25, truth);
  const auto people = decode_openpose(net.view(), OpenPoseModel::Body25, OpenPoseSettings{});
  ASSERT_EQ(people.size(), 2u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const OpenPosePerson* p = nearest(people, truth[i], 1);
    ASSERT_NE(p, nullptr);
    for (int part = 0; part < 25; ++part)
      EXPECT_LT((p->uv_in[part] - *truth[i][part]).norm(), kTolerancePx) << "person " << i << " part " << part;
  }
}

TEST(OpenPoseDecode, PersonWithoutNeckIsAssembledByMerging) {
  // Without a neck, each arm (shoulder-elbow-wrist) and the head (nose-eyes-ears) start separate
  // groups, which the redundant ear-shoulder limbs must merge: 11 parts. Nothing links the hips
  // to the shoulders in BODY_25 but the neck, so the legs (with MidHip and feet) stay a second
  // person of 13 parts, as in OpenPose.
  test::SyntheticOpenPose net;
  OpenPoseTruth t = test::standing_body25(300, 30, 300);
  t[1].reset();
  net.make(OpenPoseModel::Body25, {t});
  const auto people = decode_openpose(net.view(), OpenPoseModel::Body25, OpenPoseSettings{});
  ASSERT_EQ(people.size(), 2u);
  std::vector<int> parts = {people[0].parts, people[1].parts};
  std::sort(parts.begin(), parts.end());
  EXPECT_EQ(parts, (std::vector<int>{11, 13}));
}

TEST(OpenPoseDecode, NoUpsamplingStillGroupsOnTheStrideGrid) {
  // upsample 1: peaks on the stride-8 grid, refined in a 3x3 window: coarser, same grouping.
  test::SyntheticOpenPose net;
  const std::vector<OpenPoseTruth> truth = scene_body25();
  net.make(OpenPoseModel::Body25, truth);
  OpenPoseSettings s;
  s.upsample = 1;
  const auto people = decode_openpose(net.view(), OpenPoseModel::Body25, s);
  ASSERT_EQ(people.size(), 3u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const OpenPosePerson* p = nearest(people, truth[i], 1);
    ASSERT_NE(p, nullptr);
    for (std::size_t part = 0; part < truth[i].size(); ++part) {
      if (truth[i][part]) {
        EXPECT_LT((p->uv_in[part] - *truth[i][part]).norm(), 8.0) << i << "/" << part;
      }
    }
  }
}

TEST(OpenPoseDecode, ThresholdsDropWeakPeople) {
  test::SyntheticOpenPose net;
  // Only a neck, a shoulder and an elbow: 3 parts, kept by default (min_parts 3), not with 4.
  OpenPoseTruth few(25);
  few[1] = Eigen::Vector2d(300, 100);
  few[2] = Eigen::Vector2d(270, 105);
  few[3] = Eigen::Vector2d(262, 150);
  net.make(OpenPoseModel::Body25, {few});
  EXPECT_EQ(decode_openpose(net.view(), OpenPoseModel::Body25, OpenPoseSettings{}).size(), 1u);
  OpenPoseSettings strict;
  strict.min_parts = 4;
  EXPECT_TRUE(decode_openpose(net.view(), OpenPoseModel::Body25, strict).empty());
  // (3 peaks of 1 + 2 limbs of ~1) / 3 parts = ~1.67: kept at 1.6, dropped at 1.7.
  OpenPoseSettings score;
  score.min_person_score = 1.6f;
  EXPECT_EQ(decode_openpose(net.view(), OpenPoseModel::Body25, score).size(), 1u);
  score.min_person_score = 1.7f;
  EXPECT_TRUE(decode_openpose(net.view(), OpenPoseModel::Body25, score).empty());
}

TEST(OpenPoseDecode, EmptyOutputGivesNobody) {
  test::SyntheticOpenPose net;
  net.make(OpenPoseModel::Coco18, {});
  EXPECT_TRUE(decode_openpose(net.view(), OpenPoseModel::Coco18, OpenPoseSettings{}).empty());
}

TEST(OpenPoseDecode, WrongChannelCountNamesBothLayouts) {
  test::SyntheticOpenPose net;
  net.make(OpenPoseModel::Body25, {});
  try {
    decode_openpose(net.view(), OpenPoseModel::Coco18, OpenPoseSettings{});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs 78 channels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("coco has 57"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("detector.cnn.openpose.model"), std::string::npos) << e.what();
  }
}

TEST(OpenPoseLayout, ChannelCountsAndPafChannelsAreAPermutation) {
  for (OpenPoseModel m : {OpenPoseModel::Body25, OpenPoseModel::Coco18}) {
    const OpenPoseLayout& L = openpose_layout(m);
    EXPECT_EQ(L.channels(), m == OpenPoseModel::Body25 ? 78 : 57);
    ASSERT_EQ(L.limbs.size(), L.paf_x_y.size());
    std::vector<int> seen(2 * L.limbs.size(), 0);
    for (const auto& [x, y] : L.paf_x_y) {
      ++seen.at(x);
      ++seen.at(y);
      EXPECT_EQ(y, x + 1);
    }
    for (int s : seen) EXPECT_EQ(s, 1);
    for (const auto& [a, b] : L.limbs) {
      EXPECT_LT(a, L.parts);
      EXPECT_LT(b, L.parts);
    }
  }
  // Joint mapping: BODY_25 MidHip -> CHEST (the original's), COCO-18 hips, eyes dropped.
  EXPECT_EQ(openpose_to_paper(OpenPoseModel::Body25, 8), core::Joint::Chest);
  EXPECT_EQ(openpose_to_paper(OpenPoseModel::Body25, 9), core::Joint::RHip);
  EXPECT_EQ(openpose_to_paper(OpenPoseModel::Coco18, 8), core::Joint::RHip);
  EXPECT_EQ(openpose_to_paper(OpenPoseModel::Coco18, 13), core::Joint::LAnkle);
  EXPECT_FALSE(openpose_to_paper(OpenPoseModel::Coco18, 14).has_value());
  EXPECT_FALSE(openpose_to_paper(OpenPoseModel::Body25, 19).has_value());
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
