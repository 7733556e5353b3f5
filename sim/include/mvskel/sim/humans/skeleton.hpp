#pragma once
// A bone hierarchy as assimp gives it: every node of the file is a bone (BVH joints and end
// sites, FBX / glTF nodes), so that offsets and the ancestors of the animated root are kept.
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace mvskel::sim::humans {

struct Skeleton {
  std::vector<std::string> names;           // node names, unique within a file
  std::vector<int> parent;                  // -1 for the root; a parent's index is below its child's
  std::vector<Eigen::Affine3d> rest_local;  // the node's own transform in the file (rest / bind pose)

  int size() const { return static_cast<int>(names.size()); }
  int find(std::string_view name) const;    // -1 when absent
};

// Global transforms from local ones (parents first): global[i] = global[parent[i]] * local[i].
void compose_global(const Skeleton& skeleton, const std::vector<Eigen::Affine3d>& local,
                    std::vector<Eigen::Affine3d>& global);

}  // namespace mvskel::sim::humans
