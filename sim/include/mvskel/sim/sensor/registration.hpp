#pragma once
// Depth -> colour registration, as libfreenect2's Registration::apply produces its "bigdepth":
// each measured depth pixel is unprojected with the depth intrinsics (lens distortion removed),
// moved by T_colour_depth, projected into the colour camera (its distortion applied) and written
// with a z-buffer (the nearer surface wins). Unlike libfreenect2, which writes one colour pixel per
// depth pixel and leaves the gaps, each depth pixel here covers its own footprint (the colour
// pixels whose centres fall inside the projection of its pixel square), so a continuous surface
// registers without gaps and a foreground edge does not grow beyond the depth pixel it came from;
// 1-pixel cracks between footprints of one surface are closed afterwards.
#include <vector>

#include <opencv2/core/mat.hpp>

#include "mvskel/core/rig.hpp"

namespace mvskel::sim::sensor {

class Registration {
 public:
  // Precomputes the per-depth-pixel lookup tables (ray in the colour frame, footprint).
  explicit Registration(const core::KinectCalibration& calib);

  // depth_m: CV_32FC1 at the depth camera's size, metres, 0 / NaN / negative = no data; the
  // calibration's depth_shift_m is added to valid depths first (iai_kinect2's depthShift).
  // registered: CV_32FC1 at the colour camera's size; z of the surface in the COLOUR camera's
  // frame (so unproject(colour, uv, z) gives the colour-frame point), 0 = no depth there.
  void apply(const cv::Mat& depth_m, cv::Mat& registered_depth_m) const;
  cv::Mat apply(const cv::Mat& depth_m) const;

  const core::KinectCalibration& calibration() const { return calib_; }

  // Two registered depths closer than this (relative to depth, plus an absolute floor) are one
  // surface for the crack filling.
  static constexpr float kSameSurfaceRelative = 0.03f;
  static constexpr float kSameSurfaceAbsolute_m = 0.02f;

 private:
  struct PixelLut {
    float ray_x, ray_y, ray_z;          // R_colour_depth * (x_n, y_n, 1), the undistorted depth ray
    float left_px, right_px;            // footprint extent in colour px from the projected centre,
    float up_px, down_px;               // at infinity (scaled per frame for the parallax)
  };
  core::KinectCalibration calib_;
  std::vector<PixelLut> lut_;
  bool colour_distorted_ = false;
};

}  // namespace mvskel::sim::sensor
