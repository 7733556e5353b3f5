// The rigs a scene hands out: the true one for rendering, and the one the tracker is given, which
// differs by the scene's calibration-error injection, so that the tracker can be studied with a
// network whose calibration is off while the images stay exact.
#include <numbers>

#include "mvskel/core/random.hpp"
#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {
namespace {

Eigen::Vector3d random_unit_vector(core::Rng& rng) {
  Eigen::Vector3d v;
  do { v = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()); } while (v.norm() < 1e-6);
  return v.normalized();
}

// Stream tag for calibration errors: 'C','A','L' in ASCII; keeps this stream apart from noise streams.
constexpr std::uint64_t kCalibrationStream = 0x43414c;

}  // namespace

core::CameraRig Scene::true_rig() const {
  core::CameraRig rig;
  for (const auto& c : cameras) rig.cameras.push_back({c.name, c.calib, c.T_world_colour});
  return rig;
}

core::CameraRig Scene::tracker_rig() const {
  core::CameraRig rig = true_rig();
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const auto& err = cameras[i].calibration_error;
    auto& cam = rig.cameras[i];
    core::Rng rng = core::Rng::stream(seed, kCalibrationStream, i);
    const Eigen::Vector3d axis = random_unit_vector(rng);
    const Eigen::Vector3d direction = random_unit_vector(rng);
    core::Isometry3 delta = core::Isometry3::Identity();
    delta.linear() = Eigen::AngleAxisd(err.rotation_deg * std::numbers::pi / 180.0, axis).toRotationMatrix();
    delta.translation() = err.translation_m * direction;
    // The error is applied in the world frame about the camera's centre, so rotation_deg is the
    // angle between the true and the handed-out orientation and translation_m their distance.
    const Eigen::Vector3d centre = cam.T_world_colour.translation();
    core::Isometry3 perturbed = cam.T_world_colour;
    perturbed.linear() = delta.linear() * cam.T_world_colour.linear();
    perturbed.translation() = centre + delta.translation();
    cam.T_world_colour = perturbed;
    cam.calib.colour.fx_px *= err.focal_scale;
    cam.calib.colour.fy_px *= err.focal_scale;
  }
  return rig;
}

}  // namespace mvskel::sim::scene
