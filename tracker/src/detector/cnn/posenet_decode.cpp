#include "detector/cnn/posenet_decode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace mvskel::tracker::detector::cnn {
namespace {

// PoseNet's part tree over COCO-17 indices (parent, child), in the order of its displacement
// channels: nose-eyes-ears, then each arm and leg from the nose through the shoulder.
constexpr int kEdges = 16;
constexpr std::array<std::array<int, 2>, kEdges> kTree = {{
    {0, 1}, {1, 3}, {0, 2}, {2, 4}, {0, 5}, {5, 7}, {7, 9}, {5, 11},
    {11, 13}, {13, 15}, {0, 6}, {6, 8}, {8, 10}, {6, 12}, {12, 14}, {14, 16}}};

struct Part {
  float score;
  int y, x, k;
};

class Decoder {
 public:
  Decoder(const PoseNetHeads& h, const PoseNetDecodeParams& p) : h_(h), p_(p) {
    plane_ = static_cast<size_t>(h.grid_h) * h.grid_w;
    scores_.resize(plane_ * kCocoKeypoints);
    for (size_t i = 0; i < scores_.size(); ++i) scores_[i] = 1.0f / (1.0f + std::exp(-h.heatmap[i]));
  }

  std::vector<Person17> run() {
    std::vector<Person17> people;
    for (const Part& root : candidate_roots()) {
      if (static_cast<int>(people.size()) >= p_.max_people) break;
      const Eigen::Vector2d root_px = cell_point(root.y, root.x, root.k);
      if (near_existing(people, root_px, root.k)) continue;
      Person17 person = decode_from(root, root_px);
      double sum = 0.0;
      for (int k = 0; k < kCocoKeypoints; ++k)
        if (!near_existing(people, person.uv_px[k], k)) sum += person.confidence[k];
      person.score = static_cast<float>(sum / kCocoKeypoints);
      people.push_back(person);
    }
    return people;
  }

 private:
  float score(int k, int y, int x) const { return scores_[k * plane_ + y * h_.grid_w + x]; }
  float plane(const float* base, int ch, int y, int x) const { return base[ch * plane_ + y * h_.grid_w + x]; }

  std::vector<Part> candidate_roots() const {
    std::vector<Part> parts;
    const int r = p_.local_max_radius;
    for (int k = 0; k < kCocoKeypoints; ++k) {
      for (int y = 0; y < h_.grid_h; ++y) {
        for (int x = 0; x < h_.grid_w; ++x) {
          const float s = score(k, y, x);
          if (s < p_.part_threshold) continue;
          bool is_max = true;
          for (int yy = std::max(0, y - r); yy <= std::min(h_.grid_h - 1, y + r) && is_max; ++yy)
            for (int xx = std::max(0, x - r); xx <= std::min(h_.grid_w - 1, x + r); ++xx)
              if (score(k, yy, xx) > s) { is_max = false; break; }
          if (is_max) parts.push_back({s, y, x, k});
        }
      }
    }
    std::stable_sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.score > b.score; });
    return parts;
  }

  Eigen::Vector2d cell_point(int y, int x, int k) const {
    return {double(x) * h_.output_stride + plane(h_.offset, kCocoKeypoints + k, y, x),
            double(y) * h_.output_stride + plane(h_.offset, k, y, x)};
  }

  // The grid cell nearest an input point, clamped to the grid.
  std::array<int, 2> cell_near(const Eigen::Vector2d& p) const {
    const int y = std::clamp(int(std::lround(p.y() / h_.output_stride)), 0, h_.grid_h - 1);
    const int x = std::clamp(int(std::lround(p.x() / h_.output_stride)), 0, h_.grid_w - 1);
    return {y, x};
  }

  bool near_existing(const std::vector<Person17>& people, const Eigen::Vector2d& p, int k) const {
    const double r2 = p_.nms_radius_px * p_.nms_radius_px;
    for (const Person17& q : people)
      if ((q.uv_px[k] - p).squaredNorm() <= r2) return true;
    return false;
  }

  // One step along an edge: displace the source, then refine on the target keypoint's offsets.
  void traverse(Person17& person, int edge, int source, int target, const float* displacement) const {
    const auto [sy, sx] = cell_near(person.uv_px[source]);
    Eigen::Vector2d p = person.uv_px[source] +
                        Eigen::Vector2d(plane(displacement, kEdges + edge, sy, sx), plane(displacement, edge, sy, sx));
    for (int i = 0; i < p_.refine_steps; ++i) {
      const auto [ty, tx] = cell_near(p);
      p = cell_point(ty, tx, target);
    }
    const auto [ty, tx] = cell_near(p);
    person.uv_px[target] = p;
    person.confidence[target] = score(target, ty, tx);
  }

  Person17 decode_from(const Part& root, const Eigen::Vector2d& root_px) const {
    Person17 person;
    std::array<bool, kCocoKeypoints> known{};
    person.uv_px[root.k] = root_px;
    person.confidence[root.k] = root.score;
    known[root.k] = true;
    for (int e = kEdges - 1; e >= 0; --e) {  // towards the root of the tree (child -> parent)
      const int parent = kTree[e][0], child = kTree[e][1];
      if (known[child] && !known[parent]) traverse(person, e, child, parent, h_.displacement_bwd), known[parent] = true;
    }
    for (int e = 0; e < kEdges; ++e) {  // away from it (parent -> child)
      const int parent = kTree[e][0], child = kTree[e][1];
      if (known[parent] && !known[child]) traverse(person, e, parent, child, h_.displacement_fwd), known[child] = true;
    }
    return person;
  }

  const PoseNetHeads& h_;
  const PoseNetDecodeParams& p_;
  size_t plane_ = 0;
  std::vector<float> scores_;
};

}  // namespace

std::vector<Person17> decode_posenet(const PoseNetHeads& heads, const PoseNetDecodeParams& params) {
  if (heads.grid_h <= 0 || heads.grid_w <= 0 || !heads.heatmap || !heads.offset || !heads.displacement_fwd ||
      !heads.displacement_bwd || heads.output_stride <= 0)
    throw std::invalid_argument("decode_posenet: incomplete heads");
  return Decoder(heads, params).run();
}

}  // namespace mvskel::tracker::detector::cnn
