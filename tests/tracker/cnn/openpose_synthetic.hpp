#pragma once
// OpenPose network outputs synthesised from known 2D skeletons, in the network's exact layout
// (openpose_layout: part heatmaps, background, PAF x/y per limb; NCHW, stride 8), as OpenPose's
// training targets are made (Cao et al. 2017, eq. 7-9): a Gaussian (sigma 7 input px, OpenPose's
// training sigma) per part, the max over people; the limb's unit vector on the cells within
// `limb_half_width_px` of the limb segment, averaged where people's limbs of the same type overlap;
// background = 1 - max of the part heatmaps. Shared by tests/cnn and tests/bench/cnn.cpp.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "detector/cnn/openpose_decode.hpp"
#include "detector/cnn/openpose_layout.hpp"

namespace mvskel::tracker::detector::cnn::test {

// One person: per part of the model, its continuous input coordinates, or nullopt (absent).
using OpenPoseTruth = std::vector<std::optional<Eigen::Vector2d>>;

// A standing person facing the camera in BODY_25 order, `height_px` tall from the top of the
// head, nose column `x`; `mirrored` (seen from the back) puts the left side at -x.
inline OpenPoseTruth standing_body25(double x, double top, double height_px, bool mirrored = false) {
  // (x, y) per BODY_25 part in units of the height, x > 0 = the person's left seen from the front.
  static const double kShape[25][2] = {
      {0, 0.06},      {0, 0.15},       {-0.11, 0.16},  {-0.14, 0.32},  {-0.15, 0.46}, {0.11, 0.16},  {0.14, 0.32},
      {0.15, 0.46},   {0, 0.50},       {-0.06, 0.50},  {-0.07, 0.72},  {-0.07, 0.93}, {0.06, 0.50},  {0.07, 0.72},
      {0.07, 0.93},   {-0.035, 0.045}, {0.035, 0.045}, {-0.06, 0.06},  {0.06, 0.06},  {0.10, 0.985}, {0.13, 0.98},
      {0.06, 0.965},  {-0.10, 0.985},  {-0.13, 0.98},  {-0.06, 0.965}};
  OpenPoseTruth t(25);
  const double side = mirrored ? -1.0 : 1.0;
  for (int p = 0; p < 25; ++p) t[p] = Eigen::Vector2d(x + side * kShape[p][0] * height_px, top + kShape[p][1] * height_px);
  return t;
}

// The same person in COCO-18 order (BODY_25 without MidHip and the feet).
inline OpenPoseTruth to_coco18(const OpenPoseTruth& b) {
  static const int kFromBody25[18] = {0, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};
  OpenPoseTruth t(18);
  for (int p = 0; p < 18; ++p) t[p] = b[kFromBody25[p]];
  return t;
}

struct SyntheticOpenPose {
  int grid_w = 82, grid_h = 46;  // 656x368 input at stride 8
  double sigma_px = 7.0;
  double limb_half_width_px = 8.0;
  std::vector<float> data;
  int channels = 0;

  cnn::OpenPoseOutput view() const { return {channels, grid_h, grid_w, data.data()}; }

  // people: the skeletons; lone_peaks: (part, position, value) heatmap peaks belonging to nobody.
  void make(OpenPoseModel model, const std::vector<OpenPoseTruth>& people,
            const std::vector<std::tuple<int, Eigen::Vector2d, float>>& lone_peaks = {}) {
    const cnn::OpenPoseLayout& L = cnn::openpose_layout(model);
    channels = L.channels();
    const int plane = grid_w * grid_h;
    data.assign(std::size_t(channels) * plane, 0.0f);
    const auto centre = [&](int x, int y) {
      return Eigen::Vector2d((x + 0.5) * L.stride, (y + 0.5) * L.stride);
    };
    const auto splat = [&](int part, const Eigen::Vector2d& at, float peak) {
      for (int y = 0; y < grid_h; ++y)
        for (int x = 0; x < grid_w; ++x) {
          const double d2 = (centre(x, y) - at).squaredNorm();
          float& v = data[std::size_t(part) * plane + y * grid_w + x];
          v = std::max(v, float(peak * std::exp(-d2 / (2 * sigma_px * sigma_px))));
        }
    };
    for (const OpenPoseTruth& person : people)
      for (int p = 0; p < L.parts; ++p)
        if (person[p]) splat(p, *person[p], 1.0f);
    for (const auto& [part, at, value] : lone_peaks) splat(part, at, value);
    for (int i = 0; i < plane; ++i) {
      float m = 0;
      for (int p = 0; p < L.parts; ++p) m = std::max(m, data[std::size_t(p) * plane + i]);
      data[std::size_t(L.parts) * plane + i] = 1.0f - m;
    }
    for (std::size_t l = 0; l < L.limbs.size(); ++l) {
      std::vector<Eigen::Vector2d> sum(plane, Eigen::Vector2d::Zero());
      std::vector<int> count(plane, 0);
      for (const OpenPoseTruth& person : people) {
        const auto& a = person[L.limbs[l].first];
        const auto& b = person[L.limbs[l].second];
        if (!a || !b) continue;
        const Eigen::Vector2d d = *b - *a;
        const double len = d.norm();
        const Eigen::Vector2d u = d / len;
        for (int y = 0; y < grid_h; ++y)
          for (int x = 0; x < grid_w; ++x) {
            const Eigen::Vector2d q = centre(x, y) - *a;
            const double along = q.dot(u), across = std::abs(q.x() * u.y() - q.y() * u.x());
            if (along < 0 || along > len || across > limb_half_width_px) continue;
            sum[y * grid_w + x] += u;
            ++count[y * grid_w + x];
          }
      }
      float* px = &data[std::size_t(L.first_paf_channel() + L.paf_x_y[l].first) * plane];
      float* py = &data[std::size_t(L.first_paf_channel() + L.paf_x_y[l].second) * plane];
      for (int i = 0; i < plane; ++i)
        if (count[i] > 0) {
          px[i] = float(sum[i].x() / count[i]);
          py[i] = float(sum[i].y() / count[i]);
        }
    }
  }
};

}  // namespace mvskel::tracker::detector::cnn::test
