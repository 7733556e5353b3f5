// PoseNet's greedy multi-person decoding on hand-made heads (no model needed): two people whose
// parts are linked by displacement fields; each must be decoded once, with every keypoint at its
// cell * stride + offset.
#include <gtest/gtest.h>

#include <cmath>

#include "detector/cnn/posenet_decode.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

constexpr int G = 25, S = 16;  // 385x385 input, output stride 16

// Cells of a stick person whose nose is at column c (COCO-17 order).
std::array<std::array<int, 2>, 17> cells(int c) {
  return {{{3, c}, {2, c + 1}, {2, c - 1}, {3, c + 2}, {3, c - 2}, {5, c + 2}, {5, c - 2}, {7, c + 3}, {7, c - 3},
           {9, c + 3}, {9, c - 3}, {10, c + 1}, {10, c - 1}, {13, c + 1}, {13, c - 1}, {16, c + 1}, {16, c - 1}}};
}
constexpr std::array<std::array<int, 2>, 16> kTree = {{{0, 1}, {1, 3}, {0, 2}, {2, 4}, {0, 5}, {5, 7}, {7, 9}, {5, 11},
                                                      {11, 13}, {13, 15}, {0, 6}, {6, 8}, {8, 10}, {6, 12}, {12, 14}, {14, 16}}};

struct HandHeads {
  std::vector<float> heatmap = std::vector<float>(17 * G * G, -10.0f);
  std::vector<float> offset = std::vector<float>(34 * G * G, 0.0f);
  std::vector<float> fwd = std::vector<float>(32 * G * G, 0.0f);
  std::vector<float> bwd = std::vector<float>(32 * G * G, 0.0f);
  static float& at(std::vector<float>& v, int ch, int y, int x) { return v[ch * G * G + y * G + x]; }
  PoseNetHeads view() const { return {G, G, S, heatmap.data(), offset.data(), fwd.data(), bwd.data()}; }

  void person(int c, float nose_logit, float part_logit) {
    const auto cell = cells(c);
    for (int k = 0; k < 17; ++k) {
      at(heatmap, k, cell[k][0], cell[k][1]) = k == 0 ? nose_logit : part_logit;
      at(offset, k, cell[k][0], cell[k][1]) = 3.0f;         // dy
      at(offset, 17 + k, cell[k][0], cell[k][1]) = -2.0f;   // dx
    }
    for (int e = 0; e < 16; ++e) {
      const auto p = cell[kTree[e][0]], ch = cell[kTree[e][1]];
      at(fwd, e, p[0], p[1]) = float((ch[0] - p[0]) * S);
      at(fwd, 16 + e, p[0], p[1]) = float((ch[1] - p[1]) * S);
      at(bwd, e, ch[0], ch[1]) = float((p[0] - ch[0]) * S);
      at(bwd, 16 + e, ch[0], ch[1]) = float((p[1] - ch[1]) * S);
    }
  }
};

float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

TEST(PoseNetDecode, EachPersonIsDecodedOnceAlongItsDisplacementTree) {
  HandHeads h;
  h.person(6, 3.0f, 2.0f);
  h.person(18, 2.5f, 1.5f);
  const auto people = decode_posenet(h.view(), PoseNetDecodeParams{});
  ASSERT_EQ(people.size(), 2u) << "every other part lies on an already decoded person";
  const int columns[2] = {6, 18};
  const float part[2] = {sigmoid(2.0f), sigmoid(1.5f)}, nose[2] = {sigmoid(3.0f), sigmoid(2.5f)};
  for (int p = 0; p < 2; ++p) {
    const auto cell = cells(columns[p]);
    for (int k = 0; k < 17; ++k) {
      EXPECT_DOUBLE_EQ(people[p].uv_px[k].x(), cell[k][1] * S - 2.0) << "person " << p << " keypoint " << k;
      EXPECT_DOUBLE_EQ(people[p].uv_px[k].y(), cell[k][0] * S + 3.0) << "person " << p << " keypoint " << k;
      EXPECT_FLOAT_EQ(people[p].confidence[k], k == 0 ? nose[p] : part[p]);
    }
    EXPECT_NEAR(people[p].score, (nose[p] + 16 * part[p]) / 17.0f, 1e-6);
  }
}

TEST(PoseNetDecode, PartsBelowThePartThresholdStartNobody) {
  HandHeads h;
  h.person(6, -1.0f, -1.0f);  // sigmoid(-1) = 0.27 < 0.5
  EXPECT_TRUE(decode_posenet(h.view(), PoseNetDecodeParams{}).empty());
  PoseNetDecodeParams low;
  low.part_threshold = 0.2f;
  EXPECT_EQ(decode_posenet(h.view(), low).size(), 1u);
}

TEST(PoseNetDecode, AtMostMaxPeople) {
  HandHeads h;
  h.person(6, 3.0f, 2.0f);
  h.person(18, 2.5f, 1.5f);
  PoseNetDecodeParams one;
  one.max_people = 1;
  const auto people = decode_posenet(h.view(), one);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_DOUBLE_EQ(people[0].uv_px[0].x(), 6 * S - 2.0);  // the stronger nose first
}

}  // namespace
}  // namespace mvskel::tracker::detector::cnn
