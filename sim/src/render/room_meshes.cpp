// The room as meshes: floor, walls and furniture boxes from scene.hpp's Room, with shading
// variations (checker tiles, wall panels, skirting) baked into vertex colours so that images are
// not flat and a CNN has some texture to see the floor plane by.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/sim/render/room_meshes.hpp"

namespace mvskel::sim::render {
namespace {

constexpr double kTileSizeM = 0.5;
constexpr double kWallPanelWidthM = 1.0;
constexpr double kSkirtingHeightM = 0.1;

Rgb8 shade(const Rgb8& c, double factor) {
  auto channel = [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * factor), 0L, 255L));
  };
  return {channel(c.r), channel(c.g), channel(c.b)};
}

// The quad origin, origin + a, origin + a + b, origin + b; its normal is a x b, so the winding is
// counter-clockwise seen from the side the normal points to.
void add_quad(TriangleMesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Rgb8& colour) {
  const Eigen::Vector3f normal = a.cross(b).normalized().cast<float>();
  const auto first = static_cast<std::uint32_t>(mesh.positions_m.size());
  for (const Eigen::Vector3d& p : {origin, Eigen::Vector3d(origin + a), Eigen::Vector3d(origin + a + b),
                                   Eigen::Vector3d(origin + b)}) {
    mesh.positions_m.push_back(p.cast<float>());
    mesh.normals.push_back(normal);
    mesh.colours.push_back(colour);
    mesh.parts.push_back(core::BodyPart::None);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(first + i);
}

// A vertical rectangle standing on `bottom_centre`, facing `normal` (horizontal, unit).
void add_vertical_face(TriangleMesh& mesh, const Eigen::Vector3d& bottom_centre, const Eigen::Vector3d& normal,
                       double width_m, double z0_m, double z1_m, const Rgb8& colour) {
  const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(normal);  // so that along x up = normal
  const Eigen::Vector3d origin = bottom_centre - along * (width_m / 2) + Eigen::Vector3d(0, 0, z0_m);
  add_quad(mesh, origin, along * width_m, Eigen::Vector3d(0, 0, z1_m - z0_m), colour);
}

TriangleMesh floor_mesh(const scene::Room& room) {
  TriangleMesh mesh;
  const double x0 = -room.size_m.x() / 2, y0 = -room.size_m.y() / 2;
  const int nx = static_cast<int>(std::ceil(room.size_m.x() / kTileSizeM - 1e-9));
  const int ny = static_cast<int>(std::ceil(room.size_m.y() / kTileSizeM - 1e-9));
  const Rgb8 dark = shade(room.floor_colour, 0.82);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double xa = x0 + i * kTileSizeM, xb = std::min(x0 + (i + 1) * kTileSizeM, -x0);
      const double ya = y0 + j * kTileSizeM, yb = std::min(y0 + (j + 1) * kTileSizeM, -y0);
      add_quad(mesh, {xa, ya, 0}, {xb - xa, 0, 0}, {0, yb - ya, 0}, (i + j) % 2 == 0 ? room.floor_colour : dark);
    }
  return mesh;
}

TriangleMesh wall_mesh(const scene::Room& room, const Eigen::Vector3d& inward) {
  TriangleMesh mesh;
  const Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(inward);
  const double length = std::abs(along.x()) > 0.5 ? room.size_m.x() : room.size_m.y();
  const double distance = std::abs(inward.x()) > 0.5 ? room.size_m.x() / 2 : room.size_m.y() / 2;
  const Eigen::Vector3d centre = -inward * distance;
  const int panels = static_cast<int>(std::ceil(length / kWallPanelWidthM - 1e-9));
  const double skirting = std::min(kSkirtingHeightM, room.wall_height_m / 2);
  const Rgb8 skirting_colour = shade(room.wall_colour, 0.55);
  for (int k = 0; k < panels; ++k) {
    const double a = -length / 2 + k * kWallPanelWidthM, b = std::min(a + kWallPanelWidthM, length / 2);
    const Eigen::Vector3d bottom_centre = centre + along * ((a + b) / 2);
    add_vertical_face(mesh, bottom_centre, inward, b - a, 0, skirting, skirting_colour);
    add_vertical_face(mesh, bottom_centre, inward, b - a, skirting, room.wall_height_m,
                      shade(room.wall_colour, k % 2 == 0 ? 1.0 : 0.94));
  }
  return mesh;
}

TriangleMesh box_mesh(const scene::Box& box) {
  TriangleMesh mesh;
  const double heading = box.heading_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d ex(std::cos(heading), std::sin(heading), 0), ey(-std::sin(heading), std::cos(heading), 0);
  const Eigen::Vector3d centre(box.centre_xy_m.x(), box.centre_xy_m.y(), 0);
  const double hx = box.size_m.x() / 2, hy = box.size_m.y() / 2, height = box.size_m.z();
  add_vertical_face(mesh, centre + ex * hx, ex, 2 * hy, 0, height, box.colour);
  add_vertical_face(mesh, centre - ex * hx, -ex, 2 * hy, 0, height, box.colour);
  add_vertical_face(mesh, centre + ey * hy, ey, 2 * hx, 0, height, box.colour);
  add_vertical_face(mesh, centre - ey * hy, -ey, 2 * hx, 0, height, box.colour);
  add_quad(mesh, centre - ex * hx - ey * hy + Eigen::Vector3d(0, 0, height), ex * (2 * hx), ey * (2 * hy),
           shade(box.colour, 1.12));
  return mesh;
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

std::vector<TriangleMesh> build_room_meshes(const scene::Room& room) {
  if (!positive(room.size_m.x()) || !positive(room.size_m.y()))
    throw core::InputError("room: size_m must be positive, got " + std::to_string(room.size_m.x()) + " x " +
                     std::to_string(room.size_m.y()));
  if (room.walls && !positive(room.wall_height_m))
    throw core::InputError("room: wall_height_m must be positive, got " + std::to_string(room.wall_height_m));
  std::vector<TriangleMesh> meshes;
  meshes.push_back(floor_mesh(room));
  if (room.walls)
    for (const Eigen::Vector3d& inward : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                         Eigen::Vector3d(0, -1, 0)})
      meshes.push_back(wall_mesh(room, inward));
  for (std::size_t i = 0; i < room.furniture.size(); ++i) {
    const scene::Box& box = room.furniture[i];
    if (!positive(box.size_m.x()) || !positive(box.size_m.y()) || !positive(box.size_m.z()) ||
        !box.centre_xy_m.allFinite() || !std::isfinite(box.heading_deg))
      throw core::InputError("room: furniture[" + std::to_string(i) +
                             "] needs a finite centre and heading and a positive size");
    meshes.push_back(box_mesh(box));
  }
  return meshes;
}

}  // namespace mvskel::sim::render
