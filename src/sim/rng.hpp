// A deterministic random source for the benchmark world. std::mt19937_64 is specified bit-exactly
// by the standard, but std::uniform_real_distribution / std::normal_distribution are not (libstdc++
// and libc++ give different numbers), so every distribution here is written out by hand: the same
// seed gives the same scenes, noise and files on every standard library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace srp::sim {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  uint64_t bits() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi] (inclusive) by rejection, so without modulo bias.
  int uniform_int(int lo, int hi) {
    const uint64_t span = uint64_t(int64_t(hi) - int64_t(lo)) + 1;
    const uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    uint64_t r;
    do r = engine_(); while (r >= limit);
    return lo + int(r % span);
  }
  bool chance(double p) { return uniform() < p; }
  // Standard normal by the Box-Muller transform; the second value of each pair is kept for the
  // next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // A seed for an independent sub-stream (e.g. one per scene), so that changing how much one
  // scene draws does not shift the next one.
  static uint64_t derive(uint64_t seed, uint64_t stream) {
    // SplitMix64 finaliser over the pair: well-mixed, fixed, portable.
    uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace srp::sim
