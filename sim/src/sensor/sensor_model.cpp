#include "mvskel/sim/sensor/sensor_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "mvskel/core/error.hpp"
#include "mvskel/core/random.hpp"
#include "sensor/depth_pass.hpp"
#include "sensor/noise_tables.hpp"
#include "sensor/pixel_model.hpp"

namespace mvskel::sim::sensor {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) throw core::InputError(std::string("sensor.") + field + " = " + std::to_string(value) + ": must be " + rule);
}

void require_probability(const char* field, double p) {
  require(p >= 0.0 && p <= 1.0, field, p, "in [0, 1]");
}

void require_non_negative(const char* field, double x) { require(x >= 0.0, field, x, ">= 0"); }

std::uint64_t stream_key(const FrameSeed& s, std::uint64_t tag) {
  return core::Rng::stream(s.scene_seed, static_cast<std::uint64_t>(s.camera_index), s.frame_index, tag).next_u64();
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

SensorModel::SensorModel(const SensorModelParams& params, const core::PinholeCamera& depth_camera)
    : params_(params), depth_camera_(depth_camera) {
  validate(params_);
  if (params_.depth.lateral && !(depth_camera_.fx_px > 0.0))
    throw core::InputError("sensor model: the depth camera needs fx_px > 0 for lateral noise");
}

void SensorModel::measure_depth(const render::DepthView& view, const FrameSeed& seed, cv::Mat& out) const {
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

cv::Mat SensorModel::measure_depth(const render::DepthView& view, const FrameSeed& seed) const {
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
  // Noise sigma at level x: sqrt(gain * x + read^2): shot noise variance proportional to the
  // signal (photon counts are Poisson; the Gaussian approximation holds above a few counts) plus
  // read noise. Normal samples from the noise texture, a run per row at a hashed offset (as the
  // depth pass does); the row length (3 x width) must be below the texture size.
  const float gain = static_cast<float>(c.shot_noise_gain);
  const float read2 = static_cast<float>(c.read_noise_sigma * c.read_noise_sigma);
  const float* normal = detail::normal_texture().data();
  const std::uint64_t key = stream_key(seed, detail::kTagColour);
  const int n = bgr.cols * 3;
  if (static_cast<std::size_t>(n) >= detail::kTextureSize) throw std::invalid_argument("add_colour_noise: image too wide");
  auto noisy = [gain, read2](std::uint8_t level, float z) {
    const float x = static_cast<float>(level);
    float y = x + std::sqrt(gain * x + read2) * z;
    y = y > 0.0f ? y : 0.0f;  // maxps / minps order, as the SSE2 path
    y = y < 255.0f ? y : 255.0f;
    return static_cast<std::uint8_t>(static_cast<int>(y + 0.5f));
  };
  for (int v = 0; v < bgr.rows; ++v) {
    const std::uint8_t* in = bgr.ptr<std::uint8_t>(v);
    std::uint8_t* o = out.ptr<std::uint8_t>(v);
    const float* z = normal + detail::texture_offset(key, v, 0, static_cast<std::size_t>(n));
    int i = 0;
#if MVSKEL_SENSOR_SSE2
    const __m128 g4 = _mm_set1_ps(gain), r4 = _mm_set1_ps(read2), zero = _mm_setzero_ps();
    const __m128 top = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f);
    const __m128i zi = _mm_setzero_si128();
    auto lanes = [&](__m128i levels32, const float* zz) {
      const __m128 x = _mm_cvtepi32_ps(levels32);
      __m128 y = _mm_add_ps(x, _mm_mul_ps(_mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(g4, x), r4)), _mm_loadu_ps(zz)));
      y = _mm_min_ps(_mm_max_ps(y, zero), top);
      return _mm_cvttps_epi32(_mm_add_ps(y, half));
    };
    for (; i + 16 <= n; i += 16) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
      const __m128i lo16 = _mm_unpacklo_epi8(bytes, zi), hi16 = _mm_unpackhi_epi8(bytes, zi);
      const __m128i a = lanes(_mm_unpacklo_epi16(lo16, zi), z + i), b = lanes(_mm_unpackhi_epi16(lo16, zi), z + i + 4);
      const __m128i c2 = lanes(_mm_unpacklo_epi16(hi16, zi), z + i + 8), d = lanes(_mm_unpackhi_epi16(hi16, zi), z + i + 12);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(o + i), _mm_packus_epi16(_mm_packs_epi32(a, b), _mm_packs_epi32(c2, d)));
    }
#endif
    for (; i < n; ++i) o[i] = noisy(in[i], z[i]);
  }
}

cv::Mat SensorModel::add_colour_noise(const cv::Mat& bgr, const FrameSeed& seed) const {
  cv::Mat out;
  add_colour_noise(bgr, seed, out);
  return out;
}

core::RgbdFrame measure_frame(const SensorModel& model, const Registration& registration,
                              const render::DepthView& depth, const render::ColourView& colour, const Capture& capture,
                              const std::string& camera_name, std::uint64_t scene_seed) {
  core::RgbdFrame f;
  f.camera_index = capture.camera_index;
  f.camera_name = camera_name;
  f.frame_index = capture.frame_index;
  f.stamp_s = capture.stamp_s;
  f.colour_stamp_s = capture.colour_stamp_s;
  const FrameSeed seed{scene_seed, capture.camera_index, capture.frame_index};
  model.measure_depth(depth, seed, f.depth_m);
  model.add_colour_noise(colour.bgr, seed, f.colour_bgr);
  registration.apply(f.depth_m, f.registered_depth_m);
  return f;
}

}  // namespace mvskel::sim::sensor
