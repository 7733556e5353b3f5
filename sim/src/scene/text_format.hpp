#pragma once
// Numbers in error messages and summaries: shortest form that reads well ("0.5", "2.35", "1e-06").
#include <sstream>
#include <string>

#include <Eigen/Core>

namespace mvskel::sim::scene {

inline std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

inline std::string xyz(const Eigen::Vector3d& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ")"; }
inline std::string xy(const Eigen::Vector2d& p) { return "(" + num(p.x()) + ", " + num(p.y()) + ")"; }

}  // namespace mvskel::sim::scene
