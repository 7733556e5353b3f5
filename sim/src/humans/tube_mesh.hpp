#pragma once
// Closed, skinned tubes and ellipsoids: the pieces of the procedural mannequin. A tube runs along
// a polyline of keys with elliptical rings, hemispherical caps at both ends and ring weights that
// blend the two bones smoothly across each interior key (no seam, no collapse when it bends).
#include <vector>

#include "humans/human_model.hpp"

namespace mvskel::sim::humans {

struct TubeKey {
  Eigen::Vector3d p;
  double rx = 0.05, ry = 0.05;  // half-axes along the ring frame's u (towards `ref`) and v = t x u
  double blend_m = 0.0;         // half-width of the bone blend across this key (interior keys)
};

struct TubeSegment {  // between key i and key i + 1
  int skin_bone = 0;
  core::BodyPart part = core::BodyPart::None;
  Rgb8 colour;
};

struct Tube {
  std::vector<TubeKey> keys;
  std::vector<TubeSegment> segments;  // keys.size() - 1
  Eigen::Vector3d ref = Eigen::Vector3d::UnitX();  // ring frame reference direction
  int around = 16;
  double ring_spacing_m = 0.03;
  int cap_rings = 4;
};

// Appends the tube to `body` (rest mesh + influences). Normals are left for finish_normals().
void append_tube(const Tube& tube, SkinnedBody& body);

// Appends an ellipsoid with the given half-axes along the axes of `R` (columns), rigid to one bone.
void append_ellipsoid(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& half_axes,
                      int rings, int around, int skin_bone, core::BodyPart part, Rgb8 colour, SkinnedBody& body);

// Area-weighted vertex normals of the rest mesh.
void finish_normals(TriangleMesh& mesh);

}  // namespace mvskel::sim::humans
