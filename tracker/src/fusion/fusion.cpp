// The fusion node: the parts in order for each applied detection (Algorithm 1). docs/fusion.md
// gives the equations; each part's header says why it works as it does.
//   detection_buffer  stamp-ordered buffer and late window
//   measurement       skeletons to the world frame, with their measurement covariances
//   association       centroid costs, gating, Hungarian
//   track_update      centroid and joint filters, outlier gate, left/right check
//   track_pool        the track set: creation, ids, timeouts
//   track_output      what a track says at any instant
#include "mvskel/tracker/fusion/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "fusion/association.hpp"
#include "fusion/detection_buffer.hpp"
#include "fusion/measurement.hpp"
#include "fusion/track_output.hpp"
#include "fusion/track_pool.hpp"
#include "fusion/track_update.hpp"
#include "mvskel/core/error.hpp"

namespace mvskel::tracker::fusion {
namespace {

// People per detection reserved for up front, so memory stays flat from the start unless a
// detection carries more than this.
constexpr std::size_t kReservedSkeletons = 16;

}  // namespace

struct Fusion::Impl {
  core::CameraRig rig;
  FusionSettings s;
  FusionGates gates;
  FusionHooks hooks;
  FusionStats stats;
  DetectionBuffer buffer;
  TrackPool tracks;
  Associator associator;
  TrackUpdater updater;

  // Scratch reused by every apply (grows to the largest detection seen, then stays).
  std::vector<WorldSkeleton> world;
  std::vector<char> skeleton_taken;
  std::vector<Association> associations;
  std::vector<std::uint64_t> created, removed;
  std::vector<Eigen::Vector2d> occupied_xy;

  Impl(core::CameraRig r, FusionSettings settings)
      : rig(std::move(r)),
        s(std::move(settings)),
        gates(FusionGates::of(s)),
        buffer(s.late_window_s),
        tracks(s),
        associator(s.association, gates.association, s.life_cycle.max_tracks),
        updater(s, gates, static_cast<int>(rig.cameras.size())) {
    const auto n = static_cast<std::size_t>(s.life_cycle.max_tracks);
    world.resize(kReservedSkeletons);
    skeleton_taken.reserve(kReservedSkeletons);
    associations.reserve(kReservedSkeletons);
    occupied_xy.reserve(n + kReservedSkeletons);
    for (auto* v : {&created, &removed}) v->reserve(n);
  }

  bool push(const core::Detection& d) {
    if (d.camera_index < 0 || d.camera_index >= static_cast<int>(rig.cameras.size()))
      throw core::InputError("detection camera_index " + std::to_string(d.camera_index) + " is not in the rig (" +
                             std::to_string(rig.cameras.size()) + " cameras)");
    if (!std::isfinite(d.stamp_s)) throw core::InputError("detection stamp_s is not finite");
    ++stats.detections_received;
    if (!buffer.push(d)) {
      ++stats.detections_dropped_late;
      return false;
    }
    drain(buffer.watermark());
    return true;
  }

  void drain(double until) {
    buffer.drain(until, [this](const core::Detection& d) { apply(d); });
  }

  void apply(const core::Detection& d) {
    const double t = d.stamp_s;
    if (hooks.before_apply) hooks.before_apply(t);
    ++stats.detections_applied;
    associations.clear();
    created.clear();
    removed.clear();
    tracks.remove_timed_out(t, removed);
    stats.tracks_removed += removed.size();

    const int ns = static_cast<int>(d.skeletons.size());
    if (world.size() < static_cast<std::size_t>(ns)) world.resize(static_cast<std::size_t>(ns));
    const core::RigCamera& cam = rig.cameras[static_cast<std::size_t>(d.camera_index)];
    for (int j = 0; j < ns; ++j) {
      to_world(d.skeletons[j], cam, s.joint_filter.noise, s.association.centroid_sigma_m, world[j]);
      if (!world[j].has_centroid) ++stats.skeletons_unusable;
    }
    stats.skeletons_received += static_cast<std::uint64_t>(ns);

    associator.associate(tracks, std::span<const WorldSkeleton>(world.data(), static_cast<std::size_t>(ns)), t);
    for (std::size_t r = 0; r < tracks.alive().size(); ++r) {
      const int j = associator.assigned(r);
      if (j < 0) continue;
      TrackState& tr = tracks.at(tracks.alive()[r]);
      associations.push_back({j, tr.id, associator.cost(r, j), associator.mahalanobis_sq(r, j)});
      updater.update(tr, world[j], t, stats);
      ++stats.skeletons_associated;
    }
    create_tracks(t, ns);
    stats.max_tracks_alive = std::max(stats.max_tracks_alive, tracks.alive().size());

    if (hooks.after_apply) {
      FusionUpdate u;
      u.detection = &d;
      u.associations = associations;
      u.created_track_ids = created;
      u.removed_track_ids = removed;
      hooks.after_apply(u);
    }
  }

  // Whether most of the skeleton's lifted joints (more than half) lie within duplicate_radius_m of
  // the same joint, or its mirror, of a live track, each track's running filter predicted to t at
  // constant velocity. Two bodies' joints are no closer than their centres (duplicate_radius_m), so
  // such a skeleton is a tracked person seen again: split by the 2D detector, or assembled from two
  // people's joints where they overlap in this view, which puts its centroid between them and out
  // of reach of the centroid check. A new person's joints are where no track's are.
  bool explained_by_tracks(const WorldSkeleton& w, double t) const {
    const double r2 = s.life_cycle.duplicate_radius_m * s.life_cycle.duplicate_radius_m;
    int lifted = 0, explained = 0;
    for (int i = 0; i < core::kNumJoints; ++i) {
      const WorldJoint& z = w.joints[i];
      if (!z.valid) continue;
      ++lifted;
      const int mirror = core::index(core::mirror(static_cast<core::Joint>(i)));
      bool near = false;
      for (std::size_t r = 0; r < tracks.alive().size() && !near; ++r) {
        const TrackState& tr = tracks.at(tracks.alive()[r]);
        for (const int k : {i, mirror}) {
          if (!joint_running(tr, k, t, s.joint_filter)) continue;
          const JointUkf& f = tr.ukf[k];
          const Eigen::Vector3d p = f.x().head<3>() + f.x().tail<3>() * std::max(0.0, t - f.stamp_s());
          near = near || (p - z.p_world_m).squaredNorm() <= r2;
        }
      }
      explained += near ? 1 : 0;
    }
    return 2 * explained > lifted;
  }

  // The life cycle's start: an unassociated skeleton confident and complete enough, and not too
  // close to a live track or one started from this same detection, starts a track.
  void create_tracks(double t, int ns) {
    skeleton_taken.assign(static_cast<std::size_t>(ns), 0);
    for (const Association& a : associations) skeleton_taken[static_cast<std::size_t>(a.skeleton_index)] = 1;
    // Positions no new track may start near: every live track (at its predicted or just-updated
    // centroid) and every track created from this detection.
    occupied_xy.clear();
    for (std::size_t r = 0; r < tracks.alive().size(); ++r)
      occupied_xy.push_back(associator.assigned(r) < 0 ? associator.predicted_xy(r)
                                                       : Eigen::Vector2d(tracks.at(tracks.alive()[r]).centroid.x().head<2>()));
    const LifeCycleSettings& lc = s.life_cycle;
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
      if (explained_by_tracks(w, t)) {
        ++stats.skeletons_explained;
        continue;
      }
      TrackState* tr = tracks.start(t);
      if (tr == nullptr) {
        ++stats.tracks_refused_full;
        continue;
      }
      // The first skeleton starts the centroid filter and initialises the joints.
      tr->centroid.initialise(t, w.centroid_xy_m, w.centroid_R_m2, s.association.centroid_velocity_variance_m2ps2);
      updater.update_joints(*tr, w, t, stats);
      created.push_back(tr->id);
      occupied_xy.push_back(w.centroid_xy_m);
      ++stats.tracks_created;
    }
  }
};

Fusion::Fusion(core::CameraRig rig, FusionSettings settings)
    : impl_(std::make_unique<Impl>(std::move(rig), std::move(settings))) {}
Fusion::~Fusion() = default;

void Fusion::set_hooks(FusionHooks hooks) { impl_->hooks = std::move(hooks); }
bool Fusion::push(const core::Detection& d) { return impl_->push(d); }
void Fusion::flush() { impl_->drain(std::numeric_limits<double>::infinity()); }

void Fusion::advance_to(double now_s) {
  if (!std::isfinite(now_s)) throw std::invalid_argument("Fusion::advance_to: now_s is not finite");
  impl_->buffer.advance_to(now_s);
  impl_->drain(impl_->buffer.watermark());
}

double Fusion::next_release_s() const { return impl_->buffer.oldest_s() + impl_->s.late_window_s; }

void Fusion::tracks_at(double t, std::vector<core::TrackEstimate>& out) const {
  std::size_t n = 0;
  for (int slot : impl_->tracks.alive()) {
    const TrackState& tr = impl_->tracks.at(slot);
    if (!impl_->tracks.alive_at(tr, t)) continue;
    if (out.size() <= n) out.resize(n + 1);
    estimate_track(tr, t, impl_->s, impl_->gates, out[n]);
    // A track with nothing to say at t (every joint unseen too long or too uncertain) is not an
    // estimate of anyone: left out until a joint is seen again.
    const auto& joints = out[n].joints;
    if (std::any_of(joints.begin(), joints.end(), [](const core::JointEstimate& j) { return j.present; })) ++n;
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
double Fusion::gate() const { return impl_->gates.association; }
std::size_t Fusion::tracks_alive() const { return impl_->tracks.alive().size(); }
std::size_t Fusion::buffered() const { return impl_->buffer.size(); }

std::size_t Fusion::reserved_bytes() const {
  const Impl& m = *impl_;
  return m.tracks.reserved_bytes() + m.buffer.reserved_bytes() + m.associator.reserved_bytes() +
         m.world.capacity() * sizeof(WorldSkeleton) + m.skeleton_taken.capacity() +
         m.associations.capacity() * sizeof(Association) +
         (m.created.capacity() + m.removed.capacity()) * sizeof(std::uint64_t) +
         m.occupied_xy.capacity() * sizeof(Eigen::Vector2d);
}

}  // namespace mvskel::tracker::fusion
