#pragma once
// Fast, portable random numbers for per-pixel noise. A frame has ~217 k depth pixels and a 1 ms
// budget (issue 4), i.e. ~4 ns per pixel for every effect together: a Box-Muller normal (log, sqrt,
// sin, cos) per pixel does not fit. Instead:
//  - per-pixel random bits are a counter-based hash of (frame key, pixel index): the SplitMix64
//    output function (Steele, Lea, Flood 2014) applied to key + index * golden gamma. The frame key
//    itself comes from mvskel::Rng::stream(scene seed, camera, frame, effect), so the seeding goes
//    through the project's Rng; the hash makes any pixel's noise independent of traversal order.
//  - a standard normal is a 12-bit index into a table of the 4096 normal quantiles
//    Phi^-1((i + 0.5) / 4096), rescaled to unit variance exactly: a discretised normal whose tails
//    end at 3.5 sigma (probability 4.6e-4 of a true normal lies beyond), 16 KiB, in L1.
#include <array>
#include <cstdint>

namespace mvskel::sim::detail {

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

inline constexpr int kNormalBits = 12;
inline constexpr std::uint32_t kNormalMask = (1u << kNormalBits) - 1;

// The quantile table (built once, thread-safe static initialisation).
const std::array<float, 1u << kNormalBits>& normal_table();

// 12 bits -> uniform in [0, 1).
inline float uniform12(std::uint64_t bits) {
  return static_cast<float>(bits & kNormalMask) * (1.0f / 4096.0f);
}

// 32 bits -> uniform in [0, 1).
inline double uniform32(std::uint64_t bits) {
  return static_cast<double>(bits & 0xffffffffULL) * 0x1.0p-32;
}

}  // namespace mvskel::sim::detail
