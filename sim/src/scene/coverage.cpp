#include "mvskel/sim/scene/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace mvskel::sim::scene {

bool depth_camera_sees(const SceneCamera& cam, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = (cam.T_world_colour * cam.calib.T_colour_depth).inverse() * p_world;
  const auto& d = cam.sensor.depth;
  if (p.z() < d.min_range_m || p.z() > d.max_range_m || p.z() <= 0) return false;
  const core::PinholeCamera& depth = cam.calib.depth;
  const Eigen::Vector2d uv = core::project(depth, p);
  if (!depth.contains(uv)) return false;
  // Far outside the field of view a Brown polynomial can fold back into the image; a real ray
  // survives the round trip through undistortion, a folded one does not.
  const Eigen::Vector3d back = core::unproject(depth, uv, 1.0);
  return (back.head<2>() - p.head<2>() / p.z()).norm() < 1e-6;
}

int cameras_seeing(const Scene& scene, const Eigen::Vector3d& p_world) {
  int n = 0;
  for (const auto& cam : scene.cameras) n += depth_camera_sees(cam, p_world) ? 1 : 0;
  return n;
}

std::vector<CoverageRow> floor_coverage(const Scene& scene, const std::vector<double>& heights_m, double cell_m) {
  const int nx = std::max(1, static_cast<int>(std::floor(scene.room.size_m.x() / cell_m + 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::floor(scene.room.size_m.y() / cell_m + 1e-9)));
  // Centre the grid on the room so that a size that is not a multiple of cell_m loses equal strips.
  const double x0 = -0.5 * nx * cell_m, y0 = -0.5 * ny * cell_m;
  std::vector<CoverageRow> rows;
  for (double h : heights_m) {
    CoverageRow row;
    row.height_m = h;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const int n = cameras_seeing(scene, {x0 + (i + 0.5) * cell_m, y0 + (j + 0.5) * cell_m, h});
        ++row.cells;
        for (int k = 1; k <= 3; ++k) row.seen_by_at_least[k] += n >= k ? 1 : 0;
      }
    row.seen_by_at_least[0] = row.cells;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace mvskel::sim::scene
