#pragma once
// What the renderer produces for one camera at one instant, before any sensor effect. The sensor
// model turns it into an RgbdFrame; ground truth uses its label images for visibility.
#include <opencv2/core/mat.hpp>

namespace mvskel::sim::render {

// The depth (IR) camera's view: 512x424 for a Kinect v2, lens distortion applied.
struct DepthView {
  cv::Mat depth_m;        // CV_32FC1, metric z along the depth camera's axis; 0 where nothing was hit
  cv::Mat cos_incidence;  // CV_32FC1, cos of the angle between the surface normal and the viewing ray
  cv::Mat albedo;         // CV_32FC1, surface reflectance in [0, 1] (luminance of its colour)
  cv::Mat instance;       // CV_16UC1, person id + 1, 0 = room / nothing
  cv::Mat part;           // CV_8UC1, sim::BodyPart
};

// The colour camera's view, lens distortion applied.
struct ColourView {
  cv::Mat bgr;            // CV_8UC3, lit and shaded, no sensor noise yet
  cv::Mat depth_m;        // CV_32FC1, z in the colour camera (for visibility tests), 0 = nothing
  cv::Mat instance;       // CV_16UC1, person id + 1, 0 = room / nothing
  cv::Mat part;           // CV_8UC1, sim::BodyPart
};

}  // namespace mvskel::sim::render
