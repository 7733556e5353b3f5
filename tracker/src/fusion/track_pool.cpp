#include "fusion/track_pool.hpp"

namespace mvskel::tracker::fusion {

TrackPool::TrackPool(const FusionSettings& s) : life_cycle_(s.life_cycle) {
  slots_.resize(static_cast<std::size_t>(s.life_cycle.max_tracks));
  for (TrackState& t : slots_) {
    t.ukf.fill(JointUkf(s.joint_filter.ukf));
    for (int k : s.maf_windows) {
      core::JointArray<MovingAverage> set;
      set.fill(MovingAverage(k));
      t.maf.push_back(std::move(set));
    }
  }
  alive_.reserve(slots_.size());
}

double TrackPool::timeout_s(const TrackState& t) const {
  return t.validated ? life_cycle_.timeout_validated_s : life_cycle_.timeout_unvalidated_s;
}

bool TrackPool::alive_at(const TrackState& t, double stamp_s) const {
  return !(t.created_s > stamp_s || stamp_s - t.last_seen_s > timeout_s(t));
}

void TrackPool::remove_timed_out(double t, std::vector<std::uint64_t>& removed) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < alive_.size(); ++r) {
    TrackState& tr = at(alive_[r]);
    if (t - tr.last_seen_s > timeout_s(tr)) {
      tr.alive = false;
      removed.push_back(tr.id);
    } else {
      alive_[w++] = alive_[r];
    }
  }
  alive_.resize(w);
}

TrackState* TrackPool::start(double t) {
  int slot = -1;
  for (std::size_t k = 0; k < slots_.size() && slot < 0; ++k)
    if (!slots_[k].alive) slot = static_cast<int>(k);
  if (slot < 0) return nullptr;
  TrackState& tr = at(slot);
  tr.alive = true;
  tr.id = next_id_++;
  tr.created_s = tr.last_seen_s = t;
  tr.detections = 0;
  tr.validated = false;
  for (auto& f : tr.ukf) f.reset();
  tr.joint_seen_s.fill(t);
  tr.gated_run.fill(0);
  tr.depth_refused_run.fill(0);
  tr.mirrored_run.fill(0);
  tr.bone_lengths.fill(BoneLengthSamples{});
  for (auto& set : tr.maf)
    for (auto& m : set) m.clear();
  alive_.push_back(slot);
  return &tr;
}

std::size_t TrackPool::reserved_bytes() const {
  std::size_t b = slots_.capacity() * sizeof(TrackState) + alive_.capacity() * sizeof(int);
  for (const TrackState& t : slots_) {
    b += t.maf.capacity() * sizeof(core::JointArray<MovingAverage>);
    for (const auto& set : t.maf)
      for (const auto& a : set) b += static_cast<std::size_t>(a.window()) * sizeof(Eigen::Vector3d);
  }
  return b;
}

}  // namespace mvskel::tracker::fusion
