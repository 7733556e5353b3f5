// Eq. (4)-(6) of the paper and the original implementation's validity rules
// (shared/notes/original-implementation.md).
#include "mvskel/tracker/detector/lifter.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mvskel/core/error.hpp"

namespace mvskel::tracker::detector {
namespace {

// Largest epsilon accepted at 1080p: beyond it the window spans a whole limb and the median no
// longer describes the joint's surface.
constexpr double kMaxEpsilonPx = 50.0;

std::vector<cv::Point> window_offsets(double eps, DepthWindow shape) {
  std::vector<cv::Point> out;
  const int r = static_cast<int>(std::ceil(eps));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const bool inside = shape == DepthWindow::Disc ? (dx * dx + dy * dy < eps * eps)  // eq. (5), strict
                                                     : (std::abs(dx) <= eps && std::abs(dy) <= eps);
      if (inside) out.emplace_back(dx, dy);  // (0, 0) always is: the joint's own pixel
    }
  return out;
}

// Median of a small array (at most 15 joint depths), averaging the two middle values: a reference
// depth, not a sample. Sorts `v` in place by insertion (n <= 15; std::sort on a 15-element array
// trips GCC 12's -Warray-bounds in its 16-element insertion threshold).
double reference_median(double* v, int n) {
  for (int i = 1; i < n; ++i)
    for (int k = i; k > 0 && v[k - 1] > v[k]; --k) std::swap(v[k - 1], v[k]);
  return (n % 2) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

void validate(const LifterSettings& s) {
  const auto fail = [](const std::string& field, double v, const std::string& range) {
    throw core::InputError("lifting: " + field + " = " + std::to_string(v) + " is outside " + range);
  };
  if (!(s.epsilon_px_at_1080p > 0) || s.epsilon_px_at_1080p > kMaxEpsilonPx)
    fail("epsilon_px_at_1080p", s.epsilon_px_at_1080p, "(0, 50]");
  if (!(s.min_confidence >= 0 && s.min_confidence <= 1)) fail("min_confidence", s.min_confidence, "[0, 1]");
  if (!(s.min_depth_m >= 0 && s.min_depth_m <= 100)) fail("min_depth_m", s.min_depth_m, "[0, 100]");
  if (!(s.max_depth_deviation_m > 0 && s.max_depth_deviation_m <= 1000))
    fail("max_depth_deviation_m", s.max_depth_deviation_m, "(0, 1000]");
  if (s.min_valid_joints < 0 || s.min_valid_joints > core::kNumJoints)
    fail("min_valid_joints", s.min_valid_joints, "[0, 15]");
  for (int j = 0; j < core::kNumJoints; ++j)
    if (!(std::abs(s.inward_offset_m[j]) <= 1.0))
      fail("inward_offset_m." + std::string(core::joint_name(static_cast<core::Joint>(j))), s.inward_offset_m[j],
           "[-1, 1]");
}

Lifter::Lifter(const core::PinholeCamera& colour, LifterSettings settings) : camera_(colour), settings_(settings) {
  validate(settings_);
  if (colour.width_px <= 0 || colour.height_px <= 0 || !(colour.fx_px > 0) || !(colour.fy_px > 0))
    throw core::InputError("lifting: the colour camera has no valid size or focal length (" +
                           std::to_string(colour.width_px) + "x" + std::to_string(colour.height_px) + ", fx " +
                           std::to_string(colour.fx_px) + ")");
  // The window is defined at 1080p (the original ran on the Kinect's full-HD image with +-7 px);
  // at other resolutions it covers the same part of the scene.
  epsilon_px_ = settings_.epsilon_px_at_1080p * colour.height_px / 1080.0;
  offsets_ = window_offsets(epsilon_px_, settings_.window);
  window_buffer_.resize(offsets_.size());
}

float Lifter::window_depth_m(const cv::Mat& depth, const Eigen::Vector2d& uv) const {
  if (!std::isfinite(uv.x()) || !std::isfinite(uv.y())) return 0.0f;
  // Pixel centres sit at integer coordinates (OpenCV's convention, cx = 959.5 for 1920 columns).
  const long cu = std::lround(uv.x()), cv_ = std::lround(uv.y());
  if (cu < -1000000 || cu > 1000000 || cv_ < -1000000 || cv_ > 1000000) return 0.0f;
  float* buf = window_buffer_.data();
  int n = 0;
  for (const cv::Point& o : offsets_) {
    const long x = cu + o.x, y = cv_ + o.y;
    if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) continue;
    const float z = depth.ptr<float>(static_cast<int>(y))[x];
    // Valid: finite and positive (0 = no return; NaN, inf and negatives are treated the same).
    if (std::isfinite(z) && z > 0.0f) buf[n++] = z;
  }
  if (n == 0) return 0.0f;
  float* mid = buf + (n - 1) / 2;  // lower median
  std::nth_element(buf, mid, buf + n);
  return *mid;
}

bool Lifter::lift(const Skeleton2D& sk, const cv::Mat& depth, core::DetectedSkeleton& out) const {
  const LifterSettings& s = settings_;
  out = core::DetectedSkeleton{};
  out.confidence = sk.score;

  double depths[core::kNumJoints];
  int n_depths = 0;
  for (int j = 0; j < core::kNumJoints; ++j) {
    core::DetectedJoint& dj = out.joints[j];
    dj.uv_px = sk.uv_px[j];
    dj.confidence = sk.confidence[j];
    if (!(sk.confidence[j] > 0) || sk.confidence[j] < s.min_confidence) continue;
    const double z = window_depth_m(depth, sk.uv_px[j]);
    if (!(z >= s.min_depth_m) || z <= 0) continue;
    dj.p_camera_m = core::unproject(camera_, sk.uv_px[j], z);  // eq. (6), undistorting first
    dj.valid = true;
    depths[n_depths++] = z;
  }
  // Depth outliers against the skeleton's median joint depth (a joint lifted onto the wall behind
  // or onto a person in front).
  if (n_depths > 0) {
    const double median_z = reference_median(depths, n_depths);
    for (auto& dj : out.joints)
      if (dj.valid && std::abs(dj.p_camera_m.z() - median_z) > s.max_depth_deviation_m) dj.valid = false;
  }
  // The minimum counts joints measured by the backend and lifted; a synthesised CHEST adds no
  // evidence, so it is counted only when the backend gave it.
  if (out.valid_joints() < s.min_valid_joints) return false;

  if (s.inward_offsets)
    for (int j = 0; j < core::kNumJoints; ++j) {
      core::DetectedJoint& dj = out.joints[j];
      if (dj.valid) dj.p_camera_m += s.inward_offset_m[j] * dj.p_camera_m.normalized();
    }

  core::DetectedJoint& chest = out.joints[core::index(core::Joint::Chest)];
  if (s.chest_rule != ChestRule::Off && !chest.valid) {
    core::JointArray<Eigen::Vector3d> p;
    core::JointArray<bool> valid;
    for (int j = 0; j < core::kNumJoints; ++j) {
      p[j] = out.joints[j].p_camera_m;
      valid[j] = out.joints[j].valid;
    }
    const auto c = s.chest_rule == ChestRule::Original ? core::chest_rule(p, valid) : core::chest_along_spine(p, valid);
    if (c && c->z() > 0) {
      // Confidence of a synthesised joint: the weakest of its sources (as core coco17_to_paper15).
      const auto conf = [&](core::Joint j) { return out.joints[core::index(j)].confidence; };
      const bool first_rule = valid[core::index(core::Joint::Neck)] && valid[core::index(core::Joint::RHip)] &&
                              valid[core::index(core::Joint::LHip)];
      float cmin = std::min(conf(core::Joint::RHip), conf(core::Joint::LHip));
      cmin = first_rule ? std::min(cmin, conf(core::Joint::Neck))
                        : std::min({cmin, conf(core::Joint::RShoulder), conf(core::Joint::LShoulder)});
      chest.p_camera_m = *c;
      chest.uv_px = core::project(camera_, *c);
      chest.confidence = cmin;
      chest.valid = true;
    }
  }
  return true;
}

std::vector<core::DetectedSkeleton> Lifter::lift_all(const std::vector<Skeleton2D>& skeletons,
                                                     const cv::Mat& depth) const {
  std::vector<core::DetectedSkeleton> out;
  out.reserve(skeletons.size());
  core::DetectedSkeleton lifted;
  for (const Skeleton2D& sk : skeletons)
    if (lift(sk, depth, lifted)) out.push_back(lifted);
  return out;
}

}  // namespace mvskel::tracker::detector
