// MoveNet's centre-based decoding on hand-made heads (no model needed): known centre peaks,
// regressions, keypoint peaks, offsets and boxes, and the keypoints they must decode to.
#include <gtest/gtest.h>

#include <cmath>

#include "detector/cnn/movenet_decode.hpp"
#include "mvskel/core/random.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

constexpr int G = 64;  // MoveNet's 64x64 output grid for a 256x256 input

struct HandHeads {
  std::vector<float> center = std::vector<float>(G * G, 0.01f);
  std::vector<float> heatmap = std::vector<float>(17 * G * G, 0.0f);
  std::vector<float> regression = std::vector<float>(34 * G * G, 0.0f);
  std::vector<float> offset = std::vector<float>(34 * G * G, 0.0f);
  std::vector<float> box_offset = std::vector<float>(2 * G * G, 0.0f);
  std::vector<float> box_scale = std::vector<float>(2 * G * G, 0.0f);

  static float& at(std::vector<float>& v, int ch, int y, int x) { return v[ch * G * G + y * G + x]; }
  MoveNetHeads view() const {
    return {G, G, center.data(), heatmap.data(), regression.data(), offset.data(), box_offset.data(), box_scale.data()};
  }
  // A person centred at (cy, cx) with a box of (h, w) cells.
  void person(int cy, int cx, float score, float h, float w) {
    center[cy * G + cx] = score;
    at(box_scale, 0, cy, cx) = h;
    at(box_scale, 1, cy, cx) = w;
  }
};

// The graph's weighting of a heatmap peak at distance d (cells) from the regressed keypoint.
float weight(float d2) { return std::exp(-d2 / (64.0f * 0.300048828125f)); }

TEST(MoveNetDecode, RegressedKeypointsSnapToTheNearbyPeakPlusOffset) {
  HandHeads h;
  h.person(20, 30, 0.9f, 30, 20);  // box y [5, 35), x [20, 40)
  h.center[21 * G + 30] = 0.85f;   // a neighbour of the peak: suppressed by the 5x5 NMS
  for (int k = 0; k < 17; ++k) {
    const int ry = 10 + k, rx = 30 + (k % 2 ? 3 : -3);
    HandHeads::at(h.regression, 2 * k, 20, 30) = float(ry - 20);
    HandHeads::at(h.regression, 2 * k + 1, 20, 30) = float(rx - 30);
    HandHeads::at(h.heatmap, k, ry + 1, rx) = 0.8f;        // the peak, one cell below
    HandHeads::at(h.heatmap, k, 60, 60) = 0.95f;           // stronger, but outside the box
    HandHeads::at(h.heatmap, k, 6, k % 2 ? 21 : 38) = 0.9f;  // inside the box, but far away
    HandHeads::at(h.offset, 2 * k, ry + 1, rx) = 0.25f;
    HandHeads::at(h.offset, 2 * k + 1, ry + 1, rx) = -0.5f;
  }
  const auto people = decode_movenet(h.view(), MoveNetDecodeParams{});
  ASSERT_EQ(people.size(), 6u);
  const MoveNetPerson& a = people[0];
  EXPECT_FLOAT_EQ(a.centre_score, 0.9f);
  float sum = 0.0f;
  for (int k = 0; k < 17; ++k) {
    const int ry = 10 + k, rx = 30 + (k % 2 ? 3 : -3);
    EXPECT_FLOAT_EQ(a.y[k], (ry + 1 + 0.25f) / 64.0f) << "keypoint " << k;
    EXPECT_FLOAT_EQ(a.x[k], (rx - 0.5f) / 64.0f) << "keypoint " << k;
    EXPECT_NEAR(a.keypoint_score[k], 0.8f * weight(1.0f), 1e-6) << "keypoint " << k;
    sum += a.keypoint_score[k];
  }
  EXPECT_NEAR(a.score, 0.9f * sum / 17.0f, 1e-6);
  EXPECT_FLOAT_EQ(a.box[0], 5.0f / 64);
  EXPECT_FLOAT_EQ(a.box[3], 40.0f / 64);
  for (size_t i = 1; i < people.size(); ++i) EXPECT_LE(people[i].centre_score, 0.01f) << "only one real centre";
}

TEST(MoveNetDecode, OnlyKeypointsAboveTheThresholdCountInThePersonScore) {
  HandHeads h;
  h.person(40, 12, 0.7f, 20, 16);
  for (int k = 0; k < 5; ++k) HandHeads::at(h.heatmap, k, 40, 12 + k - 2) = 0.6f;  // 12 keypoints have no peak
  const auto people = decode_movenet(h.view(), MoveNetDecodeParams{});
  const MoveNetPerson& b = people[0];
  float sum = 0.0f;
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(b.keypoint_score[k], 0.6f * weight(float((k - 2) * (k - 2))), 1e-6);
    EXPECT_NEAR(b.x[k], (12 + k - 2) / 64.0f, 1e-7);
    sum += b.keypoint_score[k];
  }
  for (int k = 5; k < 17; ++k) EXPECT_EQ(b.keypoint_score[k], 0.0f);
  EXPECT_NEAR(b.score, 0.7f * sum / 5.0f, 1e-6);  // mean over the 5 kept keypoints only

  MoveNetDecodeParams strict;
  strict.keypoint_threshold = 0.61f;
  const auto none = decode_movenet(h.view(), strict);
  for (int k = 0; k < 17; ++k) EXPECT_EQ(none[0].keypoint_score[k], b.keypoint_score[k]) << "scores stay raw";
  EXPECT_EQ(none[0].score, 0.0f) << "no keypoint above 0.61";
}

TEST(MoveNetDecode, PeopleComeOutBestCentreFirstAndEachKeepsItsOwnKeypoints) {
  // Property: random, non-overlapping people; each decodes to its own peaks.
  core::Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    HandHeads h;
    const int cy[2] = {16 + int(rng.below(8)), 44 + int(rng.below(8))};
    const int cx[2] = {10 + int(rng.below(40)), 10 + int(rng.below(40))};
    const float cs[2] = {float(rng.uniform(0.3, 0.6)), float(rng.uniform(0.61, 0.95))};
    int ky[2][17], kx[2][17];
    for (int p = 0; p < 2; ++p) {
      h.person(cy[p], cx[p], cs[p], 24, 18);  // boxes y [cy-12, cy+12): disjoint
      for (int k = 0; k < 17; ++k) {
        ky[p][k] = cy[p] - 10 + int(rng.below(20));
        kx[p][k] = std::clamp(cx[p] - 8 + int(rng.below(16)), 0, G - 1);
        HandHeads::at(h.regression, 2 * k, cy[p], cx[p]) = float(ky[p][k] - cy[p]) + float(rng.uniform(-1, 1));
        HandHeads::at(h.regression, 2 * k + 1, cy[p], cx[p]) = float(kx[p][k] - cx[p]) + float(rng.uniform(-1, 1));
        HandHeads::at(h.heatmap, k, ky[p][k], kx[p][k]) = float(rng.uniform(0.5, 1.0));
        HandHeads::at(h.offset, 2 * k, ky[p][k], kx[p][k]) = float(rng.uniform(-0.5, 0.5));
      }
    }
    const auto people = decode_movenet(h.view(), MoveNetDecodeParams{});
    for (int rank = 0; rank < 2; ++rank) {
      const int p = 1 - rank;  // person 1 has the higher centre score
      EXPECT_FLOAT_EQ(people[rank].centre_score, cs[p]) << "trial " << trial;
      for (int k = 0; k < 17; ++k) {
        const float oy = HandHeads::at(h.offset, 2 * k, ky[p][k], kx[p][k]);
        EXPECT_FLOAT_EQ(people[rank].y[k], (ky[p][k] + oy) / 64.0f) << "trial " << trial << " keypoint " << k;
        EXPECT_FLOAT_EQ(people[rank].x[k], kx[p][k] / 64.0f) << "trial " << trial << " keypoint " << k;
      }
    }
  }
}

TEST(MoveNetDecode, IncompleteHeadsAreRejected) {
  MoveNetHeads empty;
  EXPECT_THROW(decode_movenet(empty, MoveNetDecodeParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
