#include "detector/cnn/people.hpp"

#include <algorithm>
#include <numeric>

#include "mvskel/core/joints.hpp"

namespace mvskel::tracker::detector::cnn {

template <int N>
cv::Rect2d keypoint_box(const CnnPerson<N>& person) {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int n = 0;
  for (int k = 0; k < N; ++k) {
    if (person.confidence[k] <= 0.0f) continue;
    const Eigen::Vector2d& p = person.uv_px[k];
    if (n == 0) {
      x0 = x1 = p.x();
      y0 = y1 = p.y();
    } else {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    ++n;
  }
  if (n < 2) return {};
  return {x0, y0, x1 - x0, y1 - y0};
}

double box_iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

template <int N>
std::vector<CnnPerson<N>> merge_duplicates(std::vector<CnnPerson<N>> people, double iou) {
  std::vector<int> order(people.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return people[a].score > people[b].score; });
  std::vector<CnnPerson<N>> kept;
  std::vector<cv::Rect2d> kept_boxes;
  for (int i : order) {
    const cv::Rect2d box = keypoint_box(people[i]);
    bool duplicate = false;
    for (const cv::Rect2d& k : kept_boxes) duplicate = duplicate || box_iou(box, k) > iou;
    if (duplicate) continue;
    kept.push_back(people[i]);
    kept_boxes.push_back(box);
  }
  return kept;
}

Skeleton2D to_skeleton(const Person17& person) {
  const core::KeypointSet<2> paper = core::coco17_to_paper15(person.uv_px, person.confidence);
  Skeleton2D s;
  s.uv_px = paper.p;
  s.confidence = paper.confidence;
  s.score = person.score;
  return s;
}

Skeleton2D to_skeleton(const Person15& person) {
  Skeleton2D s;
  s.uv_px = person.uv_px;
  s.confidence = person.confidence;
  s.score = person.score;
  return s;
}

template cv::Rect2d keypoint_box(const Person17&);
template cv::Rect2d keypoint_box(const Person15&);
template std::vector<Person17> merge_duplicates(std::vector<Person17>, double);
template std::vector<Person15> merge_duplicates(std::vector<Person15>, double);

}  // namespace mvskel::tracker::detector::cnn
