// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Seeded Gaussian sensor noise. The normal deviates are made here (Marsaglia polar method on a
// 64-bit SplitMix/xoshiro256** stream) rather than with std::normal_distribution, whose output
// differs between standard libraries: the same seed gives the same trace everywhere, C++ or Python.
#include <cmath>
#include <cstdint>

namespace nanfsmc {

/// Seeded Gaussian noise (Marsaglia polar method on xoshiro256**): the same seed gives the same
/// numbers on every standard library, in C++ and Python.
class GaussianNoise {
 public:
  /// A stream seeded with seed.
  explicit GaussianNoise(std::uint64_t seed = 1) { reseed(seed); }
  /// Restarts the stream from seed.
  void reseed(std::uint64_t seed) {
    std::uint64_t z = seed;
    for (auto& s : s_) s = splitmix64(z);
    has_spare_ = false;
  }
  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal deviate.
  double standard_normal() {
    if (has_spare_) { has_spare_ = false; return spare_; }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  /// A normal deviate with standard deviation sigma.
  double operator()(double sigma) { return sigma * standard_normal(); }

 private:
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {  // xoshiro256**
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0]; s_[3] ^= s_[1]; s_[1] ^= s_[2]; s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  std::uint64_t s_[4]{};
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace nanfsmc
