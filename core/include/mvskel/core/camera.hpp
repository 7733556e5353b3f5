#pragma once
// Pinhole camera with Brown-Conrady distortion, in OpenCV's convention
// (k1, k2, p1, p2, k3), as iai_kinect2 and libfreenect2 store it.
#include <Eigen/Core>

namespace mvskel::core {

struct BrownDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool is_zero() const { return k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0; }
};

struct PinholeCamera {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  BrownDistortion distortion;

  Eigen::Matrix3d K() const;
  bool contains(const Eigen::Vector2d& uv_px) const;  // inside [0, w) x [0, h)
};

// Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates.
Eigen::Vector2d distort_normalized(const BrownDistortion& d, const Eigen::Vector2d& xy);
// Inverse of distort_normalized by Newton iterations (converges to < 1e-12 on Kinect lenses).
Eigen::Vector2d undistort_normalized(const BrownDistortion& d, const Eigen::Vector2d& xy_distorted);

// Camera-frame point -> pixel (distortion applied). p_camera.z() must be > 0.
Eigen::Vector2d project(const PinholeCamera& cam, const Eigen::Vector3d& p_camera);
// Pixel and metric depth z -> camera-frame point (distortion removed first). This is eq. (4)-(6)
// of the paper, X = (u - cx) Z / fx, Y = (v - cy) Z / fy, on the undistorted pixel.
Eigen::Vector3d unproject(const PinholeCamera& cam, const Eigen::Vector2d& uv_px, double z_m);
// Distorted pixel -> the pixel an ideal (undistorted) camera with the same K would see.
Eigen::Vector2d undistort_pixel(const PinholeCamera& cam, const Eigen::Vector2d& uv_px);
// Ideal pixel -> the pixel the real (distorted) camera sees.
Eigen::Vector2d distort_pixel(const PinholeCamera& cam, const Eigen::Vector2d& uv_ideal_px);

}  // namespace mvskel::core
