#pragma once
// iai_kinect2 calibration directories (code-iai/iai_kinect2, kinect2_calibration / kinect2_bridge):
// four OpenCV FileStorage YAML files per Kinect v2 unit,
//   calib_color.yaml  cameraMatrix (3x3), distortionCoefficients (1x5: k1 k2 p1 p2 k3),
//                     rotation (3x3, rectification, identity), projection (4x4)
//   calib_ir.yaml     the same for the IR (= depth) camera
//   calib_pose.yaml   rotation (3x3), translation (3x1, metres), essential, fundamental:
//                     p_colour = R p_ir + t (cv::stereoCalibrate with the IR camera first)
//   calib_depth.yaml  depthShift (millimetres, added to the measured depth by kinect2_bridge)
// Image sizes are not stored in these files; kinect2_calibration works on the full-resolution
// colour image (1920x1080) and the 512x424 IR image, which are the defaults here.
#include <filesystem>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/rig.hpp"

namespace mvskel::core::io {

// The limits a Kinect v2 calibration is held to wherever it comes from (a scene's own values, an
// iai_kinect2 folder, a rig file), so an imported calibration cannot pass what a scene may not say.
struct CalibrationLimits {
  // kinect2_calibration's depthShift is a few centimetres (-2.4 cm for the shipped unit); beyond
  // a metre every registered depth image is wrong (docs/scene-format.md, depth_shift_m).
  static constexpr double kMaxDepthShift_m = 1.0;
  // The colour and IR cameras of one Kinect v2 are 5.2 cm apart.
  static constexpr double kMaxColourDepthBaseline_m = 1.0;
  static constexpr int kMaxImageSide_px = 8192;
  // Brown coefficients of real lenses are below 1 in magnitude; 100 leaves room for odd fits.
  static constexpr double kMaxDistortion = 100.0;
};

struct IaiKinect2ReadOptions {
  // The image sizes the files' intrinsics refer to.
  int colour_width_px = 1920, colour_height_px = 1080;
  int depth_width_px = 512, depth_height_px = 424;
  // QHD540p: the colour camera is handed out at half the calibrated size (960x540 for a Kinect v2),
  // its intrinsics scaled with scale_to_resolution (as kinect2_bridge publishes its `qhd` topics).
  ColourResolution colour_resolution = ColourResolution::Full1080p;
};

// Reads the four files of `dir`. A missing file, a missing or malformed field, a number that is
// not finite, a non-positive focal length, a principal point outside the image, a skewed camera
// matrix, an unsupported distortion model, a rotation that is not one, or a value past
// CalibrationLimits is an InputError naming the file and the field.
KinectCalibration read_iai_kinect2(const std::filesystem::path& dir, const IaiKinect2ReadOptions& options = {});

// Writes the four files into `dir` (created if missing), each atomically (temporary file in the
// same folder, then rename), with the intrinsics as they are in `calib` (write a full-resolution
// calibration to produce files kinect2_bridge reads as its own). essential and fundamental are
// computed from the pose and the intrinsics as cv::stereoCalibrate defines them
// (E = [t]x R, F = K_colour^-T E K_ir^-1 scaled to F(2,2) = 1).
void write_iai_kinect2(const std::filesystem::path& dir, const KinectCalibration& calib);

// The same lens seen at another image size (pixel centres kept: u' = (u + 0.5) s - 0.5). Used for
// the Kinect v2's QHD colour stream. The distortion coefficients act on normalised coordinates
// and do not change.
PinholeCamera scale_to_resolution(const PinholeCamera& camera, int width_px, int height_px);

}  // namespace mvskel::core::io
