#pragma once
// A detected skeleton referred to the world frame (the paper's ^W S = T_C^W S), with each joint's
// measurement covariance and the skeleton's centroid for association.
#include <Eigen/Core>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

struct WorldJoint {
  bool valid = false;
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_m2 = Eigen::Matrix3d::Identity();
};

struct WorldSkeleton {
  core::JointArray<WorldJoint> joints{};
  float confidence = 0.0f;
  int valid_joints = 0;
  bool has_centroid = false;
  Eigen::Vector2d centroid_xy_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d centroid_R_m2 = Eigen::Matrix2d::Identity();
};

// Covariance of a joint lifted at p_camera, in the world frame: sigma_lateral across the viewing
// ray, sigma_depth along it (fusion_settings.hpp MeasurementNoise), rotated by T_world_camera.
Eigen::Matrix3d joint_noise_world(const MeasurementNoise& noise, const core::Isometry3& T_world_camera,
                                  const Eigen::Vector3d& p_camera_m);

// Weights of the centroid when CHEST is not valid, normalised over the valid ones: the hips and
// shoulders with the weights of the original's CHEST rule (0.4, 0.4, 0.1, 0.1), plus the neck at
// 0.1 (CHEST lies on the hip-neck axis). With none of these valid: the mean of all valid joints.
inline constexpr std::array<std::pair<core::Joint, double>, 5> kCentroidNeighbours{{{core::Joint::RHip, 0.4},
                                                                                    {core::Joint::LHip, 0.4},
                                                                                    {core::Joint::RShoulder, 0.1},
                                                                                    {core::Joint::LShoulder, 0.1},
                                                                                    {core::Joint::Neck, 0.1}}};

// Fills `out` (reused, no allocation). centroid_sigma_m is added isotropically to the centroid's
// ground-plane covariance (the body's extent about the point the detector sees).
void to_world(const core::DetectedSkeleton& skeleton, const core::Isometry3& T_world_camera,
              const MeasurementNoise& noise, double centroid_sigma_m, WorldSkeleton& out);

}  // namespace mvskel::tracker::fusion
