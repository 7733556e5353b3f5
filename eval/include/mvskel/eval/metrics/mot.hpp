#pragma once
// Tracking metrics: CLEAR MOT (Bernardin & Stiefelhagen 2008: MOTA, MOTP), identity metrics
// (Ristani et al. 2016: IDF1, IDP, IDR), id switches, fragmentations and mostly tracked / lost,
// with the event rules of py-motmetrics' MOTAccumulator so that our figures can be compared with
// the field's reference implementations (docs/metrics.md).
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mvskel/core/ground_truth.hpp"
#include "mvskel/eval/metrics/pose_metrics.hpp"

namespace mvskel::eval::metrics {

enum class MotEventType : std::uint8_t {
  Match,          // GT object paired with a track, same pairing as before (or its first)
  Switch,         // paired with a track other than the one it was last paired with
  Miss,           // GT object not paired (a false negative)
  FalsePositive,  // track not paired
  Transfer,       // extra event beside a Match/Switch: the track was last paired with another object
  Ascend,         // extra event beside a Switch: the new track was never paired before
  Migrate,        // extra event beside a Transfer: the object was never paired before
};
std::string_view mot_event_name(MotEventType t);  // "MATCH", "SWITCH", "MISS", "FP", ...

struct MotEvent {
  std::int64_t frame = 0;
  MotEventType type = MotEventType::Match;
  int truth_id = -1;   // -1 for FalsePositive
  int track_id = -1;   // -1 for Miss
  double distance = std::numeric_limits<double>::quiet_NaN();  // NaN for Miss / FalsePositive
};

struct MotSummary {
  std::int64_t frames = 0;
  std::int64_t truth_count = 0;        // GT object-frames (py-motmetrics num_objects)
  std::int64_t track_count = 0;        // track-frames (num_predictions)
  std::int64_t matches = 0;            // Match events (num_matches; switches are counted apart)
  std::int64_t switches = 0;           // id switches (num_switches)
  std::int64_t misses = 0;             // FN
  std::int64_t false_positives = 0;    // FP
  std::int64_t transfers = 0, ascends = 0, migrates = 0;
  std::int64_t fragmentations = 0;     // tracked -> missed transitions inside each object's tracked span
  int unique_truth = 0;                // distinct GT ids
  int unique_tracks = 0;               // distinct track ids
  int mostly_tracked = 0;              // objects tracked in >= 80 % of their frames
  int partially_tracked = 0;
  int mostly_lost = 0;                 // tracked in < 20 %
  double mota = 0.0;                   // 1 - (FN + FP + IDSW) / GT
  double motp = 0.0;                   // mean distance over Match + Switch pairs (input units)
  std::int64_t idtp = 0, idfp = 0, idfn = 0;
  double idf1 = 0.0, idp = 0.0, idr = 0.0;
  double precision = 0.0, recall = 0.0;
  // The global GT id -> track id assignment behind the identity metrics.
  std::vector<std::pair<int, int>> id_assignment;
};

// Per-frame event generation, py-motmetrics' rules (MOTAccumulator.update):
//  1. A GT object still pairable (finite distance) with the track it was last paired with keeps
//     it, even when a cheaper pairing exists ("prefer history").
//  2. The remaining objects and tracks are paired by a minimum-cost assignment over the allowed
//     (finite) distances; a pairing that differs from the object's last one is a Switch when the
//     object was seen within max_switch_frames, otherwise a Match.
//  3. Unpaired objects are Misses, unpaired tracks False Positives.
class MotAccumulator {
 public:
  explicit MotAccumulator(double max_switch_frames = std::numeric_limits<double>::infinity());

  // distance(i, k): between truth_ids[i] and track_ids[k]; NaN or inf forbids the pair. Frames
  // must be given in increasing order. Ids must be unique within a frame.
  void update(std::int64_t frame, std::span<const int> truth_ids, std::span<const int> track_ids,
              const Eigen::MatrixXd& distance);

  // Convenience: Euclidean distances between centroids (metres), pairs farther than gate_m
  // forbidden. (py-motmetrics' norm2squared_matrix gates the squared distance with
  // max_d2 = gate^2, the same pairs; here MOTP stays in metres, not squared metres.)
  void update_positions(std::int64_t frame, std::span<const int> truth_ids,
                        std::span<const Eigen::Vector3d> truth_positions_m, std::span<const int> track_ids,
                        std::span<const Eigen::Vector3d> track_positions_m, double gate_m);

  // Convenience: ground-truth persons (ids = person_id) against estimated people (ids = track
  // ids) on their centroids (person_centroid_m). Estimates without any valid joint are absent.
  void update_people(std::int64_t frame, std::span<const core::PersonPose> truth,
                     std::span<const EstimatedPerson> estimates, double gate_m);

  const std::vector<MotEvent>& events() const { return events_; }
  MotSummary summary() const;

 private:
  struct ObjectState {
    std::int64_t frames = 0;           // frames the object was present
    std::int64_t tracked = 0;          // of which paired (Match or Switch)
    std::int64_t fragmentations = 0;
    bool ever_tracked = false;
    bool missed_since_tracked = false;
  };
  double max_switch_frames_;
  std::vector<MotEvent> events_;
  std::int64_t frames_ = 0;
  std::int64_t last_frame_ = std::numeric_limits<std::int64_t>::min();
  std::map<int, int> last_track_of_truth_;       // py-motmetrics' m
  std::map<int, int> last_truth_of_track_;       // res_m
  std::map<int, std::int64_t> last_seen_frame_;  // last_occurrence
  std::map<int, std::int64_t> last_matched_frame_;  // last_match
  std::map<int, std::int64_t> track_history_;       // hypHistory
  std::map<int, ObjectState> objects_;
  std::map<int, std::int64_t> track_frames_;
  // Frames in which (truth, track) had a finite distance: the identity metrics' co-occurrences.
  std::map<std::pair<int, int>, std::int64_t> pairable_frames_;
};

}  // namespace mvskel::eval::metrics
