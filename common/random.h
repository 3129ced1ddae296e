#pragma once

#include <cmath>
#include <cstdint>

namespace spatula {

/// SplitMix64's finaliser: a well-mixed 64-bit hash, for deriving seeds.
inline uint64_t MixSeed(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A small random stream whose values are fixed by its seed on every
/// platform and standard library (std's distributions are not): SplitMix64
/// for uniform draws, Box-Muller for normal ones.
class RandomStream {
 public:
  explicit RandomStream(uint64_t seed) : state_(seed) {}
  /// Uniform in [0, 1), 53 random bits.
  double Uniform01() {
    state_ = MixSeed(state_);
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Standard normal (mean 0, standard deviation 1).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // 1 - u in (0, 1]: the logarithm stays finite.
    const double radius = std::sqrt(-2.0 * std::log(1.0 - Uniform01()));
    const double angle = 2.0 * M_PI * Uniform01();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  uint64_t state_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace spatula
