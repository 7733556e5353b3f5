// The simulated 2D detector: ground truth in, OpenPose-like skeletons out (the error model is in
// simulated_backend.hpp and docs/detector.md).
#include "mvskel/tracker/detector/simulated_backend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include "detector/body_parts.hpp"
#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"

namespace mvskel::tracker::detector {
namespace {

constexpr std::uint64_t kFalsePositiveStream = ~std::uint64_t{0};

struct ImageGeometry {
  int width_px = 0, height_px = 0;
  double scale = 1.0;  // height / 1080: sizes given at 1080p are multiplied by it
};

Eigen::Vector2d clamp_to_image(const Eigen::Vector2d& uv, const ImageGeometry& g) {
  return {std::clamp(uv.x(), 0.0, g.width_px - 1.0), std::clamp(uv.y(), 0.0, g.height_px - 1.0)};
}

// The person's scale: the larger side of the bounding box of the GT joints in front of the camera.
std::optional<double> person_scale_px(const core::PersonView& person) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  bool any = false;
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (!(person.p_colour_m[j].z() > 0)) continue;
    lo = lo.cwiseMin(person.uv_colour_px[j]);
    hi = hi.cwiseMax(person.uv_colour_px[j]);
    any = true;
  }
  if (!any) return std::nullopt;
  return std::max(1.0, (hi - lo).maxCoeff());
}

double skeleton_scale_px(const Skeleton2D& s) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int j = 0; j < core::kNumJoints; ++j) {
    if (s.confidence[j] <= 0) continue;
    lo = lo.cwiseMin(s.uv_px[j]);
    hi = hi.cwiseMax(s.uv_px[j]);
  }
  return (hi.x() >= lo.x()) ? std::max(1.0, (hi - lo).maxCoeff()) : 1.0;
}

// The nearest pixel of person label `instance` (id + 1) showing a part in `part_mask` within
// `radius_px` of uv, if any.
std::optional<Eigen::Vector2d> nearest_part_pixel(const core::FrameTruth& truth, std::uint16_t instance,
                                                  std::uint32_t part_mask, const Eigen::Vector2d& uv,
                                                  double radius_px) {
  const cv::Mat& inst = truth.instance_colour;
  const cv::Mat& part = truth.part_colour;
  const int r = static_cast<int>(std::ceil(radius_px));
  const int cu = static_cast<int>(std::lround(uv.x())), cv_ = static_cast<int>(std::lround(uv.y()));
  const int x0 = std::max(0, cu - r), x1 = std::min(inst.cols - 1, cu + r);
  const int y0 = std::max(0, cv_ - r), y1 = std::min(inst.rows - 1, cv_ + r);
  double best = radius_px * radius_px;
  std::optional<Eigen::Vector2d> found;
  for (int y = y0; y <= y1; ++y) {
    const auto* irow = inst.ptr<std::uint16_t>(y);
    const auto* prow = part.ptr<std::uint8_t>(y);
    for (int x = x0; x <= x1; ++x) {
      if (irow[x] != instance || prow[x] >= 32 || !((part_mask >> prow[x]) & 1u)) continue;
      const double d2 = (x - uv.x()) * (x - uv.x()) + (y - uv.y()) * (y - uv.y());
      if (d2 <= best) {
        best = d2;
        found = Eigen::Vector2d(x, y);
      }
    }
  }
  return found;
}

struct VisibilityModel {
  double miss, sigma_factor, confidence;
};

VisibilityModel model_for(const SimulatedBackendParams& p, core::Visibility v) {
  switch (v) {
    case core::Visibility::Visible: return {p.miss_visible, 1.0, p.confidence_visible};
    case core::Visibility::SelfOccluded:
      return {p.miss_self_occluded, p.self_occluded_sigma_factor, p.confidence_self_occluded};
    case core::Visibility::OccludedByOther: return {p.miss_occluded, p.occluded_sigma_factor, p.confidence_occluded};
    case core::Visibility::OutOfView: return {p.miss_out_of_view, p.out_of_view_sigma_factor, p.confidence_out_of_view};
  }
  return {1.0, 1.0, 0.0};
}

// Eigen vectors are not zeroed by value-initialisation: missed joints get (0, 0) explicitly, so
// output is byte-identical run to run.
Skeleton2D empty_skeleton() {
  Skeleton2D s;
  s.uv_px.fill(Eigen::Vector2d::Zero());
  s.confidence.fill(0.0f);
  return s;
}

void swap_joints(Skeleton2D& s, core::Joint a) {
  const int i = core::index(a), k = core::index(core::mirror(a));
  std::swap(s.uv_px[i], s.uv_px[k]);
  std::swap(s.confidence[i], s.confidence[k]);
}

float mean_confidence(const Skeleton2D& s) {
  double sum = 0;
  int n = 0;
  for (float c : s.confidence)
    if (c > 0) {
      sum += c;
      ++n;
    }
  return n ? static_cast<float>(sum / n) : 0.0f;
}

bool has_joints(const Skeleton2D& s) {
  return std::any_of(s.confidence.begin(), s.confidence.end(), [](float c) { return c > 0; });
}

// One real person through the error model. Draws a fixed number of numbers per joint, whatever
// the branch taken, so that changing one probability changes as few other outcomes as possible
// (common random numbers across a parameter sweep).
std::optional<Skeleton2D> simulate_person(const SimulatedBackendParams& p, const core::FrameTruth& truth,
                                          const core::PersonView& person, const ImageGeometry& g, core::Rng& rng) {
  if (person.mask_area_px < p.min_mask_area_px_at_1080p * g.scale * g.scale) return std::nullopt;
  if (rng.bernoulli(p.person_miss_probability)) return std::nullopt;
  const auto scale = person_scale_px(person);
  if (!scale) return std::nullopt;
  const double s_px = *scale;
  int in_view = 0;
  for (int j = 0; j < core::kNumJoints; ++j)
    if (static_cast<core::Joint>(j) != core::Joint::Chest && person.visibility[j] != core::Visibility::OutOfView)
      ++in_view;
  if (in_view < p.min_joints_in_view) return std::nullopt;

  const bool have_labels = !truth.instance_colour.empty() && !truth.part_colour.empty();
  const auto own_label = static_cast<std::uint16_t>(person.person_id + 1);
  Skeleton2D out = empty_skeleton();
  for (int j = 0; j < core::kNumJoints; ++j) {
    const core::Joint joint = static_cast<core::Joint>(j);
    const double u_miss = rng.uniform(), u_snap = rng.uniform();
    const double n_u = rng.normal(), n_v = rng.normal(), n_c = rng.normal();
    if (joint == core::Joint::Chest && !p.emit_chest) continue;
    const core::Visibility vis = person.visibility[j];
    const VisibilityModel m = model_for(p, vis);
    const Eigen::Vector2d& gt = person.uv_colour_px[j];
    Eigen::Vector2d uv = gt, snap_uv = gt;
    bool snapped = false;
    if (vis == core::Visibility::OccludedByOther && have_labels && u_snap < p.snap_to_occluder &&
        gt.x() >= 0 && gt.y() >= 0 && gt.x() < g.width_px && gt.y() < g.height_px) {
      const auto occluder = truth.instance_colour.at<std::uint16_t>(
          static_cast<int>(std::lround(std::min(gt.y(), g.height_px - 1.0))),
          static_cast<int>(std::lround(std::min(gt.x(), g.width_px - 1.0))));
      if (occluder != 0 && occluder != own_label) {
        if (auto hit = nearest_part_pixel(truth, occluder, detail::similar_parts_mask(joint), gt,
                                          p.snap_search_fraction * s_px)) {
          uv = snap_uv = *hit;
          snapped = true;
        }
      }
    }
    if (!snapped && u_miss < m.miss) continue;
    const double sigma = p.jitter_sigma_fraction * s_px * p.joint_sigma_factor[j] * m.sigma_factor;
    uv += sigma * Eigen::Vector2d(n_u, n_v);
    uv = clamp_to_image(uv, g);  // a CNN only answers inside its image
    // A snapped joint is a confident mistake: the CNN sees a real limb there, so its confidence is
    // that of a visible joint at its jitter from the snapped point.
    const Eigen::Vector2d anchor = snapped ? snap_uv : gt;
    const double base = snapped ? p.confidence_visible : m.confidence;
    const double error_px = (uv - anchor).norm();
    const double c = std::clamp(base - p.confidence_error_slope * error_px / s_px + p.confidence_noise * n_c, 0.0, 1.0);
    if (c < p.min_reported_confidence || c <= 0) continue;
    out.uv_px[j] = uv;
    out.confidence[j] = static_cast<float>(c);
  }
  const double u_arms = rng.uniform(), u_legs = rng.uniform();
  if (u_arms < p.swap_arms_probability)
    for (core::Joint j : {core::Joint::RShoulder, core::Joint::RElbow, core::Joint::RWrist}) swap_joints(out, j);
  if (u_legs < p.swap_legs_probability)
    for (core::Joint j : {core::Joint::RHip, core::Joint::RKnee, core::Joint::RAnkle}) swap_joints(out, j);
  if (!has_joints(out)) return std::nullopt;
  out.score = mean_confidence(out);
  return out;
}

// A standing person facing the camera, x relative to the height (person's right on the image's
// left), y from the top of the head, height 1: joint heights and widths from Drillis & Contini's
// segment proportions (1966; as tabulated in Winter, Biomechanics and Motor Control of Human
// Movement), rounded. Order of Joint.
constexpr double kTemplate[core::kNumJoints][2] = {
    {0.0, 0.06},    {0.0, 0.13},   {-0.13, 0.18}, {-0.15, 0.37}, {-0.15, 0.52},
    {0.13, 0.18},   {0.15, 0.37},  {0.15, 0.52},  {-0.09, 0.47}, {-0.08, 0.715},
    {-0.07, 0.96},  {0.09, 0.47},  {0.08, 0.715}, {0.07, 0.96},  {0.0, 0.30}};

void add_false_positives(const SimulatedBackendParams& p, const ImageGeometry& g, core::Rng& rng,
                         std::vector<Skeleton2D>& people) {
  const int count = rng.poisson(p.false_positives_per_frame);
  const std::size_t real = people.size();
  for (int k = 0; k < count; ++k) {
    const bool ghost = rng.uniform() < p.ghost_fraction && real > 0;
    Skeleton2D fp = empty_skeleton();
    if (ghost) {
      const Skeleton2D& src = people[rng.below(real)];
      const double s_px = skeleton_scale_px(src);
      const Eigen::Vector2d shift(rng.normal() * p.ghost_offset_fraction * s_px,
                                  rng.normal() * p.ghost_offset_fraction * s_px);
      for (int j = 0; j < core::kNumJoints; ++j) {
        const double u_keep = rng.uniform(), u_conf = rng.uniform();
        if (src.confidence[j] <= 0 || u_keep >= p.fp_joint_probability) continue;
        fp.uv_px[j] = clamp_to_image(src.uv_px[j] + shift, g);
        fp.confidence[j] = static_cast<float>(p.fp_confidence_min + (p.fp_confidence_max - p.fp_confidence_min) * u_conf);
      }
    } else {
      const double h = std::min(rng.uniform(p.fp_min_height_px_at_1080p, p.fp_max_height_px_at_1080p) * g.scale,
                                0.95 * g.height_px);
      const double half_w = 0.16 * h;
      const double x0 = rng.uniform(std::min(half_w, 0.5 * g.width_px), std::max(g.width_px - half_w, 0.5 * g.width_px));
      const double y0 = rng.uniform(0.0, g.height_px - h);
      for (int j = 0; j < core::kNumJoints; ++j) {
        const double u_keep = rng.uniform(), u_conf = rng.uniform();
        const double n_u = rng.normal(), n_v = rng.normal();
        if (static_cast<core::Joint>(j) == core::Joint::Chest && !p.emit_chest) continue;
        if (u_keep >= p.fp_joint_probability) continue;
        const double sigma = p.jitter_sigma_fraction * h * p.joint_sigma_factor[j];
        const Eigen::Vector2d uv(x0 + kTemplate[j][0] * h + sigma * n_u, y0 + kTemplate[j][1] * h + sigma * n_v);
        fp.uv_px[j] = clamp_to_image(uv, g);
        fp.confidence[j] = static_cast<float>(p.fp_confidence_min + (p.fp_confidence_max - p.fp_confidence_min) * u_conf);
      }
    }
    if (!has_joints(fp)) continue;
    fp.score = mean_confidence(fp);
    people.push_back(fp);
  }
}

void check_truth(const core::RgbdFrame& frame, const core::FrameTruth* truth, ImageGeometry& g) {
  if (!truth)
    throw core::InputError("simulated 2D backend: no ground truth given for camera '" + frame.camera_name + "' frame " +
                     std::to_string(frame.frame_index) +
                     " (it imitates a detector from the simulator's FrameTruth; real data needs the CNN backend)");
  if (truth->camera_index != frame.camera_index || truth->frame_index != frame.frame_index)
    throw core::InputError("simulated 2D backend: ground truth of camera " + std::to_string(truth->camera_index) +
                           " frame " + std::to_string(truth->frame_index) + " given with camera " +
                           std::to_string(frame.camera_index) + " frame " + std::to_string(frame.frame_index));
  const cv::Mat& size_source = frame.colour_bgr.empty() ? truth->instance_colour : frame.colour_bgr;
  if (size_source.empty())
    throw core::InputError("simulated 2D backend: neither a colour image nor an instance image gives the image size");
  g.width_px = size_source.cols;
  g.height_px = size_source.rows;
  g.scale = g.height_px / 1080.0;
  const auto check_label = [&](const cv::Mat& m, int type, const char* what) {
    if (m.empty()) return;
    if (m.type() != type || m.cols != g.width_px || m.rows != g.height_px)
      throw core::InputError(std::string("simulated 2D backend: ground truth ") + what + " is " +
                             std::to_string(m.cols) + "x" + std::to_string(m.rows) + " of type " +
                             std::to_string(m.type()) + ", expected " + std::to_string(g.width_px) + "x" +
                             std::to_string(g.height_px) + " of type " + std::to_string(type));
  };
  check_label(truth->instance_colour, CV_16UC1, "instance_colour");
  check_label(truth->part_colour, CV_8UC1, "part_colour");
}

}  // namespace

SimulatedBackend::SimulatedBackend(SimulatedBackendParams params, std::uint64_t seed, TruthSource truth)
    : params_(std::move(params)), seed_(seed), truth_(std::move(truth)) {
  validate(params_);
  if (!truth_) throw core::InputError("simulated 2D backend: no source of ground truth given");
}

std::vector<Skeleton2D> SimulatedBackend::detect(const core::RgbdFrame& frame) {
  const core::FrameTruth* truth = truth_(frame);
  ImageGeometry g;
  check_truth(frame, truth, g);
  const auto camera = static_cast<std::uint64_t>(frame.camera_index);
  std::vector<Skeleton2D> people;
  people.reserve(truth->people.size() + 2);
  for (const core::PersonView& person : truth->people) {
    // One stream per person: a person's errors do not change when someone else enters the scene.
    core::Rng rng =
        core::Rng::stream(seed_, camera, frame.frame_index, static_cast<std::uint64_t>(person.person_id) + 1);
    if (auto s = simulate_person(params_, *truth, person, g, rng)) people.push_back(*s);
  }
  core::Rng fp_rng = core::Rng::stream(seed_, camera, frame.frame_index, kFalsePositiveStream);
  add_false_positives(params_, g, fp_rng, people);
  return people;
}

}  // namespace mvskel::tracker::detector
