#include "mvskel/core/io/rig_file.hpp"

#include <cctype>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "io/opencv_matrix.hpp"

namespace mvskel::core::io {
namespace {

SourceMark mark(const std::filesystem::path& file) { return SourceMark{file.string(), 0, 0}; }

// The world frame of a network is its room or building; a camera beyond this is a corrupt pose
// (tracks' world positions are bounded the same way, JsonlLimits::kMaxWorldDistance_m).
constexpr double kMaxCameraDistance_m = 10000.0;

template <int R, int C>
Eigen::Matrix<double, R, C> read_matrix(const cv::FileNode& n, const std::filesystem::path& file, const std::string& what) {
  if (auto problem = matrix_header_problem(n)) throw InputError(mark(file), what + ": " + *problem);
  cv::Mat m;
  try {
    n >> m;
  } catch (const cv::Exception& e) {
    throw InputError(mark(file), what + ": not a matrix (" + e.msg + ")");
  }
  if (m.rows != R || m.cols != C) throw InputError(mark(file), what + ": expected a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
  m.convertTo(m, CV_64F);
  Eigen::Matrix<double, R, C> out;
  cv::cv2eigen(m, out);
  if (!out.allFinite()) throw InputError(mark(file), what + ": non-finite entries");
  return out;
}

}  // namespace

std::optional<std::string> name_problem(std::string_view name) {
  if (name.empty()) return "name must not be empty";
  if (name.size() > kMaxNameBytes)
    return "name of " + std::to_string(name.size()) + " characters is longer than " + std::to_string(kMaxNameBytes);
  if (name == "." || name == "..") return "name '" + std::string(name) + "' names a folder";
  for (char ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
      return "name '" + std::string(name) + "' may hold only letters, digits, '_', '-' and '.'";
  return std::nullopt;
}

void write_rig_file(const std::filesystem::path& file, const CameraRig& rig) {
  write_via_temp(file, [&](const std::filesystem::path& temp) {
    cv::FileStorage fs(temp.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw InputError(mark(file), "cannot open for writing");
    fs << "cameras" << "[";
    for (const RigCamera& c : rig.cameras) {
      cv::Mat T, K, D;
      cv::eigen2cv(Eigen::Matrix4d(c.T_world_colour.matrix()), T);
      cv::eigen2cv(c.calib.colour.K(), K);
      const auto& d = c.calib.colour.distortion;
      D = (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
      fs << "{" << "name" << c.name << "T_world_colour" << T << "colour_width_px" << c.calib.colour.width_px
         << "colour_height_px" << c.calib.colour.height_px << "colour_K" << K << "colour_distortion" << D << "}";
    }
    fs << "]";
    fs.release();
  });
}

CameraRig read_rig_file(const std::filesystem::path& file) {
  cv::FileStorage fs;
  try {
    if (!fs.open(file.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML))
      throw InputError(mark(file), "cannot open rig file");
  } catch (const cv::Exception& e) {
    throw InputError(mark(file), "not a valid OpenCV YAML file (" + e.msg + ")");
  } catch (const std::length_error&) {
    // OpenCV's YAML parser computes a negative string length on some malformed files.
    throw InputError(mark(file), "not a valid OpenCV YAML file (its YAML parser failed)");
  }
  const std::optional<cv::FileNode> found = top_level_field(fs, "cameras");
  if (!found) throw InputError(mark(file), "not a mapping of fields (a rig file holds 'cameras')");
  const cv::FileNode cams = *found;
  if (cams.empty() || !cams.isSeq()) throw InputError(mark(file), "'cameras' must be a non-empty list");
  CameraRig rig;
  int i = 0;
  for (auto it = cams.begin(); it != cams.end(); ++it, ++i) {
    const cv::FileNode n = *it;
    const std::string where = "cameras[" + std::to_string(i) + "]";
    if (!n.isMap()) throw InputError(mark(file), where + " must be a mapping");
    for (const std::string& key : n.keys())
      if (key != "name" && key != "T_world_colour" && key != "colour_width_px" && key != "colour_height_px" &&
          key != "colour_K" && key != "colour_distortion")
        throw InputError(mark(file), where + ": unknown key '" + key + "'");
    if (!n["name"].isString()) throw InputError(mark(file), where + ".name must be a string");
    RigCamera cam;
    cam.name = n["name"].string();
    if (auto problem = name_problem(cam.name)) throw InputError(mark(file), where + ".name: " + *problem);
    if (rig.find(cam.name)) throw InputError(mark(file), where + ": duplicate camera name '" + cam.name + "'");
    if (n["T_world_colour"].empty()) throw InputError(mark(file), where + ".T_world_colour is missing");
    const Eigen::Matrix4d T = read_matrix<4, 4>(n["T_world_colour"], file, where + ".T_world_colour");
    try {
      cam.T_world_colour = isometry_from_matrix(T);
    } catch (const InputError& e) {
      throw InputError(mark(file), where + ".T_world_colour: " + e.message());
    }
    if (!(cam.T_world_colour.translation().norm() <= kMaxCameraDistance_m))
      throw InputError(mark(file), where + ".T_world_colour: the camera is farther than " +
                                       std::to_string(static_cast<int>(kMaxCameraDistance_m)) + " m from the world origin");
    cam.calib = kinect_v2_preset();
    const bool has_any = !n["colour_K"].empty() || !n["colour_width_px"].empty() || !n["colour_height_px"].empty();
    if (has_any) {
      if (n["colour_K"].empty() || !n["colour_width_px"].isInt() || !n["colour_height_px"].isInt())
        throw InputError(mark(file), where + ": colour intrinsics need colour_K, colour_width_px and colour_height_px (integers)");
      const Eigen::Matrix3d K = read_matrix<3, 3>(n["colour_K"], file, where + ".colour_K");
      auto& c = cam.calib.colour;
      c.width_px = static_cast<int>(n["colour_width_px"]);
      c.height_px = static_cast<int>(n["colour_height_px"]);
      if (c.width_px <= 0 || c.height_px <= 0 || !(K(0, 0) > 0) || !(K(1, 1) > 0))
        throw InputError(mark(file), where + ": image size and focal lengths must be positive");
      c.fx_px = K(0, 0);
      c.fy_px = K(1, 1);
      c.cx_px = K(0, 2);
      c.cy_px = K(1, 2);
      c.distortion = {};
      if (!n["colour_distortion"].empty()) {
        const Eigen::Matrix<double, 1, 5> D = read_matrix<1, 5>(n["colour_distortion"], file, where + ".colour_distortion");
        c.distortion = {D(0), D(1), D(2), D(3), D(4)};
      }
    }
    rig.cameras.push_back(std::move(cam));
  }
  return rig;
}

}  // namespace mvskel::core::io
