#pragma once
// Seeded random streams. Every stochastic part of the simulator and of the campaigns draws
// from its own stream, derived from (seed, stream id), so that switching one effect on or off
// does not change what another effect draws, and a run is replayable from its seed.
#include <cmath>
#include <cstdint>
#include <random>

namespace usv::core {

/// SplitMix64 finaliser: a well-mixed 64-bit value from a seed and a stream id.
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// A deterministic random stream. Normal draws use the polar method on our own uniform draws so
/// the sequence is the same with any standard library (std::normal_distribution is not
/// specified).
class RandomStream {
 public:
  RandomStream() : RandomStream(0, 0) {}
  RandomStream(std::uint64_t seed, std::uint64_t stream) : engine_(mix_seed(seed, stream)) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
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
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace usv::core
