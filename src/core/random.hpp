// Counter-based random streams (perception, motion planning): every random draw is derived from (seed, a key
// naming what is being sampled, an index), never from a shared generator, so that results do not
// depend on how work is split over threads.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

namespace srp {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline uint64_t mix_seed(uint64_t a, uint64_t b) { return splitmix64(a ^ splitmix64(b + 0x632BE59BD9B4E019ull)); }

// xoshiro256** seeded by splitmix64.
class Rng {
 public:
  explicit Rng(uint64_t seed) {
    for (auto& w : s_) w = seed = splitmix64(seed);
  }
  uint64_t next() {
    const uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  double uniform() { return double(next() >> 11) * 0x1p-53; }           // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  size_t below(size_t n) { return size_t(uniform() * double(n)) % n; }  // n > 0
  double normal() {  // Box-Muller (one of the pair; simple and stream-stable)
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  // Uniform on SO(3) (Shoemake's method).
  Eigen::Quaterniond rotation() {
    const double u1 = uniform(), u2 = 6.283185307179586 * uniform(), u3 = 6.283185307179586 * uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace srp
