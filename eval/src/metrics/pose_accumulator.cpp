// Accumulation of pose metrics over a run, one accumulator per method (docs/metrics.md).
#include <cmath>
#include <stdexcept>

#include "mvskel/eval/metrics/pose_accumulator.hpp"

namespace mvskel::eval::metrics {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double nearest_camera_m(const core::CameraRig& rig, const Eigen::Vector3d& p_world) {
  double best = kNaN;
  for (const auto& cam : rig.cameras) {
    const double d = (cam.T_world_colour.translation() - p_world).norm();
    if (!(d >= best)) best = d;  // also replaces the initial NaN
  }
  return best;
}
// in_camera_view with the camera's world-to-colour and world-to-depth transforms given, so that
// cameras_viewing inverts them once per camera rather than once per joint.
bool in_view(const core::RigCamera& camera, const core::Isometry3& T_colour_world, const core::Isometry3& T_depth_world,
             const Eigen::Vector3d& p_world_m, const DepthRange& range) {
  const Eigen::Vector3d p_colour = T_colour_world * p_world_m;
  const Eigen::Vector3d p_depth = T_depth_world * p_world_m;
  if (!(p_colour.z() > 0.0) || !(p_depth.z() > 0.0)) return false;
  if (p_depth.z() < range.min_m || p_depth.z() > range.max_m) return false;
  return camera.calib.colour.contains(core::project(camera.calib.colour, p_colour)) &&
         camera.calib.depth.contains(core::project(camera.calib.depth, p_depth));
}
}  // namespace

bool in_camera_view(const core::RigCamera& camera, const Eigen::Vector3d& p_world_m, const DepthRange& range) {
  return in_view(camera, camera.T_world_colour.inverse(), camera.T_world_depth().inverse(), p_world_m, range);
}

int cameras_viewing(const core::CameraRig& rig, const core::PersonPose& person, std::span<const DepthRange> ranges) {
  if (!ranges.empty() && ranges.size() != rig.cameras.size())
    throw std::logic_error("cameras_viewing: " + std::to_string(ranges.size()) + " depth ranges for a rig of " +
                           std::to_string(rig.cameras.size()) + " cameras");
  int viewing = 0;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const core::RigCamera& camera = rig.cameras[c];
    const DepthRange range = ranges.empty() ? DepthRange{} : ranges[c];
    const core::Isometry3 T_colour_world = camera.T_world_colour.inverse();
    const core::Isometry3 T_depth_world = camera.T_world_depth().inverse();
    int joints = 0;
    for (int j = 0; j < core::kNumJoints; ++j)
      if (in_view(camera, T_colour_world, T_depth_world, person.p_world_m[j], range)) ++joints;
    if (joints >= kMinJointsInView) ++viewing;
  }
  return viewing;
}

double JointSummary::coverage() const {
  return truth_count == 0 ? kNaN : static_cast<double>(covered_count) / static_cast<double>(truth_count);
}

double JointSummary::pck(std::size_t k) const {
  if (truth_count == 0 || k >= within_threshold.size()) return kNaN;
  return static_cast<double>(within_threshold[k]) / static_cast<double>(truth_count);
}

PoseAccumulator::PoseAccumulator(core::CameraRig rig, int reference_camera, PoseEvalOptions options)
    : rig_(std::move(rig)), reference_camera_(reference_camera), options_(std::move(options)) {
  if (!rig_.cameras.empty() &&
      (reference_camera_ < 0 || reference_camera_ >= static_cast<int>(rig_.cameras.size())))
    throw core::InputError("reference camera index " + std::to_string(reference_camera_) + " is not in a rig of " +
                     std::to_string(rig_.cameras.size()) + " cameras");
  summary_.pck_thresholds_mm = options_.pck_thresholds_mm;
  const std::size_t nt = options_.pck_thresholds_mm.size();
  for (auto& j : summary_.joints) j.within_threshold.assign(nt, 0);
  summary_.overall.within_threshold.assign(nt, 0);
  summary_.in_two_views.within_threshold.assign(nt, 0);
  if (!options_.depth_range_m.empty() && options_.depth_range_m.size() != rig_.cameras.size())
    throw std::logic_error("PoseAccumulator: " + std::to_string(options_.depth_range_m.size()) +
                           " depth ranges for a rig of " + std::to_string(rig_.cameras.size()) + " cameras");
}

std::vector<PersonMatch> PoseAccumulator::add(double stamp_s, std::span<const core::PersonPose> truth,
                                              std::span<const EstimatedPerson> estimates) {
  const std::vector<PersonMatch> matches = match_people(truth, estimates, options_.match_gate_m);
  const std::size_t nt = options_.pck_thresholds_mm.size();
  ++summary_.steps;
  summary_.truth_people += static_cast<std::int64_t>(truth.size());
  summary_.matched_people += static_cast<std::int64_t>(matches.size());
  summary_.unmatched_estimates += static_cast<std::int64_t>(estimates.size() - matches.size());

  std::vector<int> estimate_of(truth.size(), -1);
  for (const auto& m : matches) estimate_of[m.truth_index] = m.estimate_index;

  const core::RigCamera* c0 = rig_.cameras.empty() ? nullptr : &rig_.cameras[reference_camera_];
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool two_views = cameras_viewing(rig_, truth[i], options_.depth_range_m) >= 2;
    for (int j = 0; j < core::kNumJoints; ++j) {
      ++summary_.joints[j].truth_count;
      ++summary_.overall.truth_count;
      if (two_views) ++summary_.in_two_views.truth_count;
    }
    if (estimate_of[i] < 0) continue;
    const EstimatedPerson& est = estimates[estimate_of[i]];
    const core::PersonPose& gt = truth[i];
    const auto errors = joint_errors_mm(est, gt);
    const auto pa_errors = procrustes_joint_errors_mm(est, gt);
    if (const auto m = mpjpe_mm(est, gt)) summary_.mpjpe_mm.add(*m);
    if (const auto m = pa_mpjpe_mm(est, gt)) summary_.pa_mpjpe_mm.add(*m);
    for (int j = 0; j < core::kNumJoints; ++j) {
      if (!errors[j]) continue;
      JointSummary* targets[3] = {&summary_.joints[j], &summary_.overall, two_views ? &summary_.in_two_views : nullptr};
      double repr = kNaN;
      if (c0) {
        if (const auto r = reprojection_error_px(*c0, est.p_world_m[j], gt.p_world_m[j],
                                                 options_.reprojection_truth_inside_image))
          repr = *r;
      }
      for (JointSummary* s : targets) {
        if (!s) continue;
        ++s->covered_count;
        s->error_mm.add(*errors[j]);
        if (pa_errors[j]) s->pa_error_mm.add(*pa_errors[j]);
        if (!std::isnan(repr)) s->reprojection_px.add(repr);
        for (std::size_t k = 0; k < nt; ++k)
          if (*errors[j] <= options_.pck_thresholds_mm[k]) ++s->within_threshold[k];
      }
      if (options_.keep_samples)
        samples_.push_back({stamp_s, gt.person_id, est.id, static_cast<core::Joint>(j), *errors[j], repr,
                            nearest_camera_m(rig_, gt.p_world_m[j])});
    }
  }
  return matches;
}

PoseEvaluation::PoseEvaluation(core::CameraRig rig, int reference_camera, PoseEvalOptions options)
    : rig_(std::move(rig)), reference_camera_(reference_camera), options_(std::move(options)) {}

std::vector<PersonMatch> PoseEvaluation::add(const std::string& method, double stamp_s,
                                             std::span<const core::PersonPose> truth,
                                             std::span<const EstimatedPerson> estimates) {
  auto it = methods_.find(method);
  if (it == methods_.end())
    it = methods_.emplace(method, PoseAccumulator(rig_, reference_camera_, options_)).first;
  return it->second.add(stamp_s, truth, estimates);
}

const PoseAccumulator* PoseEvaluation::find(const std::string& method) const {
  const auto it = methods_.find(method);
  return it == methods_.end() ? nullptr : &it->second;
}

}  // namespace mvskel::eval::metrics
