#pragma once
// Fast, portable random numbers for per-pixel noise. A frame has ~217 k depth pixels and a 1 ms
// budget (docs/noise-model.md), i.e. ~4 ns per pixel for every effect together: a Box-Muller normal (log, sqrt,
// sin, cos) per pixel does not fit. Two tools:
//  - counter-based random bits, a hash of (frame key, index): the SplitMix64 output function
//    (Steele, Lea, Flood 2014) applied to key + index * golden gamma. Frame keys come from
//    mvskel::Rng::stream(scene seed, camera, frame, effect), so seeding goes through the
//    project's Rng, and the hash makes any element's bits independent of traversal order;
//  - noise textures (below) for the dense per-pixel samples.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mvskel::sim::sensor::detail {

inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;

// Distinct tags per effect so that the streams of this module never coincide with each other (or
// with another module's small integer tags).
inline constexpr std::uint64_t kTagDepthPixels = 0x53454e5344505831ULL;   // "SENSDPX1"
inline constexpr std::uint64_t kTagFlying = 0x53454e53464c5931ULL;        // "SENSFLY1"
inline constexpr std::uint64_t kTagHoles = 0x53454e53484f4c31ULL;         // "SENSHOL1"
inline constexpr std::uint64_t kTagClusters = 0x53454e53434c5531ULL;      // "SENSCLU1"
inline constexpr std::uint64_t kTagColour = 0x53454e53434f4c31ULL;        // "SENSCOL1"
inline constexpr std::uint64_t kTagClock = 0x434c4f434b434c31ULL;         // "CLOCKCL1"

inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// 64 random bits for element `index` of the frame whose key is `key`.
inline std::uint64_t hash_bits(std::uint64_t key, std::uint64_t index) {
  return mix64(key + (index + 1) * kGoldenGamma);
}

// Noise textures for the depth pass, which needs several random numbers per pixel at ~1 ns each:
// fixed arrays of 2^20 N(0, 1) samples (rescaled to mean 0, variance 1 exactly) and of 2^20
// U[0, 1) samples, drawn once per process from mvskel::Rng with a fixed seed. A frame reads, per
// row and per stream, a contiguous run starting at an offset hashed from the frame key: the
// frame's randomness is the offsets (from Rng::stream(seed, camera, frame)), and contiguous runs
// let the pass load 4 samples at once. Any one row of a frame is a copy of some run of the texture;
// rows and frames draw independent offsets, so no structure shows within a row or over time.
inline constexpr int kTextureBits = 20;
inline constexpr std::size_t kTextureSize = std::size_t{1} << kTextureBits;
const std::vector<float>& normal_texture();
const std::vector<float>& uniform_texture();

// Start of a run of `length` samples (length < kTextureSize) for row `row` of stream `stream`.
inline std::size_t texture_offset(std::uint64_t key, std::uint64_t row, std::uint64_t stream, std::size_t length) {
  return static_cast<std::size_t>(hash_bits(key, row * 8 + stream) % (kTextureSize - length + 1));
}

// 32 bits -> uniform in [0, 1).
inline double uniform32(std::uint64_t bits) {
  return static_cast<double>(bits & 0xffffffffULL) * 0x1.0p-32;
}

}  // namespace mvskel::sim::sensor::detail
