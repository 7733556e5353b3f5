#pragma once
// assimp <-> Eigen conversions shared by the humans module's loaders.
#include <assimp/scene.h>
#include <Eigen/Geometry>

#include "mvskel/sim/humans/skeleton.hpp"

namespace mvskel::sim::humans {

inline Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return Eigen::Affine3d(e);
}

// Every node of the file as a bone, parents before children.
Skeleton skeleton_from_nodes(const aiNode* root);

}  // namespace mvskel::sim::humans
