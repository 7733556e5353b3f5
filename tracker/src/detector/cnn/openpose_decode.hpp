#pragma once
// Bottom-up grouping of OpenPose's output (Cao et al., "Realtime Multi-Person 2D Pose Estimation
// using Part Affinity Fields", CVPR 2017, section 2.4; defaults as OpenPose's), a pure function
// of the network's output blob:
//  1. the part heatmaps are upsampled by `upsample` with bicubic interpolation (OpenPose resizes
//     them to the input resolution, cv::resize's half-pixel alignment), each only over the box
//     of cells that can hold a peak above the threshold (the same result, a fraction of the cost);
//  2. peaks: values above peak_threshold strictly greater than their 8 neighbours, each refined
//     to the score-weighted mean position of the positive values in the 7x7 window around it
//     (OpenPose's nmsAccuratePeakPosition), +0.5 to continuous coordinates;
//  3. per limb type (A, B), each candidate pair is scored by the line integral of eq. 10 of the
//     paper, sampled at n = clamp(round(sqrt(5 * max(|dx|, |dy|))), 5, 25) points (OpenPose's
//     count, distances in input pixels): a sample counts when PAF . unit(B - A) > paf_threshold;
//     the pair is a candidate when more than paf_min_above of the samples count, with the mean
//     of the counted samples as its score. The PAF is sampled bilinearly on the stride-8 grid
//     (OpenPose samples PAFs it has upsampled to the input resolution: the same field, another
//     interpolation kernel, and 52 fewer full-resolution planes to compute);
//  4. greedy bipartite matching per limb type (eq. 13-14: by descending score, a pair whose
//     parts are both still free is taken);
//  5. assembly, limb types in OpenPose's order: a connection starts a person, extends the person
//     holding one of its parts (when that person has no such part yet), adds its score to the
//     person holding both, or merges two people whose parts do not overlap;
//  6. people with fewer than min_parts parts, or whose (sum of part peaks + limb scores) / parts
//     is below min_person_score, are dropped (OpenPose's minSubsetCnt / minSubsetScore).
#include <vector>

#include <Eigen/Core>

#include "detector/cnn/openpose_layout.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

namespace mvskel::tracker::detector::cnn {

// A view of the network's output blob: NCHW, batch 1, layout.channels() planes of grid_h x
// grid_w floats, row-major.
struct OpenPoseOutput {
  int channels = 0, grid_h = 0, grid_w = 0;
  const float* data = nullptr;
};

struct OpenPosePerson {
  std::vector<Eigen::Vector2d> uv_in;  // per part of the model: continuous input coordinates
  std::vector<float> part_score;       // per part: its heatmap peak (0 = not found)
  int parts = 0;                       // parts found
  int limbs = 0;                       // connections that joined them (redundant ones included)
  float total_score = 0.0f;            // sum of part peaks and limb scores
  // total / (parts + limbs): the mean of the evidence, in [0, 1]
  float score() const { return parts + limbs > 0 ? total_score / float(parts + limbs) : 0.0f; }
};

// Throws InputError when output.channels is not the model's channel count. People are sorted by
// descending score() (ties: by the order found).
std::vector<OpenPosePerson> decode_openpose(const OpenPoseOutput& output, OpenPoseModel model,
                                            const OpenPoseSettings& params);

}  // namespace mvskel::tracker::detector::cnn
