#pragma once
// Algorithm 1's association of one detection's skeletons with the live tracks: the cost of every
// (track, skeleton) pair from the track's centroid filter predicted to the detection's stamp,
// gated before solving (a pair over the gate is forbidden, so it can neither be chosen nor push a
// valid pair out of the optimum, as the paper's gate-after-solve can), then the optimal assignment
// (Hungarian). The workspace is kept between detections: no allocation once it has grown.
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "fusion/measurement.hpp"
#include "fusion/track_pool.hpp"
#include "mvskel/core/hungarian.hpp"
#include "mvskel/tracker/fusion/fusion_settings.hpp"

namespace mvskel::tracker::fusion {

class Associator {
 public:
  // `gate` bounds the centroid's squared Mahalanobis distance (FusionGates::association).
  Associator(const AssociationSettings& settings, double gate, int max_tracks);

  // Rows: the pool's live tracks in alive() order; columns: `skeletons` (those without a centroid
  // are never assigned). Cost d^2 [+ ln det S] [+ w (1 - confidence)] where d^2 passes the gate and
  // the ground-plane distance is within max_distance_m.
  void associate(const TrackPool& tracks, std::span<const WorldSkeleton> skeletons, double t);

  // The skeleton assigned to row r, or -1.
  int assigned(std::size_t row) const { return row_to_col_[row]; }
  double cost(std::size_t row, int skeleton) const { return cost_[row * columns_ + static_cast<std::size_t>(skeleton)]; }
  double mahalanobis_sq(std::size_t row, int skeleton) const {
    return d2_[row * columns_ + static_cast<std::size_t>(skeleton)];
  }
  // Row r's centroid predicted to the stamp of the last associate().
  Eigen::Vector2d predicted_xy(std::size_t row) const { return pred_x_[row].head<2>(); }

  std::size_t reserved_bytes() const;

 private:
  AssociationSettings s_;
  double gate_;
  std::size_t columns_ = 0;
  std::vector<Eigen::Vector4d> pred_x_;
  std::vector<Eigen::Matrix4d> pred_P_;
  std::vector<double> cost_, d2_;
  std::vector<int> row_to_col_;
  core::HungarianSolver hungarian_;
};

}  // namespace mvskel::tracker::fusion
