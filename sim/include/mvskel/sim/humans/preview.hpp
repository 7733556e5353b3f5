#pragma once
// A look at people without the real renderer (for `mvskel pose --image` and tests).
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "mvskel/sim/humans/human.hpp"

namespace mvskel::sim::humans {

// Draws the posed meshes of `people` at scene time t from a pinhole camera at `eye_m` looking at
// `target_m` (CPU z-buffer, Lambert shading of the vertex colours, floor grid), with the GT
// joints overlaid as dots and the 15-joint skeleton as lines. BGR, CV_8UC3.
cv::Mat preview_image(const std::vector<Human>& people, double t_s, const Eigen::Vector3d& eye_m,
                      const Eigen::Vector3d& target_m, int width_px = 640, int height_px = 480,
                      double hfov_deg = 60.0);

}  // namespace mvskel::sim::humans
