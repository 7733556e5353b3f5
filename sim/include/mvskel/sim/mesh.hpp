#pragma once
// Triangle meshes as the renderer takes them: the room, furniture and (skinned) people.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/ground_truth.hpp"

namespace mvskel::sim {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions_m;   // world frame once posed
  std::vector<Eigen::Vector3f> normals;       // unit, per vertex
  std::vector<Rgb8> colours;                  // per vertex albedo
  std::vector<core::BodyPart> parts;          // per vertex (BodyPart::None for the room)
  std::vector<std::uint32_t> indices;         // 3 per triangle, counter-clockwise seen from outside

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace mvskel::sim
