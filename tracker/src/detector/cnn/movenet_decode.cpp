#include "detector/cnn/movenet_decode.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mvskel::tracker::detector::cnn {
namespace {

constexpr int kK = 17;

struct Centre {
  int y = 0, x = 0;
  float score = 0.0f;
};

// Step 1: centres that are their 5x5 neighbourhood's maximum (TF MaxPool SAME pads with -inf, so
// the window is clipped at the borders), the best max_people of them.
std::vector<Centre> centre_peaks(const MoveNetHeads& h, const MoveNetDecodeParams& p) {
  const int H = h.grid_h, W = h.grid_w, r = p.nms_window / 2;
  std::vector<float> kept(static_cast<size_t>(H) * W);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      float m = -INFINITY;
      for (int yy = std::max(0, y - r); yy <= std::min(H - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(W - 1, x + r); ++xx)
          m = std::max(m, h.center[yy * W + xx]);
      const float c = h.center[y * W + x];
      kept[y * W + x] = std::fabs(c - m) < p.nms_tolerance ? c : 0.0f;
    }
  }
  std::vector<int> order(kept.size());
  std::iota(order.begin(), order.end(), 0);
  const int k = std::min<int>(p.max_people, static_cast<int>(order.size()));
  // TopKV2(sorted): descending value, equal values by ascending index.
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    return kept[a] > kept[b] || (kept[a] == kept[b] && a < b);
  });
  std::vector<Centre> out;
  for (int i = 0; i < k; ++i) out.push_back({order[i] / W, order[i] % W, kept[order[i]]});
  return out;
}

struct Box {
  float ymin, xmin, ymax, xmax;  // grid cells
};

}  // namespace

std::vector<MoveNetPerson> decode_movenet(const MoveNetHeads& h, const MoveNetDecodeParams& p) {
  if (h.grid_h <= 0 || h.grid_w <= 0 || !h.center || !h.heatmap || !h.regression || !h.offset ||
      !h.box_offset || !h.box_scale)
    throw std::invalid_argument("decode_movenet: incomplete heads");
  const int H = h.grid_h, W = h.grid_w;
  const size_t plane = static_cast<size_t>(H) * W;
  const auto at = [&](const float* base, int ch, int y, int x) { return base[ch * plane + y * W + x]; };

  const std::vector<Centre> centres = centre_peaks(h, p);
  const int n = static_cast<int>(centres.size());
  std::vector<Box> boxes(n);
  std::vector<std::array<float, 2 * kK>> regressed(n);  // (ry, rx) per keypoint
  for (int i = 0; i < n; ++i) {
    const Centre& c = centres[i];
    const float cy = static_cast<float>(c.y), cx = static_cast<float>(c.x);
    const float oy = at(h.box_offset, 0, c.y, c.x), ox = at(h.box_offset, 1, c.y, c.x);
    const float sy = std::max(at(h.box_scale, 0, c.y, c.x), 0.0f) * 0.5f;
    const float sx = std::max(at(h.box_scale, 1, c.y, c.x), 0.0f) * 0.5f;
    boxes[i] = {std::clamp(cy + oy - sy, 0.0f, float(H)), std::clamp(cx + ox - sx, 0.0f, float(W)),
                std::clamp(cy + oy + sy, 0.0f, float(H)), std::clamp(cx + ox + sx, 0.0f, float(W))};
    for (int k = 0; k < kK; ++k) {
      regressed[i][2 * k] = cy + at(h.regression, 2 * k, c.y, c.x);
      regressed[i][2 * k + 1] = cx + at(h.regression, 2 * k + 1, c.y, c.x);
    }
  }
  const float divisor = static_cast<float>(std::min(H, W)) * p.distance_scale;
  const auto inside = [&](const Box& b, int y, int x) {
    return float(y) >= b.ymin && float(y) < b.ymax && float(x) >= b.xmin && float(x) < b.xmax;
  };
  // The weighted heatmap of person i's keypoint k at (y, x); 0 outside the person's box.
  const auto weighted = [&](int i, int k, int y, int x) {
    if (!inside(boxes[i], y, x)) return 0.0f;
    const float dy = float(y) - regressed[i][2 * k], dx = float(x) - regressed[i][2 * k + 1];
    return at(h.heatmap, k, y, x) * std::exp(-(dy * dy + dx * dx) / divisor);
  };

  std::vector<MoveNetPerson> people(n);
  for (int i = 0; i < n; ++i) {
    MoveNetPerson& person = people[i];
    person.centre_score = centres[i].score;
    const Box& b = boxes[i];
    float kept_sum = 0.0f;
    int kept_count = 0;
    for (int k = 0; k < kK; ++k) {
      // ArgMax over the whole grid in row-major order (first maximum wins); cells outside the
      // box weigh 0, so only the box is scanned, starting from the graph's default cell 0.
      int best_y = 0, best_x = 0;
      float best = 0.0f;
      const int y0 = std::max(0, int(std::ceil(b.ymin))), y1 = std::min(H, int(std::ceil(b.ymax)));
      const int x0 = std::max(0, int(std::ceil(b.xmin))), x1 = std::min(W, int(std::ceil(b.xmax)));
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
          const float v = weighted(i, k, y, x);
          if (v > best) best = v, best_y = y, best_x = x;
        }
      }
      float score = 0.0f;  // the graph's Max over the person axis at the chosen cell
      for (int j = 0; j < n; ++j) score = std::max(score, weighted(j, k, best_y, best_x));
      person.y[k] = (float(best_y) + at(h.offset, 2 * k, best_y, best_x)) / float(H);
      person.x[k] = (float(best_x) + at(h.offset, 2 * k + 1, best_y, best_x)) / float(W);
      person.keypoint_score[k] = score;  // the graph outputs it unthresholded
      if (score > p.keypoint_threshold) kept_sum += centres[i].score * score, ++kept_count;
    }
    person.score = (1.0f / float(std::max(kept_count, 1))) * kept_sum;  // Reciprocal, then Mul
    person.box = {std::clamp(b.ymin / float(H), 0.0f, 1.0f), std::clamp(b.xmin / float(W), 0.0f, 1.0f),
                  std::clamp(b.ymax / float(H), 0.0f, 1.0f), std::clamp(b.xmax / float(W), 0.0f, 1.0f)};
  }
  return people;
}

}  // namespace mvskel::tracker::detector::cnn
