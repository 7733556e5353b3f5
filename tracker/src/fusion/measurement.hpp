#pragma once
// A detected skeleton referred to the world frame (the paper's ^W S = T_C^W S), with each joint's
// measurement covariance, its bearing and range from the camera (the bearing model,
// fusion_settings.hpp MeasurementKind), and the skeleton's centroid for association.
#include <Eigen/Core>

#include "mvskel/core/detection.hpp"
#include "mvskel/core/rig.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

struct WorldJoint {
  bool valid = false;  // lifted: p_world_m, R_world_m2 and range_m hold the lifted point
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_m2 = Eigen::Matrix3d::Identity();
  // The bearing: normalised image coordinates (x / z, y / z) of the undistorted keypoint, for every
  // lifted joint and for confident ones the lifter could not place (has_bearing && !valid).
  bool has_bearing = false;
  Eigen::Vector2d bearing = Eigen::Vector2d::Zero();
  double range_m = 0.0;          // |p_camera| of the lifted point
  double sigma_range_m = 0.0;    // the joint's sigma_depth at its depth
};

struct WorldSkeleton {
  core::JointArray<WorldJoint> joints{};
  const core::Isometry3* T_world_camera = nullptr;  // the camera's pose (the rig outlives this)
  core::Isometry3 T_camera_world = core::Isometry3::Identity();
  int bearings_only = 0;  // joints with a bearing and no lifted point
  float confidence = 0.0f;
  int valid_joints = 0;
  bool has_centroid = false;
  Eigen::Vector2d centroid_xy_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d centroid_R_m2 = Eigen::Matrix2d::Identity();
};

// Covariance of a joint lifted at p_camera, in the world frame: sigma_lateral across the viewing
// ray, sigma_depth along it (fusion_settings.hpp JointNoise), rotated by T_world_camera.
Eigen::Matrix3d joint_noise_world(const JointNoise& noise, const core::Isometry3& T_world_camera,
                                  const Eigen::Vector3d& p_camera_m);

// Weights of the centroid when CHEST is not valid, normalised over the valid ones: the hips and
// shoulders with the weights of the original's CHEST rule (0.4, 0.4, 0.1, 0.1), plus the neck at
// 0.1 (CHEST lies on the hip-neck axis). With none of these valid: the mean of all valid joints.
inline constexpr std::array<std::pair<core::Joint, double>, 5> kCentroidNeighbours{{{core::Joint::RHip, 0.4},
                                                                                    {core::Joint::LHip, 0.4},
                                                                                    {core::Joint::RShoulder, 0.1},
                                                                                    {core::Joint::LShoulder, 0.1},
                                                                                    {core::Joint::Neck, 0.1}}};

// Fills `out` (reused, no allocation) for a skeleton seen by `camera` (its pose and colour
// intrinsics; the camera must outlive `out`). centroid_sigma_m is added isotropically to the
// centroid's ground-plane covariance (the body's extent about the point the detector sees).
void to_world(const core::DetectedSkeleton& skeleton, const core::RigCamera& camera, const MeasurementNoise& noise,
              double centroid_sigma_m, WorldSkeleton& out);

}  // namespace mvskel::tracker::fusion
