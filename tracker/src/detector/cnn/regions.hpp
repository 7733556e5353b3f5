#pragma once
// Which image regions a CNN backend runs on (CnnTiling), and merging what it finds in them.
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "detector/cnn/people.hpp"
#include "mvskel/core/frame.hpp"
#include "mvskel/tracker/detector/cnn/cnn_settings.hpp"

namespace mvskel::tracker::detector::cnn {

// Throws InputError when the frame's colour image is empty or not CV_8UC3.
void check_colour(const core::RgbdFrame& frame);

// Runs the network on one region of the image; returns people in image pixels, already filtered
// by the person threshold.
template <int N>
using RunRegion = std::function<std::vector<CnnPerson<N>>(const cv::Rect& region)>;

// FullFrame: one run. Tiles2x1: both halves, duplicates across the overlap merged. PersonCrops:
// the full frame, then each person replaced by the best match (by keypoint-box overlap) found in a
// square crop around it, if that match has the higher score. The result is sorted by descending score.
template <int N>
std::vector<CnnPerson<N>> detect_in_regions(cv::Size image, const CnnSettings& settings, const RunRegion<N>& run);

template <int N>
std::vector<Skeleton2D> to_skeletons(const std::vector<CnnPerson<N>>& people);

}  // namespace mvskel::tracker::detector::cnn
