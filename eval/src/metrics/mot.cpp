// MOT event generation with py-motmetrics' rules (mot.hpp, docs/metrics.md).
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
      throw core::InputError(std::string("MOT update: ") + what + " id " + std::to_string(id) + " appears twice in one frame");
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

}  // namespace mvskel::eval::metrics
