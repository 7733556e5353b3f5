#pragma once
// MoveNet MultiPose's centre-based decoding (the MoveNet model card; CenterNet-style), on the
// heads the ONNX model is cut at. It reproduces the decoding the tfjs graph itself does after its
// heads (TopKV2, GatherNd: not importable by OpenCV 4.6), step by step:
//  1. centre peaks: keep centre-heatmap cells equal (within nms_tolerance) to the 5x5 max around
//     them, take the max_people highest (ties: lower flat index first);
//  2. per centre (cy, cx): regressed keypoints r_k = (cy, cx) + regression_k(cy, cx) and the
//     person's box = centre + box_offset -/+ box_scale / 2, clipped to the grid;
//  3. per keypoint, the cell (y, x) inside the box maximising
//     heatmap_k(y, x) * exp(-|(y, x) - r_k|^2 / (distance_scale * min(H, W)));
//  4. keypoint = ((y, x) + offset_k(y, x)) / grid size, normalised to [0, 1] of the input;
//     its score is the max over all people of the weighted heatmap at that cell (the graph's
//     Max over the person axis), output as is (the graph does not threshold it);
//  5. person score = centre score * mean of the keypoint scores above keypoint_threshold (0 when
//     there is none).
// The constants are the graph's own (stored as float16 in the tfjs weights).
#include <array>
#include <vector>

namespace mvskel::tracker::detector::cnn {

// Views of the network's NCHW outputs (batch 1), each plane grid_h x grid_w, row-major.
struct MoveNetHeads {
  int grid_h = 0, grid_w = 0;
  const float* center = nullptr;      // 1 plane, sigmoid centre heatmap
  const float* heatmap = nullptr;     // 17 planes, sigmoid keypoint heatmaps
  const float* regression = nullptr;  // 34 planes: keypoint k's (dy, dx) from the centre at 2k, 2k+1 (cells)
  const float* offset = nullptr;      // 34 planes: keypoint k's sub-cell (dy, dx) at 2k, 2k+1
  const float* box_offset = nullptr;  // 2 planes: box centre (dy, dx) from the person centre
  const float* box_scale = nullptr;   // 2 planes: box (height, width) in cells
};

struct MoveNetDecodeParams {
  int max_people = 6;                      // TopKV2/k
  int nms_window = 5;                      // MaxPool ksize
  float nms_tolerance = 1.013279e-6f;      // Less/y
  float keypoint_threshold = 0.126953125f; // Greater_1/y
  float distance_scale = 0.300048828125f;  // mul_6/y
};

// One decoded person, in the graph's output convention: coordinates normalised to [0, 1] of the
// network input, y before x.
struct MoveNetPerson {
  std::array<float, 17> y{}, x{}, keypoint_score{};  // scores unthresholded
  std::array<float, 4> box{};  // ymin, xmin, ymax, xmax, normalised, clipped to [0, 1]
  float score = 0.0f;          // centre score * mean keypoint score above the threshold
  float centre_score = 0.0f;
};

// Always returns max_people people (the graph's fixed-size output), best centre first; callers
// drop the ones below their person threshold.
std::vector<MoveNetPerson> decode_movenet(const MoveNetHeads& heads, const MoveNetDecodeParams& params);

}  // namespace mvskel::tracker::detector::cnn
