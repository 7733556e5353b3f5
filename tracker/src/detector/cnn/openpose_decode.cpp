#include "detector/cnn/openpose_decode.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector::cnn {
namespace {

// OpenPose keeps at most this many peaks per part (POSE_MAX_PEOPLE).
constexpr int kMaxPeaksPerPart = 96;

struct Peak {
  Eigen::Vector2d uv_in;  // continuous input coordinates
  float score = 0.0f;
};

const float* plane(const OpenPoseOutput& out, int channel) {
  return out.data + std::size_t(channel) * std::size_t(out.grid_h) * std::size_t(out.grid_w);
}

// The cells of `low` whose upsampled neighbourhood can exceed `threshold`, as one box grown by a
// margin; empty when none. Bicubic weights (OpenCV's a = -0.75) sum to at most 1.375 in absolute
// value per axis, so an upsampled value is at most 1.375^2 < 2 times the largest |cell| of its
// 4x4 support: cells at or below threshold / 2 cannot make a peak. The margin (5 cells) covers the
// support (2), the peak's neighbours and refinement window (< 1) and keeps the box's own border
// handling 2 cells away from anything scanned, so the result equals upsampling the whole plane.
cv::Rect active_cells(const cv::Mat& low, float threshold) {
  int x0 = low.cols, y0 = low.rows, x1 = -1, y1 = -1;
  for (int y = 0; y < low.rows; ++y) {
    const float* row = low.ptr<float>(y);
    for (int x = 0; x < low.cols; ++x)
      if (std::abs(row[x]) > 0.5f * threshold) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  }
  if (x1 < 0) return {};
  constexpr int kMargin = 5;
  return cv::Rect(cv::Point(x0 - kMargin, y0 - kMargin), cv::Point(x1 + kMargin + 1, y1 + kMargin + 1)) &
         cv::Rect(0, 0, low.cols, low.rows);
}

// Step 1-2: upsample one part heatmap (the box that can hold peaks), find its maxima above the
// threshold, refine them.
std::vector<Peak> find_peaks(const OpenPoseOutput& out, int channel, const OpenPoseSettings& p, int stride) {
  const cv::Mat low(out.grid_h, out.grid_w, CV_32F, const_cast<float*>(plane(out, channel)));
  const cv::Rect box = active_cells(low, p.peak_threshold);
  if (box.empty()) return {};
  cv::Mat map;
  if (p.upsample > 1)
    cv::resize(low(box), map, box.size() * p.upsample, 0, 0, cv::INTER_CUBIC);
  else
    map = low(box);
  const int w = map.cols, h = map.rows;
  const int ox = box.x * p.upsample, oy = box.y * p.upsample;  // `map`'s origin in the upsampled plane
  // OpenPose's 7x7 refinement window at the input resolution, scaled with the map.
  const int r = std::max(1, int(std::lround(3.0 * p.upsample / stride)));
  const double to_input = double(stride) / p.upsample;
  std::vector<Peak> peaks;
  for (int y = 0; y < h; ++y) {
    const float* row = map.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const float v = row[x];
      if (v <= p.peak_threshold) continue;
      // A maximum of its 3x3 neighbourhood; on a plateau the first pixel in scan order wins
      // (strictly above the neighbours before it, at least equal to the ones after).
      bool is_max = true;
      for (int dy = -1; dy <= 1 && is_max; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        const float* nrow = map.ptr<float>(yy);
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx;
          if ((dx == 0 && dy == 0) || xx < 0 || xx >= w) continue;
          const bool before = dy < 0 || (dy == 0 && dx < 0);
          if (before ? !(v > nrow[xx]) : !(v >= nrow[xx])) {
            is_max = false;
            break;
          }
        }
      }
      if (!is_max) continue;
      double sx = 0, sy = 0, sw = 0;
      for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy) {
        const float* nrow = map.ptr<float>(yy);
        for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) {
          if (nrow[xx] <= 0.0f) continue;
          sx += (xx + ox) * double(nrow[xx]);
          sy += (yy + oy) * double(nrow[xx]);
          sw += nrow[xx];
        }
      }
      // Pixel index + 0.5 = continuous coordinate of the upsampled plane; then input pixels.
      peaks.push_back({Eigen::Vector2d(sx / sw + 0.5, sy / sw + 0.5) * to_input, v});
    }
  }
  if (int(peaks.size()) > kMaxPeaksPerPart) {
    std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.score > b.score; });
    peaks.resize(kMaxPeaksPerPart);
  }
  return peaks;
}

// Bilinear sample of a stride-8 plane at continuous input coordinates (cell centres at
// stride * (i + 0.5)), clamped to the grid.
float sample(const float* map, int w, int h, const Eigen::Vector2d& uv_in, int stride) {
  const double gx = std::clamp(uv_in.x() / stride - 0.5, 0.0, double(w - 1));
  const double gy = std::clamp(uv_in.y() / stride - 0.5, 0.0, double(h - 1));
  const int x0 = std::min(int(gx), w - 1), y0 = std::min(int(gy), h - 1);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = gx - x0, fy = gy - y0;
  const double top = map[y0 * w + x0] * (1 - fx) + map[y0 * w + x1] * fx;
  const double bottom = map[y1 * w + x0] * (1 - fx) + map[y1 * w + x1] * fx;
  return float(top * (1 - fy) + bottom * fy);
}

// Step 3: the line integral of the limb's PAF from a to b (eq. 10), 0 when not a candidate.
float limb_score(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const float* paf_x, const float* paf_y,
                 const OpenPoseOutput& out, const OpenPoseSettings& p, int stride) {
  const Eigen::Vector2d d = b - a;
  const double norm = d.norm();
  if (norm < 1e-6) return 0.0f;  // coincident peaks are never connected (as OpenPose)
  const Eigen::Vector2d unit = d / norm;
  const int n = std::clamp(int(std::lround(std::sqrt(5.0 * d.cwiseAbs().maxCoeff()))), 5, 25);
  double sum = 0;
  int count = 0;
  for (int m = 0; m < n; ++m) {
    const Eigen::Vector2d q = a + d * ((m + 0.5) / n);  // uniform samples, centred on the segment
    const double s = unit.x() * sample(paf_x, out.grid_w, out.grid_h, q, stride) +
                     unit.y() * sample(paf_y, out.grid_w, out.grid_h, q, stride);
    if (s > p.paf_threshold) {
      sum += s;
      ++count;
    }
  }
  if (count == 0 || double(count) / n <= p.paf_min_above) return 0.0f;
  return float(sum / count);
}

struct Connection {
  int a = 0, b = 0;  // peak indices
  float score = 0.0f;
};

// Step 4: greedy maximum-weight matching of one limb type's candidates.
std::vector<Connection> match_limb(const std::vector<Peak>& pa, const std::vector<Peak>& pb, const float* paf_x,
                                   const float* paf_y, const OpenPoseOutput& out, const OpenPoseSettings& p,
                                   int stride) {
  std::vector<Connection> candidates;
  for (int i = 0; i < int(pa.size()); ++i)
    for (int j = 0; j < int(pb.size()); ++j)
      if (const float s = limb_score(pa[i].uv_in, pb[j].uv_in, paf_x, paf_y, out, p, stride); s > 1e-6f)
        candidates.push_back({i, j, s});
  std::sort(candidates.begin(), candidates.end(), [](const Connection& x, const Connection& y) {
    return std::tie(y.score, x.a, x.b) < std::tie(x.score, y.a, y.b);  // score descending, then indices
  });
  std::vector<char> used_a(pa.size(), 0), used_b(pb.size(), 0);
  std::vector<Connection> chosen;
  const std::size_t most = std::min(pa.size(), pb.size());
  for (const Connection& c : candidates) {
    if (used_a[c.a] || used_b[c.b]) continue;
    used_a[c.a] = used_b[c.b] = 1;
    chosen.push_back(c);
    if (chosen.size() == most) break;
  }
  return chosen;
}

struct Group {
  std::vector<int> peak;  // per part: peak index or -1
  int parts = 0, limbs = 0;
  double total = 0;
  bool alive = true;
};

}  // namespace

std::vector<OpenPosePerson> decode_openpose(const OpenPoseOutput& out, OpenPoseModel model, const OpenPoseSettings& p) {
  const OpenPoseLayout& layout = openpose_layout(model);
  if (out.channels != layout.channels())
    throw core::InputError("the OpenPose network outputs " + std::to_string(out.channels) + " channels, but " +
                     (model == OpenPoseModel::Body25 ? "body_25" : "coco") + " has " +
                     std::to_string(layout.channels()) + " (" + std::to_string(layout.parts + 1) + " heatmaps + " +
                     std::to_string(2 * layout.limbs.size()) + " PAF channels): is detector.cnn.openpose.model right?");
  if (out.grid_w <= 0 || out.grid_h <= 0 || !out.data) return {};
  const int stride = layout.stride;

  std::vector<std::vector<Peak>> peaks(layout.parts);
  for (int part = 0; part < layout.parts; ++part) peaks[part] = find_peaks(out, part, p, stride);

  std::vector<Group> groups;
  // assigned[part][peak]: the group holding that peak, or -1.
  std::vector<std::vector<int>> assigned(layout.parts);
  for (int part = 0; part < layout.parts; ++part) assigned[part].assign(peaks[part].size(), -1);

  for (std::size_t l = 0; l < layout.limbs.size(); ++l) {
    const auto [A, B] = layout.limbs[l];
    if (peaks[A].empty() || peaks[B].empty()) continue;
    const float* paf_x = plane(out, layout.first_paf_channel() + layout.paf_x_y[l].first);
    const float* paf_y = plane(out, layout.first_paf_channel() + layout.paf_x_y[l].second);
    for (const Connection& c : match_limb(peaks[A], peaks[B], paf_x, paf_y, out, p, stride)) {
      int& ga = assigned[A][c.a];
      int& gb = assigned[B][c.b];
      if (ga < 0 && gb < 0) {
        Group g;
        g.peak.assign(layout.parts, -1);
        g.peak[A] = c.a;
        g.peak[B] = c.b;
        g.parts = 2;
        g.limbs = 1;
        g.total = double(peaks[A][c.a].score) + peaks[B][c.b].score + c.score;
        ga = gb = int(groups.size());
        groups.push_back(std::move(g));
      } else if (ga >= 0 && gb >= 0) {
        if (ga == gb) {  // a redundant limb (e.g. ear-shoulder) inside one person
          groups[ga].total += c.score;
          ++groups[ga].limbs;
          continue;
        }
        Group& keep = groups[std::min(ga, gb)];
        Group& drop = groups[std::max(ga, gb)];
        bool overlap = false;
        for (int part = 0; part < layout.parts; ++part) overlap = overlap || (keep.peak[part] >= 0 && drop.peak[part] >= 0);
        if (overlap) continue;  // two people that both hold the same part type: not one person
        const int keep_index = std::min(ga, gb);
        for (int part = 0; part < layout.parts; ++part)
          if (drop.peak[part] >= 0) {
            keep.peak[part] = drop.peak[part];
            assigned[part][drop.peak[part]] = keep_index;
          }
        keep.parts += drop.parts;
        keep.limbs += drop.limbs + 1;
        keep.total += drop.total + c.score;
        drop.alive = false;
      } else {
        const bool a_known = ga >= 0;
        Group& g = groups[a_known ? ga : gb];
        const int part = a_known ? B : A;
        const int peak = a_known ? c.b : c.a;
        if (g.peak[part] >= 0) continue;  // it has that part already, from a better connection
        g.peak[part] = peak;
        ++g.parts;
        ++g.limbs;
        g.total += double(peaks[part][peak].score) + c.score;
        (a_known ? gb : ga) = a_known ? ga : gb;
      }
    }
  }

  std::vector<OpenPosePerson> people;
  for (const Group& g : groups) {
    if (!g.alive || g.parts < p.min_parts || g.total / g.parts < p.min_person_score) continue;
    OpenPosePerson person;
    person.uv_in.assign(layout.parts, Eigen::Vector2d::Zero());
    person.part_score.assign(layout.parts, 0.0f);
    for (int part = 0; part < layout.parts; ++part) {
      if (g.peak[part] < 0) continue;
      person.uv_in[part] = peaks[part][g.peak[part]].uv_in;
      person.part_score[part] = peaks[part][g.peak[part]].score;
    }
    person.parts = g.parts;
    person.limbs = g.limbs;
    person.total_score = float(g.total);
    people.push_back(std::move(person));
  }
  std::stable_sort(people.begin(), people.end(),
                   [](const OpenPosePerson& a, const OpenPosePerson& b) { return a.score() > b.score(); });
  return people;
}

}  // namespace mvskel::tracker::detector::cnn
