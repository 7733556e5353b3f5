#include "mvskel/sim/sensor_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "sensor/depth_pass.hpp"
#include "sensor/noise_tables.hpp"

namespace mvskel::sim {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) throw InputError(std::string("sensor.") + field + " = " + std::to_string(value) + ": must be " + rule);
}

void require_probability(const char* field, double p) {
  require(p >= 0.0 && p <= 1.0, field, p, "in [0, 1]");
}

void require_non_negative(const char* field, double x) { require(x >= 0.0, field, x, ">= 0"); }

std::uint64_t stream_key(const FrameSeed& s, std::uint64_t tag) {
  return Rng::stream(s.scene_seed, static_cast<std::uint64_t>(s.camera_index), s.frame_index, tag).next_u64();
}

bool same_size(const cv::Mat& a, const cv::Mat& b) { return a.rows == b.rows && a.cols == b.cols; }

}  // namespace

void validate(const SensorModelParams& p) {
  const auto& d = p.depth;
  require_non_negative("depth.axial_scale", d.axial_scale);
  require_non_negative("depth.lateral_sigma_mm", d.lateral_sigma_mm);
  require(d.min_range_m >= 0.0 && d.min_range_m < d.max_range_m, "depth.min_range_m", d.min_range_m,
          ">= 0 and < depth.max_range_m");
  require(d.grazing_angle_deg > 0.0 && d.grazing_angle_deg <= 90.0, "depth.grazing_angle_deg",
          d.grazing_angle_deg, "in (0, 90]");
  require(d.grazing_ramp_deg >= 0.0 && d.grazing_ramp_deg <= d.grazing_angle_deg, "depth.grazing_ramp_deg",
          d.grazing_ramp_deg, "in [0, grazing_angle_deg]");
  require_non_negative("depth.dark_albedo_threshold", d.dark_albedo_threshold);
  require(d.dark_ramp > 0.0, "depth.dark_ramp", d.dark_ramp, "> 0");
  require_non_negative("depth.flying_edge_jump_m", d.flying_edge_jump_m);
  require_probability("depth.flying_probability", d.flying_probability);
  require_probability("depth.hole_probability", d.hole_probability);
  require(d.cluster_rate_per_frame >= 0.0 && d.cluster_rate_per_frame <= 50.0, "depth.cluster_rate_per_frame",
          d.cluster_rate_per_frame, "in [0, 50]");
  require(d.cluster_radius_px > 0.0, "depth.cluster_radius_px", d.cluster_radius_px, "> 0");
  require(d.cluster_discs_mean >= 1.0 && d.cluster_discs_mean <= 50.0, "depth.cluster_discs_mean",
          d.cluster_discs_mean, "in [1, 50]");
  require(std::isfinite(d.bias_per_m) && std::isfinite(d.bias_ref_m), "depth.bias_per_m", d.bias_per_m, "finite");
  require_non_negative("colour.shot_noise_gain", p.colour.shot_noise_gain);
  require_non_negative("colour.read_noise_sigma", p.colour.read_noise_sigma);
}

double axial_sigma_m(const DepthNoiseParams& d, double z, double cos_incidence) {
  // Fankhauser et al. 2015, eq. for sigma_z in mm with z in m.
  const double sigma_mm = d.axial_a0_mm + d.axial_a1_mm * z + d.axial_a2_mm * z * z +
                          d.axial_a3_mm * std::pow(z, 1.5) * detail::incidence_factor(cos_incidence);
  return d.axial_scale * sigma_mm * 1e-3;
}

double lateral_sigma_px(const DepthNoiseParams& d, double z_m, double fx_px) {
  return d.lateral_sigma_mm * 1e-3 / z_m * fx_px;
}

double colour_sigma(const ColourNoiseParams& c, double level) {
  return std::sqrt(c.shot_noise_gain * std::max(level, 0.0) + c.read_noise_sigma * c.read_noise_sigma);
}

SensorModel::SensorModel(const SensorModelParams& params, const PinholeCamera& depth_camera)
    : params_(params), depth_camera_(depth_camera) {
  validate(params_);
  if (params_.depth.lateral && !(depth_camera_.fx_px > 0.0))
    throw InputError("sensor model: the depth camera needs fx_px > 0 for lateral noise");
}

void SensorModel::measure_depth(const DepthView& view, const FrameSeed& seed, cv::Mat& out) const {
  const auto& d = params_.depth;
  if (view.depth_m.type() != CV_32FC1)
    throw std::invalid_argument("SensorModel::measure_depth: depth_m must be CV_32FC1");
  if ((d.axial || d.grazing_dropout) && (!same_size(view.cos_incidence, view.depth_m) || view.cos_incidence.type() != CV_32FC1))
    throw std::invalid_argument("SensorModel::measure_depth: cos_incidence must be CV_32FC1 of depth_m's size");
  if (d.dark_dropout && (!same_size(view.albedo, view.depth_m) || view.albedo.type() != CV_32FC1))
    throw std::invalid_argument("SensorModel::measure_depth: albedo must be CV_32FC1 of depth_m's size");
  if (out.data == view.depth_m.data && !view.depth_m.empty())
    throw std::invalid_argument("SensorModel::measure_depth: out must not alias the view");
  out.create(view.depth_m.rows, view.depth_m.cols, CV_32FC1);
  detail::DepthPassKeys keys;
  keys.pixels = stream_key(seed, detail::kTagDepthPixels);
  keys.flying = stream_key(seed, detail::kTagFlying);
  keys.holes = stream_key(seed, detail::kTagHoles);
  keys.clusters = stream_key(seed, detail::kTagClusters);
  detail::measure_depth_pass(d, depth_camera_.fx_px, view, keys, out);
}

cv::Mat SensorModel::measure_depth(const DepthView& view, const FrameSeed& seed) const {
  cv::Mat out;
  measure_depth(view, seed, out);
  return out;
}

void SensorModel::add_colour_noise(const cv::Mat& bgr, const FrameSeed& seed, cv::Mat& out) const {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("SensorModel::add_colour_noise: bgr must be CV_8UC3");
  const auto& c = params_.colour;
  if (!c.enabled) {
    if (out.data != bgr.data) bgr.copyTo(out);
    return;
  }
  if (out.data != bgr.data) out.create(bgr.rows, bgr.cols, CV_8UC3);
  // Noise sigma per 8-bit level: shot noise variance gain * level (photon counts are Poisson, the
  // Gaussian approximation holds above a few counts) plus read noise.
  std::array<float, 256> sigma{};
  for (int i = 0; i < 256; ++i) sigma[i] = static_cast<float>(colour_sigma(c, i));
  const auto& normal = detail::normal_table();
  const std::uint64_t key = stream_key(seed, detail::kTagColour);
  const int n = bgr.cols * 3;
  for (int v = 0; v < bgr.rows; ++v) {
    const std::uint8_t* in = bgr.ptr<std::uint8_t>(v);
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    // Five 12-bit normals per 64-bit hash; the hash index counts groups of five values.
    const std::uint64_t row_base = static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>((n + 4) / 5);
    for (int i = 0, g = 0; i < n; i += 5, ++g) {
      std::uint64_t bits = detail::hash_bits(key, row_base + g);
      const int end = std::min(i + 5, n);
      for (int k = i; k < end; ++k, bits >>= 12) {
        const float x = in[k] + sigma[in[k]] * normal[bits & detail::kNormalMask];
        o[k] = static_cast<std::uint8_t>(std::clamp(x, 0.0f, 255.0f) + 0.5f);
      }
    }
  }
}

cv::Mat SensorModel::add_colour_noise(const cv::Mat& bgr, const FrameSeed& seed) const {
  cv::Mat out;
  add_colour_noise(bgr, seed, out);
  return out;
}

}  // namespace mvskel::sim
