#include "detector/cnn/openpose_layout.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

// Pairs of (A, B) and PAF (x, y) channel offsets written out per limb from OpenPose's tables.
OpenPoseLayout body25() {
  OpenPoseLayout l;
  l.parts = 25;
  // Neck-MidHip first: the grouping seeds people with the first limb type (the torso).
  l.limbs = {{1, 8},   {1, 2},   {1, 5},   {2, 3},   {3, 4},   {5, 6},   {6, 7},   {8, 9},   {9, 10},
             {10, 11}, {8, 12},  {12, 13}, {13, 14}, {1, 0},   {0, 15},  {15, 17}, {0, 16},  {16, 18},
             {2, 17},  {5, 18},  {14, 19}, {19, 20}, {14, 21}, {11, 22}, {22, 23}, {11, 24}};
  l.paf_x_y = {{0, 1},   {14, 15}, {22, 23}, {16, 17}, {18, 19}, {24, 25}, {26, 27}, {6, 7},   {2, 3},
               {4, 5},   {8, 9},   {10, 11}, {12, 13}, {30, 31}, {32, 33}, {36, 37}, {34, 35}, {38, 39},
               {20, 21}, {28, 29}, {40, 41}, {42, 43}, {44, 45}, {46, 47}, {48, 49}, {50, 51}};
  return l;
}

OpenPoseLayout coco18() {
  OpenPoseLayout l;
  l.parts = 18;
  l.limbs = {{1, 2},  {1, 5},  {2, 3},   {3, 4},  {5, 6},   {6, 7},  {1, 8},  {8, 9},   {9, 10}, {1, 11},
             {11, 12}, {12, 13}, {1, 0}, {0, 14}, {14, 16}, {0, 15}, {15, 17}, {2, 16}, {5, 17}};
  l.paf_x_y = {{12, 13}, {20, 21}, {14, 15}, {16, 17}, {22, 23}, {24, 25}, {0, 1},   {2, 3},   {4, 5}, {6, 7},
               {8, 9},   {10, 11}, {28, 29}, {30, 31}, {34, 35}, {32, 33}, {36, 37}, {18, 19}, {26, 27}};
  return l;
}

}  // namespace

const OpenPoseLayout& openpose_layout(OpenPoseModel model) {
  static const OpenPoseLayout kBody25 = body25();
  static const OpenPoseLayout kCoco18 = coco18();
  return model == OpenPoseModel::Coco18 ? kCoco18 : kBody25;
}

std::optional<core::Joint> openpose_to_paper(OpenPoseModel model, int part) {
  if (model == OpenPoseModel::Body25) return core::body25_to_paper(part);
  if (part >= 0 && part <= 13) return static_cast<core::Joint>(part);
  return std::nullopt;
}

}  // namespace mvskel::tracker::detector::cnn
