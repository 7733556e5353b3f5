#pragma once
// Rigid transforms. A pose is named for the frames it maps: T_world_camera maps a point in the
// camera frame to the world frame (the paper's T_C^W), so p_world = T_world_camera * p_camera.
// World: z up, metres, right-handed. Camera: OpenCV (x right, y down, z forward).
#include <Eigen/Geometry>

namespace mvskel::core {

using Isometry3 = Eigen::Isometry3d;

// Pose of a camera at `position` looking at `target`, with `up` the world direction that should
// appear upwards in the image. Throws InputError if target == position or up is parallel to the
// viewing direction.
Isometry3 look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                  const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// A 4x4 matrix as a rigid transform; throws InputError if an entry is not finite, its rotation
// part is not orthonormal to within `tolerance` or its last row is not (0 0 0 1).
Isometry3 isometry_from_matrix(const Eigen::Matrix4d& m, double tolerance = 1e-6);

// Rotation error (angle of R_a^T R_b, radians) and translation error (metres) between two poses.
double rotation_angle_between(const Isometry3& a, const Isometry3& b);
double translation_between(const Isometry3& a, const Isometry3& b);

}  // namespace mvskel::core
