#include "fusion/association.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace mvskel::tracker::fusion {
namespace {

// People per detection reserved for up front, so memory stays flat from the start unless a
// detection carries more than this.
constexpr std::size_t kReservedSkeletons = 16;

}  // namespace

Associator::Associator(const AssociationSettings& settings, double gate, int max_tracks)
    : s_(settings), gate_(gate) {
  const auto n = static_cast<std::size_t>(max_tracks);
  for (auto* v : {&cost_, &d2_}) v->reserve(n * kReservedSkeletons);
  pred_x_.reserve(n);
  pred_P_.reserve(n);
  row_to_col_.reserve(n);
  hungarian_.reserve(std::max(max_tracks, static_cast<int>(kReservedSkeletons)));
}

void Associator::associate(const TrackPool& tracks, std::span<const WorldSkeleton> skeletons, double t) {
  const std::size_t nt = tracks.alive().size();
  const int ns = static_cast<int>(skeletons.size());
  columns_ = skeletons.size();
  pred_x_.resize(nt);
  pred_P_.resize(nt);
  cost_.assign(nt * columns_, core::kForbidden);
  d2_.assign(nt * columns_, core::kForbidden);
  row_to_col_.assign(nt, -1);
  for (std::size_t r = 0; r < nt; ++r) {
    const TrackState& tr = tracks.at(tracks.alive()[r]);
    tr.centroid.predicted(t, s_.centroid_accel_psd_m2ps3, pred_x_[r], pred_P_[r]);
    for (int j = 0; j < ns; ++j) {
      const WorldSkeleton& w = skeletons[static_cast<std::size_t>(j)];
      if (!w.has_centroid) continue;
      const Eigen::Matrix2d S = pred_P_[r].topLeftCorner<2, 2>() + w.centroid_R_m2;
      const Eigen::Vector2d nu = w.centroid_xy_m - pred_x_[r].head<2>();
      const Eigen::LLT<Eigen::Matrix2d> llt(S);
      const double m2 = nu.dot(llt.solve(nu));
      const std::size_t k = r * columns_ + static_cast<std::size_t>(j);
      d2_[k] = m2;
      if (!(m2 <= gate_) || nu.norm() > s_.max_distance_m) continue;
      double c = m2;
      if (s_.log_det_term) c += std::log(S.determinant());
      c += s_.confidence_weight * (1.0 - static_cast<double>(w.confidence));
      cost_[k] = c;
    }
  }
  if (nt > 0 && ns > 0) hungarian_.solve(cost_, static_cast<int>(nt), ns, row_to_col_);
}

std::size_t Associator::reserved_bytes() const {
  return pred_x_.capacity() * sizeof(Eigen::Vector4d) + pred_P_.capacity() * sizeof(Eigen::Matrix4d) +
         (cost_.capacity() + d2_.capacity()) * sizeof(double) + row_to_col_.capacity() * sizeof(int);
}

}  // namespace mvskel::tracker::fusion
