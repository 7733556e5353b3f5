#pragma once
// Putting an image region into a network's fixed input (aspect kept, black bars: "letterbox"),
// and mapping network coordinates back to image pixels. One mechanism for the full frame, tiles
// and person crops.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace mvskel::tracker::detector::cnn {

// Where a region of the image landed in the network input: image pixel (u, v) (pixel centres at
// integers, OpenCV's convention) appears at input continuous coordinate
// offset + (u + 0.5 - origin) * scale.
struct InputWindow {
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();  // top-left corner of the used image part
  Eigen::Vector2d offset_in = Eigen::Vector2d::Zero();  // where that corner is in the input
  Eigen::Vector2d scale = Eigen::Vector2d::Ones();      // input pixels per image pixel
};

// The network input (CV_8UC3, BGR as the frame, input_size) showing `region` of `bgr`, scaled to
// fit and centred; parts of the region outside the image stay black. Downscaling uses INTER_AREA
// (a Kinect frame shrinks 7.5x into 256 px; bilinear would alias).
cv::Mat letterbox(const cv::Mat& bgr, const cv::Rect& region, cv::Size input_size, InputWindow* window);

// A network coordinate in continuous input units (0..size, as the models report them) -> image
// pixel coordinates.
Eigen::Vector2d to_image_px(const InputWindow& window, const Eigen::Vector2d& input_continuous);

// Left and right halves of an image, each extended by overlap * width past the middle.
std::vector<cv::Rect> tiles_2x1(cv::Size image, double overlap);
// A square around `box` grown by `margin` of its larger side on each side.
cv::Rect square_crop(const cv::Rect2d& box, double margin);

}  // namespace mvskel::tracker::detector::cnn
