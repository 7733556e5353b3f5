// MOT event generation with py-motmetrics' rules, and CLEAR MOT and identity metrics from the
// accumulated events with its metric definitions (docs/metrics.md).
#include "mvskel/eval/metrics/mot.hpp"

#include <cmath>
#include <set>
#include <string>

#include "metrics/assignment.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::eval::metrics {

std::string_view mot_event_name(MotEventType t) {
  switch (t) {
    case MotEventType::Match: return "MATCH";
    case MotEventType::Switch: return "SWITCH";
    case MotEventType::Miss: return "MISS";
    case MotEventType::FalsePositive: return "FP";
    case MotEventType::Transfer: return "TRANSFER";
    case MotEventType::Ascend: return "ASCEND";
    case MotEventType::Migrate: return "MIGRATE";
  }
  return "?";
}

MotAccumulator::MotAccumulator(double max_switch_frames) : max_switch_frames_(max_switch_frames) {}

namespace {
void require_unique(std::span<const int> ids, const char* what) {
  std::set<int> seen;
  for (int id : ids)
    if (!seen.insert(id).second)
      throw core::InputError(std::string("MOT update: ") + what + " id " + std::to_string(id) +
                             " appears twice in one frame");
}
}  // namespace

void MotAccumulator::update(std::int64_t frame, std::span<const int> truth_ids, std::span<const int> track_ids,
                            const Eigen::MatrixXd& distance) {
  const auto no = static_cast<Eigen::Index>(truth_ids.size()), nh = static_cast<Eigen::Index>(track_ids.size());
  if (distance.rows() != no || distance.cols() != nh)
    throw core::InputError("MOT update: distance matrix is " + std::to_string(distance.rows()) + "x" +
                     std::to_string(distance.cols()) + ", expected " + std::to_string(no) + "x" + std::to_string(nh));
  if (frame <= last_frame_)
    throw core::InputError("MOT update: frame " + std::to_string(frame) + " does not follow frame " +
                     std::to_string(last_frame_));
  require_unique(truth_ids, "truth");
  require_unique(track_ids, "track");
  last_frame_ = frame;
  ++frames_;

  // Co-occurrence counts for the identity metrics (py-motmetrics' RAW events).
  for (Eigen::Index i = 0; i < no; ++i) {
    ++objects_[truth_ids[i]].frames;
    for (Eigen::Index k = 0; k < nh; ++k)
      if (std::isfinite(distance(i, k))) ++pairable_frames_[{truth_ids[i], track_ids[k]}];
  }
  for (int h : track_ids) ++track_frames_[h];

  std::vector<char> truth_paired(no, 0), track_paired(nh, 0);
  auto mark_tracked = [&](int o) {
    ObjectState& s = objects_[o];
    ++s.tracked;
    if (s.missed_since_tracked) ++s.fragmentations;  // a miss run between two tracked frames
    s.missed_since_tracked = false;
    s.ever_tracked = true;
  };

  if (no > 0 && nh > 0) {
    // 1. Keep the previous pairing wherever it is still allowed.
    for (Eigen::Index i = 0; i < no; ++i) {
      const auto prev = last_track_of_truth_.find(truth_ids[i]);
      if (prev == last_track_of_truth_.end()) continue;
      for (Eigen::Index k = 0; k < nh; ++k) {
        if (track_paired[k] || track_ids[k] != prev->second) continue;
        if (std::isfinite(distance(i, k))) {
          truth_paired[i] = track_paired[k] = 1;
          events_.push_back({frame, MotEventType::Match, truth_ids[i], track_ids[k], distance(i, k)});
          last_matched_frame_[truth_ids[i]] = frame;
          track_history_[track_ids[k]] = frame;
          mark_tracked(truth_ids[i]);
        }
        break;
      }
    }
    // 2. Minimum-cost assignment of the rest.
    Eigen::MatrixXd rest = distance;
    for (Eigen::Index i = 0; i < no; ++i)
      for (Eigen::Index k = 0; k < nh; ++k)
        if (truth_paired[i] || track_paired[k]) rest(i, k) = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [ii, kk] : min_cost_assignment(rest)) {
      const int o = truth_ids[ii], h = track_ids[kk];
      const double d = rest(ii, kk);
      const auto prev = last_track_of_truth_.find(o);
      const bool is_switch = prev != last_track_of_truth_.end() && prev->second != h &&
                             std::abs(static_cast<double>(frame - last_seen_frame_.at(o))) <= max_switch_frames_;
      if (is_switch && !track_history_.contains(h)) events_.push_back({frame, MotEventType::Ascend, o, h, d});
      const auto prev_truth = last_truth_of_track_.find(h);
      if (prev_truth != last_truth_of_track_.end() && prev_truth->second != o) {
        if (!last_matched_frame_.contains(o)) events_.push_back({frame, MotEventType::Migrate, o, h, d});
        events_.push_back({frame, MotEventType::Transfer, o, h, d});
      }
      track_history_[h] = frame;
      last_matched_frame_[o] = frame;
      events_.push_back({frame, is_switch ? MotEventType::Switch : MotEventType::Match, o, h, d});
      truth_paired[ii] = track_paired[kk] = 1;
      last_track_of_truth_[o] = h;
      last_truth_of_track_[h] = o;
      mark_tracked(o);
    }
  }
  // 3.-4. Misses and false positives.
  for (Eigen::Index i = 0; i < no; ++i)
    if (!truth_paired[i]) {
      events_.push_back({frame, MotEventType::Miss, truth_ids[i], -1, std::numeric_limits<double>::quiet_NaN()});
      ObjectState& s = objects_[truth_ids[i]];
      if (s.ever_tracked) s.missed_since_tracked = true;
    }
  for (Eigen::Index k = 0; k < nh; ++k)
    if (!track_paired[k])
      events_.push_back({frame, MotEventType::FalsePositive, -1, track_ids[k], std::numeric_limits<double>::quiet_NaN()});
  for (int o : truth_ids) last_seen_frame_[o] = frame;
}

void MotAccumulator::update_positions(std::int64_t frame, std::span<const int> truth_ids,
                                      std::span<const Eigen::Vector3d> truth_positions_m,
                                      std::span<const int> track_ids,
                                      std::span<const Eigen::Vector3d> track_positions_m, double gate_m) {
  if (truth_ids.size() != truth_positions_m.size() || track_ids.size() != track_positions_m.size())
    throw core::InputError("MOT update: ids and positions differ in length");
  Eigen::MatrixXd d(static_cast<Eigen::Index>(truth_ids.size()), static_cast<Eigen::Index>(track_ids.size()));
  for (std::size_t i = 0; i < truth_ids.size(); ++i)
    for (std::size_t k = 0; k < track_ids.size(); ++k) {
      const double dist = (truth_positions_m[i] - track_positions_m[k]).norm();
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
          dist <= gate_m ? dist : std::numeric_limits<double>::quiet_NaN();
    }
  update(frame, truth_ids, track_ids, d);
}

void MotAccumulator::update_people(std::int64_t frame, std::span<const core::PersonPose> truth,
                                   std::span<const EstimatedPerson> estimates, double gate_m) {
  std::vector<int> truth_ids, track_ids;
  std::vector<Eigen::Vector3d> truth_c, track_c;
  for (const core::PersonPose& p : truth) {
    truth_ids.push_back(p.person_id);
    truth_c.push_back(person_centroid_m(p));
  }
  for (const EstimatedPerson& e : estimates)
    if (const auto c = person_centroid_m(e)) {
      track_ids.push_back(e.id);
      track_c.push_back(*c);
    }
  update_positions(frame, truth_ids, truth_c, track_ids, track_c, gate_m);
}

// ---- summary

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
