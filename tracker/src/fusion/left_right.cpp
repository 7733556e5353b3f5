// Left/right label check of a detected skeleton's limb chains (left_right.hpp).
#include "fusion/left_right.hpp"

#include <utility>

#include <Eigen/Cholesky>

namespace mvskel::tracker::fusion {
namespace {

double mahalanobis_sq(const JointPrediction& pred, const WorldJoint& z) {
  const Eigen::Vector3d nu = z.p_world_m - pred.p_world_m;
  const Eigen::LLT<Eigen::Matrix3d> llt(pred.P_m2 + z.R_world_m2);
  return nu.dot(llt.solve(nu));
}

}  // namespace

ChainFit fit_chain(const core::JointArray<JointPrediction>& track, const WorldSkeleton& observed,
                   const LimbChain& chain) {
  ChainFit fit;
  for (std::size_t k = 0; k < chain.right.size(); ++k) {
    const int r = core::index(chain.right[k]), l = core::index(chain.left[k]);
    if (!track[r].usable || !track[l].usable) continue;
    // Each observed side of the pair is compared with its own filter and with the mirror's.
    for (const auto& [own, other] : {std::pair{r, l}, std::pair{l, r}}) {
      const WorldJoint& z = observed.joints[own];
      if (!z.valid) continue;
      const double d2_own = mahalanobis_sq(track[own], z), d2_other = mahalanobis_sq(track[other], z);
      fit.as_labelled_d2 += d2_own;
      fit.mirrored_d2 += d2_other;
      fit.closer_mirrored += d2_other < d2_own ? 1 : 0;
      ++fit.joints;
    }
  }
  return fit;
}

void mirror_chain(WorldSkeleton& skeleton, const LimbChain& chain) {
  for (std::size_t k = 0; k < chain.right.size(); ++k)
    std::swap(skeleton.joints[core::index(chain.right[k])], skeleton.joints[core::index(chain.left[k])]);
}

}  // namespace mvskel::tracker::fusion
