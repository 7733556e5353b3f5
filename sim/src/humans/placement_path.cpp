// Waypoint paths: the root's xy follows the path by time, the body faces along it.
#include <cmath>
#include <optional>

#include "humans/human_model.hpp"

namespace mvskel::sim::humans {
namespace {
// Half-width of the window the heading is measured over: a corner turns the body over ~0.5 s
// instead of snapping (people turn over a step or two).
constexpr double kHeadingWindowS = 0.25;
}  // namespace

Eigen::Vector2d path_xy(const std::vector<Waypoint>& path, double t) {
  if (path.empty()) return Eigen::Vector2d::Zero();
  if (t <= path.front().t_s) return path.front().xy_m;
  if (t >= path.back().t_s) return path.back().xy_m;
  std::size_t k = 0;
  while (k + 1 < path.size() && path[k + 1].t_s <= t) ++k;
  const double u = (t - path[k].t_s) / (path[k + 1].t_s - path[k].t_s);
  return (1.0 - u) * path[k].xy_m + u * path[k + 1].xy_m;
}

double path_heading_rad(const std::vector<Waypoint>& path, double t) {
  const Eigen::Vector2d d = path_xy(path, t + kHeadingWindowS) - path_xy(path, t - kHeadingWindowS);
  if (d.norm() > 1e-9) return std::atan2(d.y(), d.x());
  // Standing still (before the start, after the end, or a pause): keep the heading of the last
  // segment that moved before t, else of the first one that moves.
  std::optional<Eigen::Vector2d> before, first;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Eigen::Vector2d s = path[k + 1].xy_m - path[k].xy_m;
    if (s.norm() <= 1e-9) continue;
    if (!first) first = s;
    if (path[k].t_s <= t) before = s;
  }
  const std::optional<Eigen::Vector2d>& use = before ? before : first;
  return use ? std::atan2(use->y(), use->x()) : 0.0;
}

}  // namespace mvskel::sim::humans
