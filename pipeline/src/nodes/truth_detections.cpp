#include "mvskel/pipeline/nodes/truth_detections.hpp"

#include <algorithm>
#include <cmath>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/random.hpp"

namespace mvskel::pipeline::nodes {
namespace {

constexpr std::uint64_t kTruthDetectionTag = 0x74727574;  // "trut": a stream of its own

}  // namespace

core::Detection truth_detection(const core::RigCamera& camera, int camera_index, std::uint64_t frame_index,
                                double stamp_s, std::span<const core::PersonPose> people,
                                const TruthDetectionModel& model, std::uint64_t seed) {
  const tracker::detector::SimulatedBackendParams& d = model.detector;
  const core::PinholeCamera& colour = camera.calib.colour;
  const core::Isometry3 T_colour_world = camera.T_world_colour.inverse();
  core::Detection out;
  out.camera_index = camera_index;
  out.camera_name = camera.name;
  out.frame_index = frame_index;
  out.stamp_s = stamp_s;
  for (const core::PersonPose& person : people) {
    core::JointArray<Eigen::Vector3d> p_m{};
    core::JointArray<Eigen::Vector2d> uv_px{};
    core::JointArray<bool> seen{};
    int in_view = 0;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = Eigen::Vector2d::Constant(-1e18);
    for (std::size_t j = 0; j < core::kNumJoints; ++j) {
      p_m[j] = T_colour_world * person.p_world_m[j];
      const double z = p_m[j].z();
      if (!(z >= model.depth.min_range_m && z <= model.depth.max_range_m)) continue;
      uv_px[j] = core::project(colour, p_m[j]);
      if (!colour.contains(uv_px[j])) continue;
      seen[j] = true;
      ++in_view;
      lo = lo.cwiseMin(uv_px[j]);
      hi = hi.cwiseMax(uv_px[j]);
    }
    if (in_view < d.min_joints_in_view) continue;
    // The person's scale s_px: the larger side of the box of its seen joints (simulated_params.hpp).
    const double s_px = std::max({(hi - lo).maxCoeff(), 1.0});
    core::Rng rng = core::Rng::stream(core::Rng::stream(seed, kTruthDetectionTag).next_u64(),
                                      static_cast<std::uint64_t>(camera_index), frame_index,
                                      static_cast<std::uint64_t>(person.person_id + 1));
    core::DetectedSkeleton skeleton;
    double confidence_sum = 0.0;
    for (std::size_t j = 0; j < core::kNumJoints; ++j) {
      // Every draw is made for every joint, so one joint's fate never shifts another's noise.
      const double sigma_px = d.jitter_sigma_fraction * s_px * d.joint_sigma_factor[j];
      const Eigen::Vector2d jitter(rng.normal(0.0, sigma_px), rng.normal(0.0, sigma_px));
      const bool missed = rng.bernoulli(d.miss_visible);
      const double z_noise = rng.normal();
      const double confidence_noise = rng.normal(0.0, d.confidence_noise);
      if (!seen[j] || missed) continue;
      const double z = p_m[j].z();
      double sigma_z_mm = 0.0;
      if (model.depth.axial)
        sigma_z_mm = model.depth.axial_scale *
                     (model.depth.axial_a0_mm + model.depth.axial_a1_mm * z + model.depth.axial_a2_mm * z * z);
      const Eigen::Vector2d uv = uv_px[j] + jitter;
      const double c = std::clamp(d.confidence_visible - d.confidence_error_slope * jitter.norm() / s_px + confidence_noise,
                                  0.0, 1.0);
      if (c < d.min_reported_confidence || !colour.contains(uv)) continue;
      core::DetectedJoint& out_joint = skeleton.joints[j];
      out_joint.uv_px = uv;
      out_joint.p_camera_m = core::unproject(colour, uv, z + 1e-3 * sigma_z_mm * z_noise);
      out_joint.confidence = static_cast<float>(c);
      out_joint.valid = true;
      confidence_sum += c;
    }
    const int valid = skeleton.valid_joints();
    if (valid < d.min_joints_in_view) continue;
    skeleton.confidence = static_cast<float>(confidence_sum / valid);
    out.skeletons.push_back(skeleton);
  }
  return out;
}

}  // namespace mvskel::pipeline::nodes
