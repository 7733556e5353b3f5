#pragma once
// Analytic test geometry for the renderer tests: quads and boxes as TriangleMeshes, with exact
// ray intersections to check rendered pixels against.
#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "mvskel/core/camera.hpp"
#include "mvskel/core/transform.hpp"
#include "mvskel/sim/mesh.hpp"

namespace mvskel::sim::render::test {

// Appends the quad centre +- half_size_m e1 +- half_size_m e2, facing normal = e1 x e2.
inline void add_quad(TriangleMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& e1,
                     const Eigen::Vector3d& e2, double half_a_m, double half_b_m, Rgb8 colour, core::BodyPart part) {
  const Eigen::Vector3f normal = e1.cross(e2).normalized().cast<float>();
  const auto first = static_cast<std::uint32_t>(mesh.positions_m.size());
  const std::array<Eigen::Vector3d, 4> corners = {centre - half_a_m * e1 - half_b_m * e2, centre + half_a_m * e1 - half_b_m * e2,
                                                  centre + half_a_m * e1 + half_b_m * e2, centre - half_a_m * e1 + half_b_m * e2};
  for (const auto& p : corners) {
    mesh.positions_m.push_back(p.cast<float>());
    mesh.normals.push_back(normal);
    mesh.colours.push_back(colour);
    mesh.parts.push_back(part);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + i);
}

// An oriented box: centre, axes (columns of R_world_box) and half extents.
struct TestBox {
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_world_box = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_m = Eigen::Vector3d::Constant(0.1);
  Rgb8 colour{200, 120, 80};
  core::BodyPart part = core::BodyPart::Torso;

  std::array<Eigen::Vector3d, 8> corners() const {
    std::array<Eigen::Vector3d, 8> c;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
      c[static_cast<std::size_t>(i)] = centre_m + R_world_box * s.cwiseProduct(half_m);
    }
    return c;
  }

  // Distance along the unit ray (origin, direction) to the box, if it is hit in front of the origin.
  std::optional<double> hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
    const Eigen::Vector3d o = R_world_box.transpose() * (origin - centre_m);
    const Eigen::Vector3d d = R_world_box.transpose() * direction;
    double t_near = -1e300, t_far = 1e300;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (std::abs(o[k]) > half_m[k]) return std::nullopt;
        continue;
      }
      double t0 = (-half_m[k] - o[k]) / d[k], t1 = (half_m[k] - o[k]) / d[k];
      if (t0 > t1) std::swap(t0, t1);
      t_near = std::max(t_near, t0);
      t_far = std::min(t_far, t1);
    }
    if (t_near > t_far || t_near <= 0) return std::nullopt;
    return t_near;
  }
};

// Appends the box's six faces, each with its own four vertices (flat normals), outward.
inline void add_box(TriangleMesh& mesh, const TestBox& box) {
  for (int k = 0; k < 3; ++k)
    for (int sign : {-1, 1}) {
      const Eigen::Vector3d n = sign * box.R_world_box.col(k);
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      Eigen::Vector3d e1 = box.R_world_box.col(a), e2 = box.R_world_box.col(b);
      double half_a = box.half_m[a], half_b = box.half_m[b];
      if (e1.cross(e2).dot(n) < 0) {
        std::swap(e1, e2);
        std::swap(half_a, half_b);
      }
      add_quad(mesh, box.centre_m + n * box.half_m[k], e1, e2, half_a, half_b, box.colour, box.part);
    }
}

// The unit ray through pixel (u, v) of `camera` at T_world_camera, in the world frame.
inline Eigen::Vector3d pixel_ray_world(const core::PinholeCamera& camera, const core::Isometry3& T_world_camera,
                                       double u, double v) {
  return (T_world_camera.linear() * core::unproject(camera, Eigen::Vector2d(u, v), 1.0)).normalized();
}

}  // namespace mvskel::sim::render::test
