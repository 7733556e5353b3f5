#pragma once
// An analytic test world for the lifter: people made of spheres and vertical cylinders in front
// of a wall, ray-cast per pixel through a (possibly distorted) colour camera with core camera
// functions. It gives the `ideal` registered depth, the label images and the ground truth the
// simulated backend reads, with exact surface points to compare lifted joints against.
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/frame.hpp"
#include "mvskel/core/ground_truth.hpp"
#include "mvskel/tracker/detector/simulated_backend.hpp"

namespace mvskel::tracker::detector::test {

struct Primitive {
  enum Kind { Sphere, VerticalCylinder } kind = Sphere;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // camera frame; for a cylinder its axis point
  double radius_m = 0.1;
  double y_min_m = 0, y_max_m = 0;                   // cylinder extent along the camera's y (down)
  std::uint16_t instance = 0;                        // person id + 1
  std::uint8_t part = 0;                             // core::BodyPart
};

struct RaycastScene {
  core::PinholeCamera camera;
  double wall_z_m = 4.0;  // a fronto-parallel wall; 0 = none
  std::vector<Primitive> primitives;
  std::vector<core::PersonView> people;

  // The ray through pixel uv as (x, y, 1): undistorted, so t along it is the depth Z.
  Eigen::Vector3d ray(const Eigen::Vector2d& uv) const { return core::unproject(camera, uv, 1.0); }

  struct Hit {
    double z = 0;  // 0 = nothing
    std::uint16_t instance = 0;
    std::uint8_t part = 0;
  };

  Hit cast(const Eigen::Vector3d& d) const {
    Hit best;
    double best_t = std::numeric_limits<double>::infinity();
    if (wall_z_m > 0) best_t = wall_z_m, best.z = wall_z_m;
    for (const Primitive& p : primitives) {
      double t = -1;
      if (p.kind == Primitive::Sphere) {
        // |t d - c|^2 = r^2
        const double a = d.squaredNorm(), b = -2 * d.dot(p.centre), c = p.centre.squaredNorm() - p.radius_m * p.radius_m;
        const double disc = b * b - 4 * a * c;
        if (disc >= 0) t = (-b - std::sqrt(disc)) / (2 * a);
      } else {
        // (t dx - cx)^2 + (t dz - cz)^2 = r^2 with t dy within [y_min, y_max]
        const double a = d.x() * d.x() + d.z() * d.z();
        const double b = -2 * (d.x() * p.centre.x() + d.z() * p.centre.z());
        const double c = p.centre.x() * p.centre.x() + p.centre.z() * p.centre.z() - p.radius_m * p.radius_m;
        const double disc = b * b - 4 * a * c;
        if (disc >= 0) {
          t = (-b - std::sqrt(disc)) / (2 * a);
          const double y = t * d.y();
          if (y < p.y_min_m || y > p.y_max_m) t = -1;
        }
      }
      if (t > 0 && t < best_t) {
        best_t = t;
        best = {t * d.z(), p.instance, p.part};
      }
    }
    return best;
  }

  // The surface point the camera sees along the ray through uv.
  std::optional<Eigen::Vector3d> surface_point(const Eigen::Vector2d& uv) const {
    const Eigen::Vector3d d = ray(uv);
    const Hit h = cast(d);
    if (h.z <= 0) return std::nullopt;
    return d * h.z;
  }

  // Adds a standing person (1.7 m) whose body axis passes through (x_m, z_m); camera at 1 m height
  // looking horizontally, so the feet are at y = +1.
  void add_person(int id, double x_m, double z_m) {
    const auto inst = static_cast<std::uint16_t>(id + 1);
    const auto cyl = [&](double x, double z, double r, double y0, double y1, std::uint8_t part) {
      primitives.push_back({Primitive::VerticalCylinder, {x_m + x, 0, z_m + z}, r, y0, y1, inst, part});
    };
    primitives.push_back(
        {Primitive::Sphere, {x_m, -0.62, z_m}, 0.11, 0, 0, inst, static_cast<std::uint8_t>(core::BodyPart::Head)});
    cyl(0, 0, 0.06, -0.53, -0.40, static_cast<std::uint8_t>(core::BodyPart::Neck));
    cyl(0, 0, 0.15, -0.45, 0.15, static_cast<std::uint8_t>(core::BodyPart::Torso));
    cyl(-0.22, 0, 0.05, -0.40, 0.28,
        static_cast<std::uint8_t>(core::BodyPart::RUpperArm));  // person faces the camera: right on image left
    cyl(0.22, 0, 0.05, -0.40, 0.28, static_cast<std::uint8_t>(core::BodyPart::LUpperArm));
    cyl(-0.10, 0, 0.08, 0.10, 1.0, static_cast<std::uint8_t>(core::BodyPart::RThigh));
    cyl(0.10, 0, 0.08, 0.10, 1.0, static_cast<std::uint8_t>(core::BodyPart::LThigh));
    core::PersonView v;
    v.person_id = id;
    const auto set = [&](core::Joint j, double x, double y) { v.p_colour_m[core::index(j)] = {x_m + x, y, z_m}; };
    set(core::Joint::Head, 0, -0.62);
    set(core::Joint::Neck, 0, -0.46);
    set(core::Joint::RShoulder, -0.22, -0.35);
    set(core::Joint::RElbow, -0.22, -0.05);
    set(core::Joint::RWrist, -0.22, 0.22);
    set(core::Joint::LShoulder, 0.22, -0.35);
    set(core::Joint::LElbow, 0.22, -0.05);
    set(core::Joint::LWrist, 0.22, 0.22);
    set(core::Joint::RHip, -0.10, 0.12);
    set(core::Joint::RKnee, -0.10, 0.55);
    set(core::Joint::RAnkle, -0.10, 0.95);
    set(core::Joint::LHip, 0.10, 0.12);
    set(core::Joint::LKnee, 0.10, 0.55);
    set(core::Joint::LAnkle, 0.10, 0.95);
    set(core::Joint::Chest, 0, -0.2);
    v.p_world_m = v.p_colour_m;
    for (int j = 0; j < core::kNumJoints; ++j) v.uv_colour_px[j] = core::project(camera, v.p_colour_m[j]);
    people.push_back(v);
  }

  // Renders labels and depth, then fills visibility and mask areas.
  void render(core::RgbdFrame& frame, core::FrameTruth& truth) const {
    const int w = camera.width_px, h = camera.height_px;
    frame.colour_bgr = cv::Mat(h, w, CV_8UC3, cv::Scalar(90, 90, 90));
    frame.registered_depth_m = cv::Mat(h, w, CV_32FC1, cv::Scalar(0));
    truth.instance_colour = cv::Mat(h, w, CV_16UC1, cv::Scalar(0));
    truth.part_colour = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Hit hit = cast(ray({double(x), double(y)}));
        frame.registered_depth_m.at<float>(y, x) = static_cast<float>(hit.z);
        truth.instance_colour.at<std::uint16_t>(y, x) = hit.instance;
        truth.part_colour.at<std::uint8_t>(y, x) = hit.part;
      }
    truth.camera_index = frame.camera_index;
    truth.frame_index = frame.frame_index;
    truth.stamp_s = frame.colour_stamp_s;
    truth.people = people;
    for (core::PersonView& v : truth.people) {
      const auto own = static_cast<std::uint16_t>(v.person_id + 1);
      v.mask_area_px = cv::countNonZero(truth.instance_colour == own);
      for (int j = 0; j < core::kNumJoints; ++j) {
        const Eigen::Vector2d uv = v.uv_colour_px[j];
        if (!camera.contains(uv) || v.p_colour_m[j].z() <= 0) {
          v.visibility[j] = core::Visibility::OutOfView;
          continue;
        }
        const int x = std::min(w - 1, static_cast<int>(std::lround(uv.x())));
        const int y = std::min(h - 1, static_cast<int>(std::lround(uv.y())));
        v.visibility[j] = truth.instance_colour.at<std::uint16_t>(y, x) == own ? core::Visibility::Visible
                                                                                : core::Visibility::OccludedByOther;
      }
    }
  }
};

// The Kinect v2 colour camera at 960x540 (iai_kinect2's qhd), optionally with a strong lens so
// that skipping the undistortion shows.
// A truth source that always gives `truth` (for a backend that sees one capture).
inline TruthSource truth_of(const core::FrameTruth& truth) {
  return [&truth](const core::RgbdFrame&) { return &truth; };
}

// A truth source that has nothing (for backends whose construction is under test).
inline TruthSource no_truth() {
  return [](const core::RgbdFrame&) -> const core::FrameTruth* { return nullptr; };
}

// One capture through a simulated backend or detector fed by `slot`: the capture's truth posted,
// then its frame detected, as the bench's driver does for every capture.
template <class D>
auto detect(D& detector, TruthSlot& slot, const core::RgbdFrame& frame, const core::FrameTruth& truth) {
  slot.post(&truth);
  return detector.detect(frame);
}

inline core::PinholeCamera qhd_camera(bool distorted) {
  core::PinholeCamera c{960, 540, 1081.37 / 2, 1081.37 / 2, 479.5, 269.5, {}};
  if (distorted) c.distortion = {-0.25, 0.08, 0.001, -0.001, 0.0};
  return c;
}

// People standing at (x, z) (metres, camera frame) in front of a QHD camera.
inline RaycastScene people_at(bool distorted, const std::vector<Eigen::Vector2d>& people_xz) {
  RaycastScene scene;
  scene.camera = qhd_camera(distorted);
  for (std::size_t i = 0; i < people_xz.size(); ++i)
    scene.add_person(static_cast<int>(i), people_xz[i].x(), people_xz[i].y());
  return scene;
}

// A scene rendered into `frame` (its camera index, name, frame index and stamps as given) and the
// frame's truth.
struct World {
  RaycastScene scene;
  core::RgbdFrame frame;
  core::FrameTruth truth;
};

inline World rendered(RaycastScene scene, core::RgbdFrame frame) {
  World w{std::move(scene), std::move(frame), {}};
  w.scene.render(w.frame, w.truth);
  return w;
}

}  // namespace mvskel::tracker::detector::test
