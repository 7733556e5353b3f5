#pragma once
// Synthetic detections for the fusion tests and benchmark: people as rigid 15-joint stick figures
// moving on straight lines, seen by cameras at their own (asynchronous) frame times, with
// Gaussian noise on every lifted joint. Generated here from the trajectories, so the tests know
// the truth without the simulator.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/detection.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/core/rig.hpp"

namespace mvskel::test::synthetic {

// Joint positions of a standing person relative to the floor point under the chest (x forward, y left).
inline Eigen::Vector3d body_offset(core::Joint j) {
  switch (j) {
    case core::Joint::Head: return {0.0, 0.0, 1.65};
    case core::Joint::Neck: return {0.0, 0.0, 1.50};
    case core::Joint::RShoulder: return {0.0, -0.18, 1.45};
    case core::Joint::RElbow: return {0.0, -0.22, 1.15};
    case core::Joint::RWrist: return {0.05, -0.24, 0.90};
    case core::Joint::LShoulder: return {0.0, 0.18, 1.45};
    case core::Joint::LElbow: return {0.0, 0.22, 1.15};
    case core::Joint::LWrist: return {0.05, 0.24, 0.90};
    case core::Joint::RHip: return {0.0, -0.10, 0.95};
    case core::Joint::RKnee: return {0.02, -0.10, 0.50};
    case core::Joint::RAnkle: return {0.0, -0.10, 0.08};
    case core::Joint::LHip: return {0.0, 0.10, 0.95};
    case core::Joint::LKnee: return {0.02, 0.10, 0.50};
    case core::Joint::LAnkle: return {0.0, 0.10, 0.08};
    case core::Joint::Chest: return {0.0, 0.0, 1.12};
  }
  return {0, 0, 0};
}

struct Walker {
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  double visible_from_s = -1e9, visible_until_s = 1e9;
  // Extra visibility rule (gaps...); empty = always within [from, until].
  std::function<bool(double)> visible;
  // A joint rule: false = the detector reports the joint invalid at this time.
  std::function<bool(core::Joint, double)> joint_valid;

  Eigen::Vector2d xy(double t) const { return start_xy_m + velocity_mps * t; }
  Eigen::Vector3d joint_world(core::Joint j, double t) const {
    const Eigen::Vector3d o = body_offset(j);
    return {xy(t).x() + o.x(), xy(t).y() + o.y(), o.z()};
  }
  bool seen(double t) const { return t >= visible_from_s && t <= visible_until_s && (!visible || visible(t)); }
};

// Cameras on a circle of radius 4 m at 2.5 m height, looking at the room centre.
inline core::CameraRig ring_rig(int cameras) {
  core::CameraRig rig;
  for (int c = 0; c < cameras; ++c) {
    const double a = 2.0 * 3.14159265358979323846 * c / cameras;
    core::RigCamera cam;
    cam.name = "k" + std::to_string(c);
    cam.calib = core::kinect_v2_preset();
    cam.T_world_colour = core::look_at({4.0 * std::cos(a), 4.0 * std::sin(a), 2.5}, {0.0, 0.0, 1.0});
    rig.cameras.push_back(cam);
  }
  return rig;
}

struct Options {
  double start_s = 0.0;  // frames in [start_s, duration_s]: long runs are generated in chunks
  double duration_s = 5.0;
  double rate_hz = 30.0;
  double noise_sigma_m = 0.02;
  double false_positives_per_frame = 0.0;  // Poisson mean of random skeletons per detection
  std::uint64_t seed = 1;
};

// Detections of every camera, in stamp order. Camera c's frames are at (k + c / cameras) / rate.
inline std::vector<core::Detection> generate(const core::CameraRig& rig, const std::vector<Walker>& people,
                                             const Options& o) {
  std::vector<core::Detection> out;
  const int nc = static_cast<int>(rig.cameras.size());
  for (int c = 0; c < nc; ++c) {
    const auto first = static_cast<std::uint64_t>(std::max(0.0, std::floor(o.start_s * o.rate_hz)));
    core::Rng rng = core::Rng::stream(o.seed, 77, static_cast<std::uint64_t>(c), first);
    const core::Isometry3 T_camera_world = rig.cameras[c].T_world_colour.inverse();
    for (std::uint64_t k = first;; ++k) {
      const double t = (static_cast<double>(k) + static_cast<double>(c) / nc) / o.rate_hz;
      if (t < o.start_s) continue;
      if (t > o.duration_s) break;
      core::Detection d;
      d.camera_index = c;
      d.camera_name = rig.cameras[c].name;
      d.frame_index = k;
      d.stamp_s = t;
      const auto add = [&](const std::function<Eigen::Vector3d(core::Joint)>& world, float conf,
                           const std::function<bool(core::Joint)>& valid) {
        core::DetectedSkeleton s;
        s.confidence = conf;
        for (int i = 0; i < core::kNumJoints; ++i) {
          const core::Joint j = static_cast<core::Joint>(i);
          core::DetectedJoint& dj = s.joints[i];
          Eigen::Vector3d p = T_camera_world * world(j);
          p += Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * o.noise_sigma_m;
          dj.valid = valid(j) && p.z() > 0.3;  // nothing behind (or at) the camera
          if (!dj.valid) continue;
          dj.p_camera_m = p;
          dj.uv_px = core::project(rig.cameras[c].calib.colour, p);
          dj.confidence = 0.9f;
        }
        d.skeletons.push_back(s);
      };
      for (const Walker& w : people) {
        if (!w.seen(t)) continue;
        add([&](core::Joint j) { return w.joint_world(j, t); }, 0.9f,
            [&](core::Joint j) { return !w.joint_valid || w.joint_valid(j, t); });
      }
      const int fp = o.false_positives_per_frame > 0 ? rng.poisson(o.false_positives_per_frame) : 0;
      for (int f = 0; f < fp; ++f) {
        const Eigen::Vector2d at(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        const float conf = static_cast<float>(rng.uniform(0.0, 1.0));
        add(
            [&](core::Joint j) {
              const Eigen::Vector3d b = body_offset(j);
              return Eigen::Vector3d(at.x() + b.x(), at.y() + b.y(), b.z());
            },
            conf, [](core::Joint) { return true; });
      }
      out.push_back(std::move(d));
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const core::Detection& a, const core::Detection& b) { return a.stamp_s < b.stamp_s; });
  return out;
}

// A person standing still at (0.3, -0.2) for duration_s, seen by `rig`, detections with per-axis
// noise noise_sigma_m; from from_s on, `joint` of camera 0's detections is moved 1 m away from the
// camera along its viewing ray (as when the depth around the 2D joint is the wall behind), for
// `frames` frames of that camera. The outlier-gate and bearing-model tests share it.
inline Walker standing_person() {
  Walker p;
  p.start_xy_m = {0.3, -0.2};
  return p;
}

inline std::vector<core::Detection> standing_with_far_joint(const core::CameraRig& rig, core::Joint joint,
                                                            double from_s, int frames, double noise_sigma_m,
                                                            double duration_s = 3.0) {
  Options o;
  o.duration_s = duration_s;
  o.noise_sigma_m = noise_sigma_m;
  auto detections = generate(rig, {standing_person()}, o);
  int moved = 0;
  for (core::Detection& d : detections) {
    if (d.camera_index != 0 || d.stamp_s < from_s - 1e-9 || moved >= frames) continue;
    core::DetectedJoint& j = d.skeletons.at(0).joints[core::index(joint)];
    if (!j.valid) continue;
    j.p_camera_m += j.p_camera_m.normalized() * 1.0;
    ++moved;
  }
  return detections;
}

}  // namespace mvskel::test::synthetic
