#pragma once
// PoseNet's multi-person greedy decoding (Papandreou et al., "PersonLab", ECCV 2018, and the
// tfjs-models PoseNet release it shipped with), on MobileNetV1 PoseNet's four heads:
//  1. candidate roots: cells whose part score (sigmoid of the heatmap) is >= part_threshold and is
//     the maximum of its (2r+1)^2 window, in descending score order;
//  2. a root within nms_radius_px of the same keypoint of an already decoded person is skipped;
//  3. from the root, the tree of 16 parent-child edges is walked: upwards with the backward
//     displacements, then downwards with the forward ones. Each step displaces the source point,
//     then refines twice on the target's grid cell: target = cell * stride + offset;
//  4. person score = mean over 17 keypoints of the score of those not within nms_radius_px of the
//     same keypoint of an earlier person.
#include <vector>

#include "detector/cnn/people.hpp"

namespace mvskel::tracker::detector::cnn {

// Views of the network's NCHW outputs (batch 1), planes grid_h x grid_w.
struct PoseNetHeads {
  int grid_h = 0, grid_w = 0;
  int output_stride = 16;
  const float* heatmap = nullptr;           // 17 planes, logits
  const float* offset = nullptr;            // 34 planes: dy for keypoint k at k, dx at 17 + k (input px)
  const float* displacement_fwd = nullptr;  // 32 planes: dy for edge e at e, dx at 16 + e
  const float* displacement_bwd = nullptr;  // 32 planes, same layout
};

struct PoseNetDecodeParams {
  int max_people = 6;
  float part_threshold = 0.5f;  // tfjs posenet's scoreThreshold default
  int local_max_radius = 1;
  double nms_radius_px = 20.0;
  int refine_steps = 2;         // tfjs posenet's offsetRefineStep
};

// People in input pixel-index coordinates (cell i is input pixel i * stride), keypoint
// confidence = the part score (not thresholded here), in decoding order.
std::vector<Person17> decode_posenet(const PoseNetHeads& heads, const PoseNetDecodeParams& params);

}  // namespace mvskel::tracker::detector::cnn
