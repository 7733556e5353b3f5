#include "mvskel/core/io/rig_file.hpp"

#include <cctype>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "mvskel/core/error.hpp"
#include "mvskel/core/io/atomic_file.hpp"
#include "io/opencv_yaml.hpp"

namespace mvskel::core::io {
namespace {

// The world frame of a network is its room or building; a camera beyond this is a corrupt pose
// (tracks' world positions are bounded the same way, JsonlLimits::kMaxWorldDistance_m).
constexpr double kMaxCameraDistance_m = 10000.0;

// A matrix of exactly R x C read from an !!opencv-matrix value.
template <int R, int C>
Eigen::Matrix<double, R, C> read_matrix(const yaml::Value& v) {
  const Eigen::MatrixXd m = opencv_matrix(v);
  if (m.rows() != R || m.cols() != C) v.fail("expected a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
  return m;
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
    if (!fs.isOpened()) throw InputError({file.string()}, "cannot open for writing");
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
  const yaml::Value root = load_opencv_yaml(file);
  yaml::MapReader top = root.as_map({"cameras"});
  CameraRig rig;
  for (const yaml::Value& n : top.get("cameras", "the list of the network's cameras").as_nonempty_sequence()) {
    yaml::MapReader r = n.as_map({"name", "T_world_colour", "colour_width_px", "colour_height_px", "colour_K", "colour_distortion"});
    RigCamera cam;
    const yaml::Value name = r.get("name", "the camera's name");
    cam.name = name.as_string();
    if (auto problem = name_problem(cam.name)) name.fail(*problem);
    if (rig.find(cam.name)) name.fail("duplicate camera name '" + cam.name + "'");
    const yaml::Value pose = r.get("T_world_colour", "the colour camera's pose in the world, a 4x4 !!opencv-matrix");
    const Eigen::Matrix4d T = read_matrix<4, 4>(pose);
    try {
      cam.T_world_colour = isometry_from_matrix(T);
    } catch (const InputError& e) {
      pose.fail(e.message());
    }
    if (!(cam.T_world_colour.translation().norm() <= kMaxCameraDistance_m))
      pose.fail("the camera is farther than " + std::to_string(static_cast<int>(kMaxCameraDistance_m)) +
                " m from the world origin");
    cam.calib = kinect_v2_preset();
    const bool has_any = r.has("colour_K") || r.has("colour_width_px") || r.has("colour_height_px");
    if (has_any) {
      if (!r.has("colour_K") || !r.has("colour_width_px") || !r.has("colour_height_px"))
        n.fail("colour intrinsics need colour_K, colour_width_px and colour_height_px");
      auto& c = cam.calib.colour;
      c.width_px = static_cast<int>(r.get("colour_width_px").as_integer(1, 1 << 16));
      c.height_px = static_cast<int>(r.get("colour_height_px").as_integer(1, 1 << 16));
      const yaml::Value k = r.get("colour_K");
      const Eigen::Matrix3d K = read_matrix<3, 3>(k);
      if (!(K(0, 0) > 0) || !(K(1, 1) > 0)) k.fail("focal lengths must be positive");
      c.fx_px = K(0, 0);
      c.fy_px = K(1, 1);
      c.cx_px = K(0, 2);
      c.cy_px = K(1, 2);
      c.distortion = {};
      if (auto d = r.find("colour_distortion")) {
        const Eigen::Matrix<double, 1, 5> D = read_matrix<1, 5>(*d);
        c.distortion = {D(0), D(1), D(2), D(3), D(4)};
      }
    }
    rig.cameras.push_back(std::move(cam));
  }
  return rig;
}

}  // namespace mvskel::core::io
