#include "sensor/noise_tables.hpp"

#include <cmath>

#include "mvskel/core/random.hpp"

namespace mvskel::sim::sensor::detail {

namespace {

constexpr std::uint64_t kTextureSeed = 0x5445585455524531ULL;  // "TEXTURE1"

std::vector<float> build_normal_texture() {
  core::Rng rng = core::Rng::stream(kTextureSeed, 1);
  std::vector<double> x(kTextureSize);
  double sum = 0.0;
  for (double& v : x) {
    v = rng.normal();
    sum += v;
  }
  const double mean = sum / static_cast<double>(kTextureSize);
  double sum2 = 0.0;
  for (double& v : x) {
    v -= mean;
    sum2 += v * v;
  }
  const double scale = 1.0 / std::sqrt(sum2 / static_cast<double>(kTextureSize));
  std::vector<float> t(kTextureSize);
  for (std::size_t i = 0; i < kTextureSize; ++i) t[i] = static_cast<float>(x[i] * scale);
  return t;
}

std::vector<float> build_uniform_texture() {
  core::Rng rng = core::Rng::stream(kTextureSeed, 2);
  std::vector<float> t(kTextureSize);
  // 24 random bits: exactly representable, so the float stays below 1.
  for (float& v : t) v = static_cast<float>(rng.next_u64() >> 40) * 0x1.0p-24f;
  return t;
}

}  // namespace

const std::vector<float>& normal_texture() {
  static const std::vector<float> t = build_normal_texture();
  return t;
}

const std::vector<float>& uniform_texture() {
  static const std::vector<float> t = build_uniform_texture();
  return t;
}

}  // namespace mvskel::sim::sensor::detail
