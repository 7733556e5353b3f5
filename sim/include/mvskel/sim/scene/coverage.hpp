#pragma once
// How much of a scene's floor its cameras see: the `mvskel check` summary, and a quick way to
// judge a camera layout before rendering anything. Geometry only: a point counts as seen by a
// camera when it projects into the depth image (lens distortion included) within the depth
// range; people and furniture occluding it are not considered.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "mvskel/sim/scene/scene.hpp"

namespace mvskel::sim::scene {

// Depth camera of `cam` sees p_world: z in [min_range_m, max_range_m] of its sensor model
// (libfreenect2's 0.5 - 4.5 m for kinect_v2) and the projection inside the depth image.
bool depth_camera_sees(const SceneCamera& cam, const Eigen::Vector3d& p_world);
int cameras_seeing(const Scene& scene, const Eigen::Vector3d& p_world);

struct CoverageRow {
  double height_m = 0.0;
  int cells = 0;
  std::array<int, 4> seen_by_at_least{};  // [k]: cells seen by >= k cameras (k = 1..3; [0] = cells)

  double share(int k) const { return cells > 0 ? double(seen_by_at_least[k]) / cells : 0.0; }
};

// A grid of cell_m x cell_m cells over the room's floor, evaluated at each cell's centre, at each
// of `heights_m` above the floor.
std::vector<CoverageRow> floor_coverage(const Scene& scene, const std::vector<double>& heights_m, double cell_m = 0.1);

}  // namespace mvskel::sim::scene
