#include "mvskel/core/io/iai_kinect2.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/persistence.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/core/transform.hpp"
#include "io/opencv_yaml.hpp"

namespace mvskel::core::io {
namespace {

// A number in a message: "1e+300", "-23.75", "nan".
std::string number_text(double x) {
  if (std::isnan(x)) return "nan";  // printf may write "-nan"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// One read calibration file; every failure names the file, the line and the field. Fields other
// than those mvskel reads are left alone (iai_kinect2's tools may add some), duplicates are not.
class CalibFile {
 public:
  explicit CalibFile(std::filesystem::path path) : path_(std::move(path)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec))
      throw InputError({path_.string()}, "missing calibration file (an iai_kinect2 directory holds calib_color.yaml, "
                                         "calib_ir.yaml, calib_pose.yaml and calib_depth.yaml)");
    root_ = load_opencv_yaml(path_);
    std::vector<std::string> keys;
    for (const auto& kv : root_.node())
      if (kv.first.IsScalar()) keys.push_back(kv.first.Scalar());
    fields_.emplace(root_, std::move(keys));
  }

  // The top-level `name`; a missing one is an InputError at the file's mapping.
  yaml::Value field(const std::string& name) const {
    if (!fields_->has(name)) root_.fail("field '" + name + "' is missing");
    return fields_->get(name);
  }

  [[noreturn]] void fail(const std::string& name, const std::string& message) const { field(name).fail(message); }

  Eigen::MatrixXd matrix(const std::string& name) const { return opencv_matrix(field(name)); }

  Eigen::MatrixXd matrix(const std::string& name, int rows, int cols) const {
    const Eigen::MatrixXd m = matrix(name);
    if (m.rows() != rows || m.cols() != cols)
      fail(name, "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix, got " +
                     std::to_string(m.rows()) + "x" + std::to_string(m.cols()));
    return m;
  }

  double number(const std::string& name) const { return field(name).as_number(); }

 private:
  std::filesystem::path path_;
  yaml::Value root_;
  mutable std::optional<yaml::MapReader> fields_;  // get() records what was read
};

PinholeCamera read_camera(const std::filesystem::path& path, int width_px, int height_px) {
  const CalibFile f(path);
  const Eigen::MatrixXd K = f.matrix("cameraMatrix", 3, 3);
  PinholeCamera cam;
  cam.width_px = width_px;
  cam.height_px = height_px;
  cam.fx_px = K(0, 0);
  cam.fy_px = K(1, 1);
  cam.cx_px = K(0, 2);
  cam.cy_px = K(1, 2);
  if (!(cam.fx_px > 0) || !(cam.fy_px > 0)) f.fail("cameraMatrix", "focal lengths must be > 0");
  // As a scene's own intrinsics (docs/scene-format.md): the principal point lies in the image.
  if (!(cam.cx_px >= 0 && cam.cx_px < width_px) || !(cam.cy_px >= 0 && cam.cy_px < height_px))
    f.fail("cameraMatrix", "principal point (" + number_text(cam.cx_px) + ", " + number_text(cam.cy_px) +
                               ") is outside the " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                               " image the file is for");
  if (K(0, 1) != 0 || K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 ||
      K(2, 2) != 1)
    f.fail("cameraMatrix", "expected [fx 0 cx; 0 fy cy; 0 0 1] (skew is not supported)");

  const Eigen::MatrixXd D = f.matrix("distortionCoefficients");
  if (D.rows() != 1 && D.cols() != 1) f.fail("distortionCoefficients", "expected a 1xN or Nx1 matrix");
  const int n = static_cast<int>(D.size());
  if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
    f.fail("distortionCoefficients", "expected 4, 5, 8, 12 or 14 coefficients, got " + std::to_string(n));
  const auto d = [&](int i) { return i < n ? D(i) : 0.0; };
  // The Brown model here has k1 k2 p1 p2 k3; OpenCV's rational / thin-prism / tilt terms must be 0.
  for (int i = 5; i < n; ++i)
    if (d(i) != 0)
      f.fail("distortionCoefficients", "coefficient " + std::to_string(i) +
                                           " is not zero: only k1 k2 p1 p2 k3 (the Brown model) are supported");
  for (int i = 0; i < 5; ++i)
    if (!(std::abs(d(i)) <= CalibrationLimits::kMaxDistortion))
      f.fail("distortionCoefficients", "coefficient " + std::to_string(i) + " is " + number_text(d(i)) +
                                           ", beyond +-" + number_text(CalibrationLimits::kMaxDistortion));
  cam.distortion = {d(0), d(1), d(2), d(3), d(4)};
  return cam;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d s;
  s << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return s;
}

cv::Mat to_cv(const Eigen::MatrixXd& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

// The text of one FileStorage YAML file built by `fill`.
template <class Fill>
std::string file_storage_text(Fill&& fill) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fill(fs);
  return fs.releaseAndGetString();
}

std::string camera_text(const PinholeCamera& cam) {
  return file_storage_text([&](cv::FileStorage& fs) {
    const Eigen::Matrix3d K = cam.K();
    Eigen::Matrix<double, 1, 5> D;
    D << cam.distortion.k1, cam.distortion.k2, cam.distortion.p1, cam.distortion.p2, cam.distortion.k3;
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    P.topLeftCorner<3, 3>() = K;
    fs << "cameraMatrix" << to_cv(K);
    fs << "distortionCoefficients" << to_cv(D);
    fs << "rotation" << to_cv(Eigen::Matrix3d::Identity());
    fs << "projection" << to_cv(P);
  });
}

}  // namespace

PinholeCamera scale_to_resolution(const PinholeCamera& cam, int width_px, int height_px) {
  PinholeCamera out = cam;
  const double sx = static_cast<double>(width_px) / cam.width_px;
  const double sy = static_cast<double>(height_px) / cam.height_px;
  out.width_px = width_px;
  out.height_px = height_px;
  out.fx_px = cam.fx_px * sx;
  out.fy_px = cam.fy_px * sy;
  // Pixel centres: pixel i of the original covers [i - 0.5, i + 0.5], so u' + 0.5 = (u + 0.5) s.
  // (kinect2_bridge halves cx, cy outright, which is 0.25 px off at QHD; the simulator renders
  // QHD directly, so the pixel-centre form is the one that matches its images.)
  out.cx_px = (cam.cx_px + 0.5) * sx - 0.5;
  out.cy_px = (cam.cy_px + 0.5) * sy - 0.5;
  return out;
}

KinectCalibration read_iai_kinect2(const std::filesystem::path& dir, const IaiKinect2ReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError({dir.string()}, "not a directory (expected an iai_kinect2 calibration directory)");
  KinectCalibration c;
  c.colour = read_camera(dir / "calib_color.yaml", options.colour_width_px, options.colour_height_px);
  if (options.colour_resolution == ColourResolution::QHD540p)
    c.colour = scale_to_resolution(c.colour, options.colour_width_px / 2, options.colour_height_px / 2);
  c.depth = read_camera(dir / "calib_ir.yaml", options.depth_width_px, options.depth_height_px);

  const CalibFile pose(dir / "calib_pose.yaml");
  const Eigen::Matrix3d R = pose.matrix("rotation", 3, 3);
  const Eigen::MatrixXd t = pose.matrix("translation");
  if (t.size() != 3) pose.fail("translation", "expected 3 numbers, got " + std::to_string(t.size()));
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = Eigen::Vector3d(t(0), t(1), t(2));
  try {
    // Calibrated rotations are orthonormal to ~1e-8; 1e-4 accepts files written with few digits.
    c.T_colour_depth = isometry_from_matrix(T, 1e-4);
  } catch (const InputError& e) {
    pose.fail("rotation", e.message());
  }
  // Re-orthonormalise what the tolerance let through, so downstream code sees a true rotation.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(c.T_colour_depth.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  c.T_colour_depth.linear() = svd.matrixU() * svd.matrixV().transpose();

  if (!(c.T_colour_depth.translation().norm() <= CalibrationLimits::kMaxColourDepthBaseline_m))
    pose.fail("translation", "the colour and IR cameras are " + number_text(c.T_colour_depth.translation().norm()) +
                                 " m apart, more than " + number_text(CalibrationLimits::kMaxColourDepthBaseline_m) +
                                 " m (a Kinect v2's are 0.052 m; the file stores metres)");

  const CalibFile depth(dir / "calib_depth.yaml");
  const double shift_mm = depth.number("depthShift");  // the file stores millimetres
  if (!(std::abs(shift_mm) <= 1000.0 * CalibrationLimits::kMaxDepthShift_m))
    depth.fail("depthShift", "must be in [-1000, 1000] mm (a scene's depth_shift_m is limited to [-1, 1] m), got " +
                                 number_text(shift_mm));
  c.depth_shift_m = shift_mm / 1000.0;
  return c;
}

void write_iai_kinect2(const std::filesystem::path& dir, const KinectCalibration& calib) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError({dir.string()}, "cannot create the calibration directory: " + ec.message());

  write_file_atomic(dir / "calib_color.yaml", camera_text(calib.colour));
  write_file_atomic(dir / "calib_ir.yaml", camera_text(calib.depth));

  const Eigen::Matrix3d R = calib.T_colour_depth.linear();
  const Eigen::Vector3d t = calib.T_colour_depth.translation();
  // cv::stereoCalibrate(object, ir, colour, ...): E = [t]x R, F = K2^-T E K1^-1, F(2,2) = 1.
  const Eigen::Matrix3d E = skew(t) * R;
  Eigen::Matrix3d F = calib.colour.K().inverse().transpose() * E * calib.depth.K().inverse();
  if (std::abs(F(2, 2)) > 1e-300) F /= F(2, 2);
  write_file_atomic(dir / "calib_pose.yaml", file_storage_text([&](cv::FileStorage& fs) {
                     fs << "rotation" << to_cv(R);
                     fs << "translation" << to_cv(t);
                     fs << "essential" << to_cv(E);
                     fs << "fundamental" << to_cv(F);
                   }));
  write_file_atomic(dir / "calib_depth.yaml", file_storage_text([&](cv::FileStorage& fs) {
                     fs << "depthShift" << calib.depth_shift_m * 1000.0;
                   }));
}

}  // namespace mvskel::core::io
