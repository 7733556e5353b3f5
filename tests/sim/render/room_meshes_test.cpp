// build_room_meshes: the room's surfaces where scene.hpp says they are, with unit normals that
// agree with the windings, walls facing inwards and box faces outwards.
#include <cmath>

#include <gtest/gtest.h>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/render/room_meshes.hpp"

namespace mvskel::sim::render {
namespace {

scene::Room test_room() {
  scene::Room room;
  room.size_m = {7.0, 5.2};
  room.wall_height_m = 2.7;
  room.furniture.push_back({{1.0, -1.2}, {1.2, 0.6, 0.8}, 35.0, {90, 60, 40}});
  room.furniture.push_back({{-2.0, 1.5}, {0.5, 0.5, 1.1}, -10.0, {60, 60, 60}});
  return room;
}

TEST(RoomMeshes, FloorWallsAndBoxesAreBuilt) {
  const scene::Room room = test_room();
  const auto meshes = build_room_meshes(room);
  ASSERT_EQ(meshes.size(), 1u + 4u + 2u);
  // The floor covers exactly [-3.5, 3.5] x [-2.6, 2.6] at z = 0 in tiles of two shades.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& p : meshes[0].positions_m) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  EXPECT_FLOAT_EQ(lo.x(), -3.5f);
  EXPECT_FLOAT_EQ(hi.x(), 3.5f);
  EXPECT_FLOAT_EQ(lo.y(), -2.6f);
  EXPECT_FLOAT_EQ(hi.y(), 2.6f);
  EXPECT_EQ(lo.z(), 0.0f);
  EXPECT_EQ(hi.z(), 0.0f);
  bool two_shades = false;
  for (const auto& c : meshes[0].colours) two_shades |= !(c == meshes[0].colours[0]);
  EXPECT_TRUE(two_shades);
  // Walls reach the wall height and face the room's centre axis.
  for (int w = 1; w <= 4; ++w) {
    float top = 0;
    for (std::size_t i = 0; i < meshes[w].positions_m.size(); ++i) {
      const Eigen::Vector3f& p = meshes[w].positions_m[i];
      top = std::max(top, p.z());
      EXPECT_GT(meshes[w].normals[i].dot(Eigen::Vector3f(-p.x(), -p.y(), 0)), 0.0f);
    }
    EXPECT_FLOAT_EQ(top, 2.7f);
  }
  // Box faces point away from the box's centre; the top is at its height.
  for (int b = 5; b <= 6; ++b) {
    const scene::Box& box = room.furniture[static_cast<std::size_t>(b - 5)];
    const Eigen::Vector3f centre(static_cast<float>(box.centre_xy_m.x()), static_cast<float>(box.centre_xy_m.y()),
                                 static_cast<float>(box.size_m.z() / 2));
    for (std::size_t i = 0; i < meshes[b].positions_m.size(); ++i)
      EXPECT_GT(meshes[b].normals[i].dot(meshes[b].positions_m[i] - centre), 0.0f);
  }
}

TEST(RoomMeshes, EveryTriangleWindsCounterClockwiseAboutItsNormal) {
  for (const auto& mesh : build_room_meshes(test_room())) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions_m.size());
    ASSERT_EQ(mesh.colours.size(), mesh.positions_m.size());
    ASSERT_EQ(mesh.parts.size(), mesh.positions_m.size());
    for (core::BodyPart p : mesh.parts) EXPECT_EQ(p, core::BodyPart::None);
    for (const auto& n : mesh.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-6f);
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      const auto& a = mesh.positions_m[mesh.indices[t]];
      const auto& b = mesh.positions_m[mesh.indices[t + 1]];
      const auto& c = mesh.positions_m[mesh.indices[t + 2]];
      const Eigen::Vector3f face = (b - a).cross(c - a);
      ASSERT_GT(face.norm(), 0.0f);
      for (int k = 0; k < 3; ++k) EXPECT_GT(face.normalized().dot(mesh.normals[mesh.indices[t + k]]), 0.999f);
    }
  }
}

TEST(RoomMeshes, NoWallsMeansFloorAndFurnitureOnly) {
  scene::Room room = test_room();
  room.walls = false;
  room.wall_height_m = 0;  // irrelevant without walls
  EXPECT_EQ(build_room_meshes(room).size(), 3u);
}

TEST(RoomMeshes, BadSizesAreInputErrors) {
  scene::Room room = test_room();
  room.size_m.x() = 0;
  EXPECT_THROW(build_room_meshes(room), core::InputError);
  room = test_room();
  room.wall_height_m = -1;
  EXPECT_THROW(build_room_meshes(room), core::InputError);
  room = test_room();
  room.furniture[1].size_m.z() = 0;
  EXPECT_THROW(build_room_meshes(room), core::InputError);
}

}  // namespace
}  // namespace mvskel::sim::render
