// The fusion node: stamp-ordered buffering, association (Algorithm 1), per-joint filtering, life
// cycle. docs/fusion.md gives the equations; comments here say why a step is as it is.
#include "mvskel/tracker/fusion/fusion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "fusion/centroid_filter.hpp"
#include "fusion/left_right.hpp"
#include "fusion/measurement.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/hungarian.hpp"
#include "mvskel/tracker/fusion/chi_square.hpp"
#include "mvskel/tracker/fusion/moving_average.hpp"
#include "mvskel/tracker/fusion/ukf.hpp"

namespace mvskel::tracker::fusion {


namespace {

struct Track {
  bool alive = false;
  std::uint64_t id = 0;
  double created_s = 0.0, last_seen_s = 0.0;
  int detections = 0;
  bool validated = false;
  CentroidFilter centroid;
  core::JointArray<JointUkf> ukf;
  core::JointArray<double> joint_seen_s{};
  core::JointArray<int> gated_run{};  // consecutive observations refused by the outlier gate, per joint
  std::array<int, kLimbChains.size()> mirrored_run{};  // consecutive detections with the chain mirrored
  std::vector<core::JointArray<MovingAverage>> maf;  // one set per MAF window, allocated with the slot
};

// Buffer order: capture stamp, then camera, then frame; equal keys keep arrival order.
bool before(const core::Detection& a, const core::Detection& b) {
  if (a.stamp_s != b.stamp_s) return a.stamp_s < b.stamp_s;
  if (a.camera_index != b.camera_index) return a.camera_index < b.camera_index;
  return a.frame_index < b.frame_index;
}

}  // namespace

constexpr std::size_t kReservedSkeletons = 16;
constexpr std::size_t kReservedPending = 64;  // buffered detections: window x rate x cameras

struct Fusion::Impl {
  core::CameraRig rig;
  FusionSettings s;
  double gate = 0.0;
  double joint_gate = std::numeric_limits<double>::infinity();  // per-joint outlier gate on d^2 (3 dof)
  // Left/right check: chi-square gate on a chain's summed d^2 over n compared joints (3n dof).
  std::array<double, 2 * std::tuple_size_v<decltype(LimbChain::right)> + 1> left_right_gate{};
  core::JointArray<JointPrediction> predictions{};  // scratch of the check
  double max_output_var_m2 = 0.0;  // joint_filter.max_output_sigma_m squared
  FusionHooks hooks;
  FusionStats stats;
  std::uint64_t next_id = 1;

  std::vector<Track> slots;      // fixed pool of max_tracks
  std::vector<int> alive;        // slot indices in creation order (= id order)

  std::vector<core::Detection> pool;   // buffered detections, reused
  std::vector<int> free_pool;
  std::vector<int> queue;        // pool indices in apply order
  double newest_s = -std::numeric_limits<double>::infinity();

  // Scratch reused by every apply (grows to the largest detection seen, then stays).
  std::vector<WorldSkeleton> world;
  std::vector<Eigen::Vector4d> pred_x;
  std::vector<Eigen::Matrix4d> pred_P;
  std::vector<double> cost, d2;
  std::vector<int> row_to_col;
  std::vector<char> skeleton_taken;
  std::vector<Association> associations;
  std::vector<std::uint64_t> created, removed;
  std::vector<Eigen::Vector2d> occupied_xy;
  core::HungarianSolver hungarian;

  Impl(core::CameraRig r, FusionSettings settings) : rig(std::move(r)), s(std::move(settings)) {
    gate = chi_square_quantile(s.association.gate_probability, 2);
    if (s.joint_filter.outlier_gate_probability > 0.0)
      joint_gate = chi_square_quantile(s.joint_filter.outlier_gate_probability, 3);
    max_output_var_m2 = s.joint_filter.max_output_sigma_m * s.joint_filter.max_output_sigma_m;
    if (s.joint_filter.left_right_gate_probability > 0.0)
      for (std::size_t n = 1; n < left_right_gate.size(); ++n)
        left_right_gate[n] = chi_square_quantile(s.joint_filter.left_right_gate_probability, 3 * static_cast<int>(n));
    const int n = s.life_cycle.max_tracks;
    slots.resize(static_cast<std::size_t>(n));
    for (Track& t : slots) {
      t.ukf.fill(JointUkf(s.joint_filter.ukf));
      for (int k : s.maf_windows) {
        core::JointArray<MovingAverage> set;
        set.fill(MovingAverage(k));
        t.maf.push_back(std::move(set));
      }
    }
    alive.reserve(static_cast<std::size_t>(n));
    queue.reserve(kReservedPending);
    free_pool.reserve(kReservedPending);
    pool.reserve(kReservedPending);
    // Scratch sized for kReservedSkeletons per detection up front, so memory stays flat from the
    // start unless a detection carries more people than that.
    world.resize(kReservedSkeletons);
    for (auto* v : {&cost, &d2}) v->reserve(static_cast<std::size_t>(n) * kReservedSkeletons);
    pred_x.reserve(static_cast<std::size_t>(n));
    pred_P.reserve(static_cast<std::size_t>(n));
    row_to_col.reserve(static_cast<std::size_t>(n));
    skeleton_taken.reserve(kReservedSkeletons);
    associations.reserve(kReservedSkeletons);
    occupied_xy.reserve(static_cast<std::size_t>(n) + kReservedSkeletons);
    hungarian.reserve(std::max(n, static_cast<int>(kReservedSkeletons)));
    for (auto* v : {&created, &removed}) v->reserve(static_cast<std::size_t>(n));
  }

  // A joint's filter is running at t: started, and last seen within reset_after_s. Otherwise its
  // next observation restarts it, and it is neither output nor compared by the left/right check.
  bool joint_running(const Track& tr, int i, double t) const {
    return tr.ukf[i].initialised() && t - tr.joint_seen_s[i] <= s.joint_filter.reset_after_s;
  }

  double timeout(const Track& t) const {
    return t.validated ? s.life_cycle.timeout_validated_s : s.life_cycle.timeout_unvalidated_s;
  }

  bool push(const core::Detection& d) {
    if (d.camera_index < 0 || d.camera_index >= static_cast<int>(rig.cameras.size()))
      throw core::InputError("detection camera_index " + std::to_string(d.camera_index) + " is not in the rig (" +
                       std::to_string(rig.cameras.size()) + " cameras)");
    if (!std::isfinite(d.stamp_s)) throw core::InputError("detection stamp_s is not finite");
    ++stats.detections_received;
    if (d.stamp_s < newest_s - s.late_window_s) {
      ++stats.detections_dropped_late;
      return false;
    }
    int slot;
    if (free_pool.empty()) {
      slot = static_cast<int>(pool.size());
      pool.emplace_back();
      pool.back().skeletons.reserve(kReservedSkeletons);
      pool.back() = d;
    } else {
      slot = free_pool.back();
      free_pool.pop_back();
      pool[static_cast<std::size_t>(slot)] = d;  // copy-assignment reuses the skeleton vector
    }
    const auto pos = std::upper_bound(queue.begin(), queue.end(), slot,
                                      [&](int a, int b) { return before(pool[a], pool[b]); });
    queue.insert(pos, slot);
    newest_s = std::max(newest_s, d.stamp_s);
    drain(newest_s - s.late_window_s);
    return true;
  }

  // Applies every buffered detection with a stamp before `until` (strictly: one at exactly the
  // watermark may still be joined by a later-arriving one with the same stamp).
  void drain(double until) {
    std::size_t n = 0;
    while (n < queue.size() && pool[static_cast<std::size_t>(queue[n])].stamp_s < until) {
      apply(pool[static_cast<std::size_t>(queue[n])]);
      free_pool.push_back(queue[n]);
      ++n;
    }
    queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(n));
  }

  void apply(const core::Detection& d) {
    const double t = d.stamp_s;
    if (hooks.before_apply) hooks.before_apply(t);
    ++stats.detections_applied;
    associations.clear();
    created.clear();
    removed.clear();
    remove_timed_out(t);

    const int ns = static_cast<int>(d.skeletons.size());
    if (world.size() < static_cast<std::size_t>(ns)) world.resize(static_cast<std::size_t>(ns));
    const core::Isometry3& T = rig.cameras[static_cast<std::size_t>(d.camera_index)].T_world_colour;
    for (int j = 0; j < ns; ++j) {
      fusion::to_world(d.skeletons[j], T, s.joint_filter.noise, s.association.centroid_sigma_m, world[j]);
      if (!world[j].has_centroid) ++stats.skeletons_unusable;
    }
    stats.skeletons_received += static_cast<std::uint64_t>(ns);

    associate(t, ns);
    for (std::size_t r = 0; r < alive.size(); ++r) {
      const int j = row_to_col[r];
      if (j < 0) continue;
      Track& tr = slots[static_cast<std::size_t>(alive[r])];
      associations.push_back({j, tr.id, cost[r * ns + j], d2[r * ns + j]});
      update_track(tr, world[j], t);
      ++stats.skeletons_associated;
    }
    create_tracks(t, ns);
    stats.max_tracks_alive = std::max(stats.max_tracks_alive, alive.size());

    if (hooks.after_apply) {
      FusionUpdate u;
      u.detection = &d;
      u.associations = associations;
      u.created_track_ids = created;
      u.removed_track_ids = removed;
      hooks.after_apply(u);
    }
  }

  void remove_timed_out(double t) {
    std::size_t w = 0;
    for (std::size_t r = 0; r < alive.size(); ++r) {
      Track& tr = slots[static_cast<std::size_t>(alive[r])];
      if (t - tr.last_seen_s > timeout(tr)) {
        tr.alive = false;
        removed.push_back(tr.id);
        ++stats.tracks_removed;
      } else {
        alive[w++] = alive[r];
      }
    }
    alive.resize(w);
  }

  // Algorithm 1: cost of every (track, skeleton) pair from the centroid filter's prediction at the
  // detection's stamp, gated before solving (a pair over the gate is forbidden, so it can neither
  // be chosen nor push a valid pair out of the optimum, as the paper's gate-after-solve can).
  void associate(double t, int ns) {
    const std::size_t nt = alive.size();
    pred_x.resize(nt);
    pred_P.resize(nt);
    cost.assign(nt * static_cast<std::size_t>(ns), core::kForbidden);
    d2.assign(nt * static_cast<std::size_t>(ns), core::kForbidden);
    row_to_col.assign(nt, -1);
    for (std::size_t r = 0; r < nt; ++r) {
      const Track& tr = slots[static_cast<std::size_t>(alive[r])];
      tr.centroid.predicted(t, s.association.centroid_accel_psd_m2ps3, pred_x[r], pred_P[r]);
      for (int j = 0; j < ns; ++j) {
        const WorldSkeleton& w = world[j];
        if (!w.has_centroid) continue;
        const Eigen::Matrix2d S = pred_P[r].topLeftCorner<2, 2>() + w.centroid_R_m2;
        const Eigen::Vector2d nu = w.centroid_xy_m - pred_x[r].head<2>();
        const Eigen::LLT<Eigen::Matrix2d> llt(S);
        const double m2 = nu.dot(llt.solve(nu));
        const std::size_t k = r * ns + j;
        d2[k] = m2;
        if (!(m2 <= gate) || nu.norm() > s.association.max_distance_m) continue;
        double c = m2;
        if (s.association.log_det_term) c += std::log(S.determinant());
        c += s.association.confidence_weight * (1.0 - static_cast<double>(w.confidence));
        cost[k] = c;
      }
    }
    if (nt > 0 && ns > 0) hungarian.solve(cost, static_cast<int>(nt), ns, row_to_col);
  }

  // The left/right check (left_right.hpp): mirrors a chain of `w` that fits the track only
  // mirrored, or after repeated mirrors relabels the track's own chain instead.
  void check_left_right(Track& tr, fusion::WorldSkeleton& w, double t) {
    const auto& jf = s.joint_filter;
    for (const LimbChain& chain : kLimbChains)
      for (const auto& side : {chain.right, chain.left})
        for (core::Joint j : side) {
          const int i = core::index(j);
          JointUkf& f = tr.ukf[i];
          JointPrediction& pred = predictions[i];
          pred.usable = joint_running(tr, i, t);
          if (!pred.usable) continue;
          f.predict(t, jf.accel_psd_m2ps3);  // the update below predicts to the same stamp: dt = 0
          pred.p_world_m = f.x().head<3>();
          pred.P_m2 = f.P().topLeftCorner<3, 3>();
        }
    for (std::size_t c = 0; c < kLimbChains.size(); ++c) {
      const LimbChain& chain = kLimbChains[c];
      const fusion::ChainFit fit = fusion::fit_chain(predictions, w, chain);
      if (fit.joints == 0) continue;
      const double g = left_right_gate[static_cast<std::size_t>(fit.joints)];
      // A mirror is a chain that fails as labelled, passes mirrored, and every one of whose
      // compared joints (two at least) fits its mirror better. One wild joint fails both tests,
      // or is outvoted by its chain: the outlier gate's case, not a mirror.
      const bool mirrored = fit.joints >= 2 && fit.closer_mirrored == fit.joints && fit.as_labelled_d2 > g &&
                            fit.mirrored_d2 <= g;
      if (!mirrored) {
        tr.mirrored_run[c] = 0;
        continue;
      }
      if (++tr.mirrored_run[c] < jf.left_right_track_flip_after) {
        fusion::mirror_chain(w, chain);
        ++stats.chains_mirrored;
        continue;
      }
      // The detections keep disagreeing with the track: the track's labels are the wrong ones.
      for (std::size_t k = 0; k < chain.right.size(); ++k) {
        const int r = core::index(chain.right[k]), l = core::index(chain.left[k]);
        std::swap(tr.ukf[r], tr.ukf[l]);
        std::swap(tr.joint_seen_s[r], tr.joint_seen_s[l]);
        std::swap(tr.gated_run[r], tr.gated_run[l]);
        for (auto& set : tr.maf) std::swap(set[r], set[l]);
      }
      tr.mirrored_run[c] = 0;
      ++stats.track_chains_flipped;
    }
  }

  void update_track(Track& tr, fusion::WorldSkeleton& w, double t) {
    tr.centroid.predict(t, s.association.centroid_accel_psd_m2ps3);
    tr.centroid.update(w.centroid_xy_m, w.centroid_R_m2);
    const auto& jf = s.joint_filter;
    if (jf.left_right_gate_probability > 0.0) check_left_right(tr, w, t);
    for (int i = 0; i < core::kNumJoints; ++i) {
      const fusion::WorldJoint& z = w.joints[i];
      if (!z.valid) continue;
      JointUkf& f = tr.ukf[i];
      bool restart = !joint_running(tr, i, t);
      if (!restart) {
        f.predict(t, jf.accel_psd_m2ps3);
        const double d2 = f.update(z.p_world_m, z.R_world_m2, joint_gate);
        if (!(d2 <= joint_gate)) {
          // Refused: neither filter nor baseline sees it, and the joint does not count as seen.
          ++stats.joints_gated_out;
          if (++tr.gated_run[i] < jf.outlier_reset_after) continue;
          ++stats.joints_reset_by_gate;
          restart = true;
        }
      }
      if (restart) {
        f.initialise(t, z.p_world_m, z.R_world_m2, jf.initial_velocity_variance_m2ps2);
        for (auto& set : tr.maf) set[i].clear();
      }
      tr.gated_run[i] = 0;
      for (auto& set : tr.maf) set[i].push(z.p_world_m);
      tr.joint_seen_s[i] = std::max(tr.joint_seen_s[i], t);
    }
    ++tr.detections;
    tr.last_seen_s = std::max(tr.last_seen_s, t);
    tr.validated = tr.validated || tr.detections >= s.life_cycle.validate_after;
  }

  void create_tracks(double t, int ns) {
    skeleton_taken.assign(static_cast<std::size_t>(ns), 0);
    for (const Association& a : associations) skeleton_taken[static_cast<std::size_t>(a.skeleton_index)] = 1;
    // Positions no new track may start near: every live track (at its predicted or just-updated
    // centroid) and every track created from this detection.
    occupied_xy.clear();
    for (int slot : alive) occupied_xy.push_back(slots[static_cast<std::size_t>(slot)].centroid.x().head<2>());
    for (std::size_t r = 0; r < alive.size(); ++r)
      if (row_to_col[r] < 0) occupied_xy[r] = pred_x[r].head<2>();
    const auto& lc = s.life_cycle;
    for (int j = 0; j < ns; ++j) {
      WorldSkeleton& w = world[j];
      if (skeleton_taken[static_cast<std::size_t>(j)] || !w.has_centroid) continue;
      if (static_cast<double>(w.confidence) < lc.min_confidence || w.valid_joints < lc.min_valid_joints) {
        ++stats.skeletons_rejected;
        continue;
      }
      bool duplicate = false;
      for (const auto& xy : occupied_xy) duplicate = duplicate || (xy - w.centroid_xy_m).norm() < lc.duplicate_radius_m;
      if (duplicate) {
        ++stats.skeletons_duplicate;
        continue;
      }
      int slot = -1;
      for (std::size_t k = 0; k < slots.size() && slot < 0; ++k)
        if (!slots[k].alive) slot = static_cast<int>(k);
      if (slot < 0) {
        ++stats.tracks_refused_full;
        continue;
      }
      Track& tr = slots[static_cast<std::size_t>(slot)];
      tr.alive = true;
      tr.id = next_id++;
      tr.created_s = tr.last_seen_s = t;
      tr.detections = 0;
      tr.validated = false;
      for (auto& f : tr.ukf) f.reset();
      tr.joint_seen_s.fill(t);
      tr.gated_run.fill(0);
      tr.mirrored_run.fill(0);
      for (auto& set : tr.maf)
        for (auto& m : set) m.clear();
      tr.centroid.initialise(t, w.centroid_xy_m, w.centroid_R_m2, s.association.centroid_velocity_variance_m2ps2);
      // The first skeleton initialises the joints (update_track does so for never-initialised
      // filters) without a second centroid update.
      const CentroidFilter c = tr.centroid;
      update_track(tr, w, t);
      tr.centroid = c;
      alive.push_back(slot);
      created.push_back(tr.id);
      occupied_xy.push_back(w.centroid_xy_m);
      ++stats.tracks_created;
    }
  }

  void estimate(const Track& tr, double t, core::TrackEstimate& e) const {
    e.id = tr.id;
    e.stamp_s = t;
    e.created_s = tr.created_s;
    e.last_seen_s = tr.last_seen_s;
    e.detections = tr.detections;
    e.validated = tr.validated;
    CentroidFilter::State cx;
    CentroidFilter::Covariance cP;
    tr.centroid.predicted(t, s.association.centroid_accel_psd_m2ps3, cx, cP);
    e.centroid_xy_m = cx.head<2>();
    e.centroid_v_xy_mps = cx.tail<2>();
    const double ref2 = s.confidence.sigma_ref_m * s.confidence.sigma_ref_m;
    for (int i = 0; i < core::kNumJoints; ++i) {
      core::JointEstimate& je = e.joints[i];
      const double unseen = t - tr.joint_seen_s[i];
      je.present = joint_running(tr, i, t);
      JointUkf::State x;
      JointUkf::Covariance P;
      if (je.present) {
        tr.ukf[i].predicted(t, s.joint_filter.accel_psd_m2ps3, x, P);
        // A joint extrapolated until the filter no longer knows where it is is not an estimate.
        je.present = P.topLeftCorner<3, 3>().trace() / 3.0 <= max_output_var_m2;
      }
      if (!je.present) {
        je = core::JointEstimate{};
        continue;
      }
      je.p_world_m = x.head<3>();
      je.v_world_mps = x.tail<3>();
      je.cov_p_m2 = P.topLeftCorner<3, 3>();
      je.last_seen_s = tr.joint_seen_s[i];
      je.confidence = std::exp(-std::max(0.0, unseen) / s.confidence.recency_tau_s) * ref2 /
                      (ref2 + je.cov_p_m2.trace() / 3.0);
    }
    e.baselines.resize(tr.maf.size());
    for (std::size_t b = 0; b < tr.maf.size(); ++b) {
      core::BaselineEstimate& be = e.baselines[b];
      be.window = s.maf_windows[b];
      for (int i = 0; i < core::kNumJoints; ++i) {
        core::BaselineJoint& bj = be.joints[i];
        const MovingAverage& m = tr.maf[b][i];
        bj.present = e.joints[i].present && m.count() > 0;
        bj.samples = bj.present ? m.count() : 0;
        bj.p_world_m = bj.present ? m.mean() : Eigen::Vector3d::Zero();
      }
    }
  }
};

Fusion::Fusion(core::CameraRig rig, FusionSettings settings)
    : impl_(std::make_unique<Impl>(std::move(rig), std::move(settings))) {}
Fusion::~Fusion() = default;

void Fusion::set_hooks(FusionHooks hooks) { impl_->hooks = std::move(hooks); }
bool Fusion::push(const core::Detection& d) { return impl_->push(d); }
void Fusion::flush() { impl_->drain(std::numeric_limits<double>::infinity()); }

void Fusion::tracks_at(double t, std::vector<core::TrackEstimate>& out) const {
  std::size_t n = 0;
  for (int slot : impl_->alive) {
    const Track& tr = impl_->slots[static_cast<std::size_t>(slot)];
    if (tr.created_s > t || t - tr.last_seen_s > impl_->timeout(tr)) continue;
    if (out.size() <= n) out.resize(n + 1);
    impl_->estimate(tr, t, out[n++]);
  }
  out.resize(n);
}

std::vector<core::TrackEstimate> Fusion::tracks_at(double t) const {
  std::vector<core::TrackEstimate> out;
  tracks_at(t, out);
  return out;
}

const FusionStats& Fusion::stats() const { return impl_->stats; }
const FusionSettings& Fusion::settings() const { return impl_->s; }
double Fusion::gate() const { return impl_->gate; }
std::size_t Fusion::tracks_alive() const { return impl_->alive.size(); }
std::size_t Fusion::buffered() const { return impl_->queue.size(); }

std::size_t Fusion::reserved_bytes() const {
  const Impl& m = *impl_;
  std::size_t b = m.slots.capacity() * sizeof(Track);
  for (const Track& t : m.slots) {
    b += t.maf.capacity() * sizeof(core::JointArray<MovingAverage>);
    for (const auto& set : t.maf)
      for (const auto& a : set) b += static_cast<std::size_t>(a.window()) * sizeof(Eigen::Vector3d);
  }
  b += m.pool.capacity() * sizeof(core::Detection);
  for (const core::Detection& d : m.pool) b += d.skeletons.capacity() * sizeof(core::DetectedSkeleton) + d.camera_name.capacity();
  b += (m.free_pool.capacity() + m.queue.capacity() + m.alive.capacity() + m.row_to_col.capacity()) * sizeof(int);
  b += m.world.capacity() * sizeof(WorldSkeleton) + m.pred_x.capacity() * sizeof(Eigen::Vector4d) +
       m.pred_P.capacity() * sizeof(Eigen::Matrix4d) + (m.cost.capacity() + m.d2.capacity()) * sizeof(double) +
       m.skeleton_taken.capacity() + m.associations.capacity() * sizeof(Association) +
       (m.created.capacity() + m.removed.capacity()) * sizeof(std::uint64_t) +
       m.occupied_xy.capacity() * sizeof(Eigen::Vector2d);
  return b;
}

}  // namespace mvskel::tracker::fusion
