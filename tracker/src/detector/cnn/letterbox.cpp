#include "detector/cnn/letterbox.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace mvskel::tracker::detector::cnn {

cv::Mat letterbox(const cv::Mat& bgr, const cv::Rect& region, cv::Size input_size, InputWindow* window) {
  cv::Mat input(input_size, CV_8UC3, cv::Scalar::all(0));
  const double scale = std::min(double(input_size.width) / region.width,
                                double(input_size.height) / region.height);
  // Centre the scaled region, then keep only the part of it that lies in the image.
  const double pad_x = 0.5 * (input_size.width - region.width * scale);
  const double pad_y = 0.5 * (input_size.height - region.height * scale);
  const cv::Rect used = region & cv::Rect(0, 0, bgr.cols, bgr.rows);
  InputWindow w;
  if (used.area() > 0) {
    const int dst_x = std::clamp(int(std::lround(pad_x + (used.x - region.x) * scale)), 0, input_size.width - 1);
    const int dst_y = std::clamp(int(std::lround(pad_y + (used.y - region.y) * scale)), 0, input_size.height - 1);
    const int dst_w = std::clamp(int(std::lround(used.width * scale)), 1, input_size.width - dst_x);
    const int dst_h = std::clamp(int(std::lround(used.height * scale)), 1, input_size.height - dst_y);
    cv::Mat dst = input(cv::Rect(dst_x, dst_y, dst_w, dst_h));
    cv::resize(bgr(used), dst, dst.size(), 0, 0, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
    // The exact scale of the rounded destination, so the mapping back matches cv::resize.
    w.origin_px = {double(used.x), double(used.y)};
    w.offset_in = {double(dst_x), double(dst_y)};
    w.scale = {double(dst_w) / used.width, double(dst_h) / used.height};
  }
  if (window) *window = w;
  return input;
}

Eigen::Vector2d to_image_px(const InputWindow& w, const Eigen::Vector2d& c) {
  // Continuous image coordinate = origin + (c - offset) / scale; pixel centres sit at +0.5.
  return w.origin_px + (c - w.offset_in).cwiseQuotient(w.scale) - Eigen::Vector2d::Constant(0.5);
}

std::vector<cv::Rect> tiles_2x1(cv::Size image, double overlap) {
  const int half = image.width / 2;
  const int extra = int(std::lround(std::clamp(overlap, 0.0, 0.5) * image.width));
  const int left_w = std::min(image.width, half + extra);
  const int right_x = std::max(0, half - extra);
  return {cv::Rect(0, 0, left_w, image.height), cv::Rect(right_x, 0, image.width - right_x, image.height)};
}

cv::Rect square_crop(const cv::Rect2d& box, double margin) {
  const double side = std::max(box.width, box.height) * (1.0 + 2.0 * margin);
  const double cx = box.x + 0.5 * box.width, cy = box.y + 0.5 * box.height;
  const int s = std::max(1, int(std::lround(side)));
  return {int(std::lround(cx - 0.5 * side)), int(std::lround(cy - 0.5 * side)), s, s};
}

}  // namespace mvskel::tracker::detector::cnn
