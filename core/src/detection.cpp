#include "mvskel/core/detection.hpp"

namespace mvskel::core {

int DetectedSkeleton::valid_joints() const {
  int n = 0;
  for (const auto& j : joints) n += j.valid ? 1 : 0;
  return n;
}

}  // namespace mvskel::core
