// Rigid transforms: look_at frames (OpenCV camera axes in a z-up world), 4x4 matrix import.
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "mvskel/core/transform.hpp"

namespace mvskel::core {
namespace {

TEST(LookAt, CameraZPointsAtTheTargetAndImageUpIsWorldUp) {
  Rng rng(5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d position(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.5, 3));
    const Eigen::Vector3d target(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 2));
    if ((target - position).head<2>().norm() < 0.1) continue;  // nearly vertical: tested apart
    const Isometry3 T = look_at(position, target);
    const Eigen::Matrix3d R = T.linear();
    ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    ASSERT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((T.translation() - position).norm(), 1e-12);
    // The target lies on the optical axis, in front of the camera.
    const Eigen::Vector3d p_camera = T.inverse() * target;
    EXPECT_NEAR(p_camera.x(), 0.0, 1e-9);
    EXPECT_NEAR(p_camera.y(), 0.0, 1e-9);
    EXPECT_NEAR(p_camera.z(), (target - position).norm(), 1e-9);
    // Camera y points down in the image: its world direction has no upward component, and camera x
    // (image right) is horizontal.
    EXPECT_LT(R.col(1).z(), 0.0);
    EXPECT_NEAR(R.col(0).z(), 0.0, 1e-12);
  }
}

TEST(LookAt, KnownFrame) {
  // From the origin looking along world +x with z up: camera x = world -y, y = world -z, z = world +x.
  const Isometry3 T = look_at({0, 0, 0}, {1, 0, 0});
  EXPECT_LT((T.linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  // A point above the optical axis appears above the image centre (negative camera y).
  EXPECT_LT((T.inverse() * Eigen::Vector3d(2, 0, 0.5)).y(), 0.0);
}

TEST(LookAt, LookingStraightDownNeedsAnotherUp) {
  EXPECT_THROW(look_at({0, 0, 3}, {0, 0, 0}), InputError);
  const Isometry3 T = look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  EXPECT_LT((T.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT(T.linear().col(1).dot(Eigen::Vector3d(0, 1, 0)), 0.0);  // world +y is up in the image
}

TEST(LookAt, TargetAtThePositionIsAnError) {
  EXPECT_THROW(look_at({1, 2, 3}, {1, 2, 3}), InputError);
}

TEST(IsometryFromMatrix, AcceptsARigidTransformExactly) {
  const Isometry3 T = look_at({1, 2, 2.5}, {0, 0, 1});
  const Isometry3 back = isometry_from_matrix(T.matrix());
  EXPECT_LT((back.matrix() - T.matrix()).norm(), 1e-15);
}

TEST(IsometryFromMatrix, RejectsScaleShearReflectionAndABadLastRow) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.01;
  EXPECT_THROW(isometry_from_matrix(m), InputError);  // scale
  m = Eigen::Matrix4d::Identity();
  m(0, 1) = 0.05;
  EXPECT_THROW(isometry_from_matrix(m), InputError);  // shear
  m = Eigen::Matrix4d::Identity();
  m(2, 2) = -1;
  EXPECT_THROW(isometry_from_matrix(m), InputError);  // reflection: orthonormal, det -1
  m = Eigen::Matrix4d::Identity();
  m(3, 0) = 0.1;
  EXPECT_THROW(isometry_from_matrix(m), InputError);  // projective last row
  try {
    m = Eigen::Matrix4d::Identity();
    m(3, 3) = 2;
    isometry_from_matrix(m);
    FAIL() << "accepted a last row of 0 0 0 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("last row"), std::string::npos) << e.what();
  }
}

// A NaN compares false with every tolerance, so without its own check it would pass them all.
TEST(IsometryFromMatrix, RejectsEntriesThatAreNotFinite) {
  for (int entry : {3, 7, 11, 0, 5}) {  // the translation, then the rotation
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m(entry / 4, entry % 4) = bad;
      try {
        isometry_from_matrix(m);
        ADD_FAILURE() << "accepted " << bad << " at entry " << entry;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(IsometryFromMatrix, ToleranceIsHonoured) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1 + 1e-8;
  EXPECT_NO_THROW(isometry_from_matrix(m, 1e-6));
  EXPECT_THROW(isometry_from_matrix(m, 1e-9), InputError);
}

TEST(PoseDistances, AngleAndTranslationBetweenPoses) {
  const Isometry3 a = look_at({0, 0, 1}, {1, 0, 1});
  Isometry3 b = a;
  b.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix() * a.linear();
  b.translation() += Eigen::Vector3d(0.3, 0.4, 0);
  EXPECT_NEAR(rotation_angle_between(a, b), 0.3, 1e-12);
  EXPECT_NEAR(translation_between(a, b), 0.5, 1e-12);
}

}  // namespace
}  // namespace mvskel::core
