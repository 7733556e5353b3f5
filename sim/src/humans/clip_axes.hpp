#pragma once
// A clip's or mesh's axes as written in rig maps and landmark files (`up: +y`, `forward: +z`).
#include <Eigen/Core>

#include "mvskel/core/yaml/reader.hpp"

namespace mvskel::sim::humans {

struct ClipAxes {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();
};

// The required keys `up` and `forward` of `r`: each one of +x -x +y -y +z -z (a diagonal or a typo
// is refused rather than guessed), forward perpendicular to up.
ClipAxes read_clip_axes(core::yaml::MapReader& r);

}  // namespace mvskel::sim::humans
