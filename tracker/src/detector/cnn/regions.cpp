#include "detector/cnn/regions.hpp"

#include <algorithm>

#include "detector/cnn/letterbox.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector::cnn {

void check_colour(const core::RgbdFrame& frame) {
  const std::string where = "camera '" + frame.camera_name + "' frame " + std::to_string(frame.frame_index);
  if (frame.colour_bgr.empty()) throw core::InputError(where + ": the colour image is empty");
  if (frame.colour_bgr.type() != CV_8UC3)
    throw core::InputError(where + ": the colour image must be CV_8UC3 (BGR), got type " +
                     std::to_string(frame.colour_bgr.type()));
}

template <int N>
std::vector<CnnPerson<N>> detect_in_regions(cv::Size image, const CnnSettings& s, const RunRegion<N>& run) {
  const cv::Rect full(0, 0, image.width, image.height);
  std::vector<CnnPerson<N>> people;
  if (s.tiling == CnnTiling::Tiles2x1) {
    for (const cv::Rect& tile : tiles_2x1(image, s.tile_overlap)) {
      std::vector<CnnPerson<N>> found = run(tile);
      people.insert(people.end(), found.begin(), found.end());
    }
  } else {
    people = run(full);
  }
  if (s.tiling == CnnTiling::PersonCrops) {
    for (CnnPerson<N>& person : people) {
      const cv::Rect2d box = keypoint_box(person);
      if (box.area() <= 0.0) continue;
      const std::vector<CnnPerson<N>> found = run(square_crop(box, s.crop_margin));
      // The crop's best match by overlap (below 0.3 it found someone else) replaces the full-frame
      // result only if the network is surer of it: a tight crop can also lose context.
      const CnnPerson<N>* match = nullptr;
      double best_iou = 0.3;
      for (const CnnPerson<N>& f : found) {
        const double iou = box_iou(box, keypoint_box(f));
        if (iou > best_iou) best_iou = iou, match = &f;
      }
      if (match && match->score > person.score) person = *match;
    }
  }
  people = merge_duplicates(std::move(people), s.duplicate_iou);  // also sorts by score
  return people;
}

template <int N>
std::vector<Skeleton2D> to_skeletons(const std::vector<CnnPerson<N>>& people) {
  std::vector<Skeleton2D> out;
  out.reserve(people.size());
  for (const CnnPerson<N>& p : people) out.push_back(to_skeleton(p));
  return out;
}

template std::vector<Person17> detect_in_regions(cv::Size, const CnnSettings&, const RunRegion<kCocoKeypoints>&);
template std::vector<Person15> detect_in_regions(cv::Size, const CnnSettings&, const RunRegion<core::kNumJoints>&);
template std::vector<Skeleton2D> to_skeletons(const std::vector<Person17>&);
template std::vector<Skeleton2D> to_skeletons(const std::vector<Person15>&);

}  // namespace mvskel::tracker::detector::cnn
