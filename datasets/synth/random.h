#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "core/base/random.h"

namespace ego::synth {

// Random numbers that are the same on every platform and library version:
// std::mt19937_64 is specified bit for bit by the standard, its distributions
// are not, so every distribution here is derived from the raw 64-bit words.
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi] (inclusive); the modulo bias is below 2^-40 for small ranges.
  int UniformInt(int lo, int hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(engine_() % span);
  }
  bool Bernoulli(double p) { return Uniform() < p; }
  // +1 or -1 with equal probability.
  double Sign() { return (engine_() >> 63) ? 1.0 : -1.0; }
  // Standard normal by Box-Muller (one of the pair; simple and portable).
  double Gaussian() {
    const double u1 = 1.0 - Uniform();  // (0, 1]: log stays finite
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  // A fresh seed for a sub-generator, so that adding draws in one part of a
  // generator does not shift the numbers of another.
  uint64_t Fork() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

// A stateless hash of two words (SplitMix64, core/base/random.h) for
// per-pixel and per-lattice-point randomness, which keeps results
// independent of evaluation order (threads).
inline uint64_t HashCombine(uint64_t a, uint64_t b) { return SplitMix64(a ^ SplitMix64(b)); }

// Uniform in [0, 1) from a hash value.
inline double HashToUnit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

}  // namespace ego::synth
