// Calibration of the measurement model against ground truth (see measurement_calibration.hpp).
#include "mvskel/tracker/detector/measurement_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/tracker/detector/joint_offsets.hpp"

namespace mvskel::tracker::detector {
namespace {

// 1.4826 MAD is the standard deviation of a Gaussian (Rousseeuw & Croux 1993).
constexpr double kMadToSigma = 1.4826;

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  const double upper = *mid;
  return 0.5 * (upper + *std::max_element(v.begin(), mid));
}

// The joint whose samples joint j shares when the sides are pooled: the right-side joint.
core::Joint pooled(core::Joint j) {
  using J = core::Joint;
  switch (j) {
    case J::LShoulder: return J::RShoulder;
    case J::LElbow: return J::RElbow;
    case J::LWrist: return J::RWrist;
    case J::LHip: return J::RHip;
    case J::LKnee: return J::RKnee;
    case J::LAnkle: return J::RAnkle;
    default: return j;
  }
}

}  // namespace

double JointMeasurementFit::outlier_fraction() const {
  const int n = depth_samples + depth_outliers;
  return n > 0 ? static_cast<double>(depth_outliers) / n : 0.0;
}

std::array<double, 2> fit_spread(std::vector<double> z, std::vector<double> v, double centre, bool quadratic,
                                 double bin_width, int min_bin_samples, double max_abs) {
  if (z.size() != v.size()) throw std::invalid_argument("fit_spread: z and value differ in length");
  if (!(bin_width > 0)) throw std::invalid_argument("fit_spread: bin width must be > 0");
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (std::isfinite(z[i]) && std::isfinite(v[i]) && std::abs(v[i] - centre) <= max_abs) order.push_back(i);
  if (order.empty()) return {0.0, 0.0};
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return z[a] < z[b]; });
  // Per bin: the robust spread about `centre`, at the bin's mean depth, weighted by its count.
  struct Bin {
    double g, sigma, weight;
  };
  std::vector<Bin> bins;
  const auto close_bin = [&](std::size_t from, std::size_t to) {
    std::vector<double> dev;
    double z_sum = 0;
    for (std::size_t k = from; k < to; ++k) {
      dev.push_back(std::abs(v[order[k]] - centre));
      z_sum += z[order[k]];
    }
    const double zm = z_sum / static_cast<double>(to - from);
    bins.push_back({quadratic ? zm * zm : zm, kMadToSigma * median_of(dev), static_cast<double>(to - from)});
  };
  std::size_t start = 0;
  for (std::size_t k = 1; k <= order.size(); ++k) {
    const bool end = k == order.size() ||
                     std::floor(z[order[k]] / bin_width) != std::floor(z[order[start]] / bin_width);
    if (!end) continue;
    if (static_cast<int>(k - start) >= min_bin_samples) close_bin(start, k);
    start = k;
  }
  if (bins.empty()) close_bin(0, order.size());  // too few anywhere: one pooled spread
  // Weighted least squares of sigma = a + b g.
  double sw = 0, sg = 0, ss = 0, sgg = 0, sgs = 0;
  for (const Bin& b : bins) {
    sw += b.weight;
    sg += b.weight * b.g;
    ss += b.weight * b.sigma;
    sgg += b.weight * b.g * b.g;
    sgs += b.weight * b.g * b.sigma;
  }
  const double det = sw * sgg - sg * sg;
  double a = ss / sw, slope = 0.0;
  if (bins.size() >= 2 && det > 1e-12 * sw * sgg) {
    slope = (sw * sgs - sg * ss) / det;
    a = (ss - slope * sg) / sw;
    if (slope < 0) {  // spreads that fall with depth are noise in the bins: a constant
      slope = 0;
      a = ss / sw;
    } else if (a < 0) {  // through the origin
      a = 0;
      slope = sgs / sgg;
    }
  }
  // A floor of 1 mm: a spread of exactly 0 (the perfect detector's bearings) would make the
  // filter's innovation covariance singular.
  return {std::max(a, 1e-3), slope};
}

MeasurementCalibrator::MeasurementCalibrator(MeasurementCalibrationOptions options) : options_(options) {
  if (!(options_.max_abs_offset_m > 0)) throw core::InputError("measurement calibration: max_abs_offset_m must be > 0");
  if (!(options_.bin_width_m > 0)) throw core::InputError("measurement calibration: bin_width_m must be > 0");
}

void MeasurementCalibrator::add(core::Joint joint, const Eigen::Vector2d& bearing, const Eigen::Vector3d* p_lifted,
                                const Eigen::Vector3d& p_true) {
  const int j = core::index(options_.pool_sides ? pooled(joint) : joint);
  if (!bearing.allFinite() || !p_true.allFinite() || !(p_true.z() > 0)) return;
  ++keypoints_[j];
  // Across the ray through the keypoint: the true joint's offset from it, in metres at the joint,
  // along two directions perpendicular to the ray.
  const Eigen::Vector3d d = Eigen::Vector3d(bearing.x(), bearing.y(), 1.0).normalized();
  const Eigen::Vector3d across = p_true - p_true.dot(d) * d;
  const Eigen::Vector3d u = d.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d w = d.cross(u);
  lateral_[j].push_back({p_true.z(), across.dot(u)});
  lateral_[j].push_back({p_true.z(), across.dot(w)});
  if (p_lifted == nullptr) return;
  const double range = p_lifted->norm();
  if (!(range > 0)) return;
  along_[j].push_back({p_lifted->z(), (p_true - *p_lifted).dot(*p_lifted) / range});
}

int MeasurementCalibrator::add(const core::Detection& detection, const core::FrameTruth& truth,
                               const core::PinholeCamera& colour, double min_confidence) {
  if (detection.camera_index != truth.camera_index || detection.frame_index != truth.frame_index)
    throw core::InputError("measurement calibration: detection of camera " + std::to_string(detection.camera_index) +
                           " frame " + std::to_string(detection.frame_index) + " paired with ground truth of camera " +
                           std::to_string(truth.camera_index) + " frame " + std::to_string(truth.frame_index));
  int matched = 0;
  for (const core::DetectedSkeleton& sk : detection.skeletons) {
    const core::PersonView* best = matched_person(sk, truth, options_.max_match_px);
    if (best == nullptr) continue;
    ++matched;
    for (int j = 0; j < core::kNumJoints; ++j) {
      const core::DetectedJoint& dj = sk.joints[j];
      if (!(dj.confidence >= min_confidence) || !dj.uv_px.allFinite()) continue;
      const Eigen::Vector2d bearing = dj.valid ? Eigen::Vector2d(dj.p_camera_m.head<2>() / dj.p_camera_m.z())
                                               : Eigen::Vector2d(core::unproject(colour, dj.uv_px, 1.0).head<2>());
      add(static_cast<core::Joint>(j), bearing, dj.valid ? &dj.p_camera_m : nullptr, best->p_colour_m[j]);
    }
  }
  return matched;
}

core::JointArray<JointMeasurementFit> MeasurementCalibrator::fit() const {
  core::JointArray<JointMeasurementFit> out{};
  const MeasurementCalibrationOptions& o = options_;
  for (int j = 0; j < core::kNumJoints; ++j) {
    const int src = core::index(o.pool_sides ? pooled(static_cast<core::Joint>(j)) : static_cast<core::Joint>(j));
    JointMeasurementFit& f = out[j];
    const auto split = [](const std::vector<Sample>& s, std::vector<double>& z, std::vector<double>& v) {
      z.clear();
      v.clear();
      for (const Sample& x : s) z.push_back(x.z_m), v.push_back(x.value_m);
    };
    std::vector<double> z, v;
    split(lateral_[src], z, v);
    f.lateral_samples = keypoints_[src];
    const auto lat = fit_spread(z, v, 0.0, false, o.bin_width_m, o.min_bin_samples);
    f.sigma_lateral_m = lat[0];
    f.lateral_per_m = lat[1];
    split(along_[src], z, v);
    if (v.empty()) continue;
    // The offset from the samples on the body's surface (|d| within the bound: a depth on the wall
    // behind is not an offset), the outliers then counted about it.
    std::vector<double> on_body;
    for (double d : v)
      if (std::abs(d) <= o.max_abs_offset_m) on_body.push_back(d);
    f.offset_m = median_of(on_body);
    for (double d : v) ++(std::abs(d - f.offset_m) <= o.max_abs_offset_m ? f.depth_samples : f.depth_outliers);
    const auto dep = fit_spread(z, v, f.offset_m, true, o.bin_width_m, o.min_bin_samples, o.max_abs_offset_m);
    f.sigma_depth_m = dep[0];
    f.depth_per_m2 = dep[1];
  }
  return out;
}

}  // namespace mvskel::tracker::detector
