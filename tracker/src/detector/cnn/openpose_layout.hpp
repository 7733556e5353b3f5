#pragma once
// The output layout of OpenPose's Caffe networks and their part sets, from OpenPose's
// src/openpose/pose/poseParameters.cpp (POSE_BODY_PART_PAIRS, POSE_MAP_INDEX) and its output
// format doc: one NCHW blob at stride 8 holding the part heatmaps, then the background heatmap,
// then two PAF channels (x, y) per limb, `paf_x_y[l]` counted from the first PAF channel.
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/joints.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

namespace mvskel::tracker::detector::cnn {

struct OpenPoseLayout {
  int parts = 0;                                // heatmap channels 0 .. parts-1; `parts` is the background
  std::vector<std::pair<int, int>> limbs;       // (part A, part B), in OpenPose's order
  std::vector<std::pair<int, int>> paf_x_y;     // per limb: its x and y channel after the first PAF channel
  int stride = 8;                               // input pixels per output cell
  int channels() const { return parts + 1 + 2 * int(limbs.size()); }
  int first_paf_channel() const { return parts + 1; }
};

const OpenPoseLayout& openpose_layout(OpenPoseModel model);

// Where part `p` of the model goes in the 15-joint model (nullopt: dropped). BODY_25:
// body25_to_paper (MidHip -> CHEST, the original's mapping). COCO-18: parts 0-13 are the 15-joint
// model's first 14 joints in the same order (nose -> HEAD as in the original); eyes and ears dropped.
std::optional<core::Joint> openpose_to_paper(OpenPoseModel model, int part);

}  // namespace mvskel::tracker::detector::cnn
