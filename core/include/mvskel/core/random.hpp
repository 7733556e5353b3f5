#pragma once
// Seeded random numbers that give the same sequence on every platform and standard library
// (std::normal_distribution does not), so a scene and seed give byte-identical output.
#include <cmath>
#include <cstdint>

namespace mvskel::core {

// xoshiro256** (Blackman & Vigna 2018), seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  // A generator for a named sub-stream (camera 3's depth noise...): independent of the others and
  // of the order in which streams are created.
  static Rng stream(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0);

  std::uint64_t next_u64();
  double uniform();                          // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal();                           // N(0, 1), Box-Muller with the spare kept
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }
  std::uint64_t below(std::uint64_t n);      // uniform integer in [0, n)
  int poisson(double mean);                  // Knuth's method (mean <= ~50)

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

std::uint64_t splitmix64(std::uint64_t& state);

}  // namespace mvskel::core
