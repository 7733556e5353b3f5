#include "mvskel/core/rig.hpp"

namespace mvskel::core {

std::optional<int> CameraRig::find(const std::string& name) const {
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

KinectCalibration kinect_v2_preset(ColourResolution resolution) {
  KinectCalibration c;
  // Colour 1920x1080, fx = fy = 1081.37, c = (959.5, 539.5): the widely copied Kinect v2 defaults
  // (shared/notes/kinect-v2.md). QHD 960x540 is the same lens at half scale, as iai_kinect2 publishes it.
  c.colour = {1920, 1080, 1081.37, 1081.37, 959.5, 539.5, {}};
  if (resolution == ColourResolution::QHD540p) {
    // Pixel centres: x_half = (x_full + 0.5) / 2 - 0.5.
    c.colour = {960, 540, 1081.37 / 2, 1081.37 / 2, (959.5 + 0.5) / 2 - 0.5, (539.5 + 0.5) / 2 - 0.5, {}};
  }
  // Depth 512x424, fx = fy = 365.456, c = (254.878, 205.395), k1 0.0905, k2 -0.2682, k3 0.0951.
  c.depth = {512, 424, 365.456, 365.456, 254.878, 205.395, {0.0905, -0.2682, 0.0, 0.0, 0.0951}};
  // IR -> colour translation (-0.0503, 0.0007, -0.0074) m, iai_kinect2 calib_pose.yaml; rotation ~ I.
  c.T_colour_depth = Isometry3::Identity();
  c.T_colour_depth.translation() = Eigen::Vector3d(-0.0503, 0.0007, -0.0074);
  c.depth_shift_m = 0.0;
  return c;
}

}  // namespace mvskel::core
