#pragma once
// Seeded random streams. Every stochastic part of the simulator and of the campaigns draws
// from its own stream, derived from (seed, stream id), so that switching one effect on or off
// does not change what another effect draws, and a run is replayable from its seed.
#include <cmath>
#include <cstdint>

namespace usv::core {

/// SplitMix64's output function: a well-mixed 64-bit value from any 64-bit input.
inline std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio, odd

/// A well-mixed 64-bit value from a seed and a stream id.
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64_mix(seed + kGoldenGamma * (stream + 1));
}

/// A deterministic random stream. The generator is SplitMix64 (Steele, Lea and Flood, 2014: a
/// Weyl sequence through the mixer above; passes BigCrush, period 2^64, far beyond the 10^7
/// draws of a long mission), started from the mixed (seed, stream id). It is a few cycles per
/// draw where std::mt19937_64 refills 312 words at a time, and a mission draws a dozen normals
/// per 0.1 s tick. Normal draws use the polar method on our own uniform draws, so the sequence
/// is the same with any standard library (std::normal_distribution is not specified).
class RandomStream {
 public:
  RandomStream() : RandomStream(0, 0) {}
  RandomStream(std::uint64_t seed, std::uint64_t stream) : state_(mix_seed(seed, stream)) {}

  /// The next 64 random bits.
  std::uint64_t next() {
    state_ += kGoldenGamma;
    return splitmix64_mix(state_);
  }

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal N(0, 1): Marsaglia's polar method, a pair per accepted point of the unit
  /// disc (acceptance pi/4), one log and one square root per pair and no trigonometry.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0, v = 0.0, radius2 = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      radius2 = u * u + v * v;
    } while (radius2 >= 1.0 || radius2 == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(radius2) / radius2);
    spare_ = v * scale;
    has_spare_ = true;
    return u * scale;
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace usv::core
