// CLEAR MOT and identity metrics from the accumulated events (py-motmetrics' metric definitions).
#include <cmath>

#include "metrics/assignment.hpp"
#include "mvskel/eval/metrics/mot.hpp"

namespace mvskel::eval::metrics {

namespace {
double ratio(double num, double den) { return den == 0 ? std::numeric_limits<double>::quiet_NaN() : num / den; }
}  // namespace

MotSummary MotAccumulator::summary() const {
  MotSummary s;
  s.frames = frames_;
  double distance_sum = 0;
  for (const MotEvent& e : events_) {
    switch (e.type) {
      case MotEventType::Match: ++s.matches; distance_sum += e.distance; break;
      case MotEventType::Switch: ++s.switches; distance_sum += e.distance; break;
      case MotEventType::Miss: ++s.misses; break;
      case MotEventType::FalsePositive: ++s.false_positives; break;
      case MotEventType::Transfer: ++s.transfers; break;
      case MotEventType::Ascend: ++s.ascends; break;
      case MotEventType::Migrate: ++s.migrates; break;
    }
  }
  for (const auto& [id, o] : objects_) {
    s.truth_count += o.frames;
    s.fragmentations += o.fragmentations;
    const double tracked_share = ratio(static_cast<double>(o.tracked), static_cast<double>(o.frames));
    if (tracked_share >= 0.8) ++s.mostly_tracked;
    else if (tracked_share >= 0.2) ++s.partially_tracked;
    else ++s.mostly_lost;
  }
  for (const auto& [id, n] : track_frames_) s.track_count += n;
  s.unique_truth = static_cast<int>(objects_.size());
  s.unique_tracks = static_cast<int>(track_frames_.size());

  const std::int64_t detections = s.matches + s.switches;
  // MOTA = 1 - (FN + FP + IDSW) / GT (Bernardin & Stiefelhagen 2008, eq. 3); NaN without GT.
  s.mota = 1.0 - ratio(static_cast<double>(s.misses + s.false_positives + s.switches), static_cast<double>(s.truth_count));
  if (s.truth_count == 0) s.mota = std::numeric_limits<double>::quiet_NaN();
  s.motp = ratio(distance_sum, static_cast<double>(detections));
  s.precision = ratio(static_cast<double>(detections), static_cast<double>(detections + s.false_positives));
  s.recall = ratio(static_cast<double>(detections), static_cast<double>(s.truth_count));

  // Identity metrics (Ristani et al. 2016): one global one-to-one GT id <-> track id assignment
  // maximising the frames in which the pair was pairable (within the gate); IDTP is that total.
  // Every pair is allowed (weight 0 when never pairable): a pure maximum-weight matching, not the
  // per-frame rule that first maximises the number of pairs.
  std::vector<int> truth_ids, track_ids;
  for (const auto& [id, o] : objects_) truth_ids.push_back(id);
  for (const auto& [id, n] : track_frames_) track_ids.push_back(id);
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(truth_ids.size()),
                                                   static_cast<Eigen::Index>(track_ids.size()), 0.0);
  for (std::size_t i = 0; i < truth_ids.size(); ++i)
    for (std::size_t k = 0; k < track_ids.size(); ++k) {
      const auto it = pairable_frames_.find({truth_ids[i], track_ids[k]});
      if (it != pairable_frames_.end())
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = -static_cast<double>(it->second);
    }
  for (const auto& [i, k] : min_cost_assignment(cost)) {
    if (cost(i, k) == 0.0) continue;
    s.idtp += pairable_frames_.at({truth_ids[i], track_ids[k]});
    s.id_assignment.emplace_back(truth_ids[i], track_ids[k]);
  }
  s.idfn = s.truth_count - s.idtp;
  s.idfp = s.track_count - s.idtp;
  s.idp = ratio(static_cast<double>(s.idtp), static_cast<double>(s.idtp + s.idfp));
  s.idr = ratio(static_cast<double>(s.idtp), static_cast<double>(s.idtp + s.idfn));
  s.idf1 = ratio(2.0 * static_cast<double>(s.idtp), static_cast<double>(s.truth_count + s.track_count));
  return s;
}

}  // namespace mvskel::eval::metrics
