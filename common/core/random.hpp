#pragma once
// Seeded random streams. Every stochastic part of the simulator and of the campaigns draws
// from its own stream, derived from (seed, stream id), so that switching one effect on or off
// does not change what another effect draws, and a run is replayable from its seed.
#include <cmath>
#include <cstdint>
#include <random>

namespace usv::core {

inline constexpr std::uint64_t kSplitMix64Gamma = 0x9E3779B97F4A7C15ULL;

/// The SplitMix64 finaliser (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", 2014): a bijective mix of all 64 bits.
inline std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// SplitMix64 finaliser: a well-mixed 64-bit value from a seed and a stream id.
inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64_mix(seed + kSplitMix64Gamma * (stream + 1));
}

/// SplitMix64 as a generator (same paper): a Weyl sequence through the finaliser, 64 bits of
/// state, period 2^64, passes BigCrush. A few times cheaper per draw than mt19937_64 and
/// trivially copied: the engine of the simulator's highest-rate noise (the wave model's six
/// normal draws per internal step). A std uniform random bit generator.
class SplitMix64 {
 public:
  using result_type = std::uint64_t;
  explicit SplitMix64(std::uint64_t state = 0) : state_(state) {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() {
    state_ += kSplitMix64Gamma;
    return splitmix64_mix(state_);
  }

 private:
  std::uint64_t state_;
};

/// The layers of the ziggurat method for the standard normal (Marsaglia and Tsang, "The
/// ziggurat method for generating random variables", 2000), derived here rather than copied:
/// the area under f(x) = exp(-x^2 / 2), x >= 0, is cut into kLayers pieces of equal area v,
/// layer 0 being the base rectangle [0, r] x [0, f(r)] together with the tail x > r, layer
/// i >= 1 the rectangle [0, x[i]] x [f(x[i]), f(x[i+1])]. r is found by bisection so that the
/// top layer closes at f = 1.
struct ZigguratTable {
  static constexpr int kLayers = 256;
  double x[kLayers + 1];  // x[0] = v / f(r) (base layer's width), x[1] = r, ..., x[kLayers] = 0
  double f[kLayers + 1];  // f(x[i]); f[kLayers] = 1
  double r = 0.0;         // start of the tail

  ZigguratTable() {
    double lo = 2.0, hi = 5.0;  // brackets r for 256 layers
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (build(mid) ? lo : hi) = mid;
    }
    build(lo);
  }

 private:
  static double density(double x) { return std::exp(-0.5 * x * x); }
  // Builds the layers for a tail start; true when they reach f = 1 by the top layer (too
  // fat: the tail must start further out).
  bool build(double tail_start) {
    constexpr double kHalfPi = 1.57079632679489661923;
    r = tail_start;
    const double v = r * density(r) + std::sqrt(kHalfPi) * std::erfc(r / std::sqrt(2.0));
    x[0] = v / density(r);
    f[0] = 0.0;  // unused: layer 0 has its own rule
    x[1] = r;
    f[1] = density(r);
    for (int i = 2; i < kLayers; ++i) {
      const double next_f = f[i - 1] + v / x[i - 1];
      if (next_f >= 1.0) return true;
      x[i] = std::sqrt(-2.0 * std::log(next_f));
      f[i] = next_f;
    }
    x[kLayers] = 0.0;
    f[kLayers] = 1.0;
    return f[kLayers - 1] + v / x[kLayers - 1] >= 1.0;
  }
};

inline const ZigguratTable& ziggurat_table() {
  static const ZigguratTable table;
  return table;
}

namespace detail {
// A ziggurat draw outside the part of its layer that lies under f: the tail (layer 0) or the
// layer's wedge. Returns |x| >= 0, or -1 when the draw is rejected and must be drawn anew.
// Rare (~1 % of draws), so kept out of line, away from the fast path.
template <class Engine>
[[gnu::noinline]] double ziggurat_edge(Engine& engine, int layer, double z) {
  const ZigguratTable& t = ziggurat_table();
  auto uniform = [&engine] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  if (layer == 0) {
    // The tail x > r (Marsaglia 1964): r + a, a exponential with rate r, accepted with
    // probability exp(-a^2 / 2).
    while (true) {
      const double a = -std::log(1.0 - uniform()) / t.r;
      const double b = -std::log(1.0 - uniform());
      if (2.0 * b > a * a) return t.r + a;
    }
  }
  // The wedge between x[layer + 1] and x[layer]: accept under the curve.
  const double y = t.f[layer] + uniform() * (t.f[layer + 1] - t.f[layer]);
  return y < std::exp(-0.5 * z * z) ? z : -1.0;
}
}  // namespace detail

/// Standard normal N(0, 1) by the ziggurat method (ZigguratTable) from any 64-bit engine:
/// mostly one draw, without the logarithm and sine/cosine of Box-Muller (~99 % of draws).
template <class Engine>
double normal_ziggurat(Engine& engine) {
  static_assert(Engine::min() == 0 && Engine::max() == ~std::uint64_t{0}, "64-bit engine");
  const ZigguratTable& t = ziggurat_table();
  while (true) {
    // One draw gives the layer (low 8 bits), the sign (bit 8) and the position along the
    // layer (the top 53 bits): disjoint bits, so they are independent.
    const std::uint64_t bits = engine();
    const int layer = static_cast<int>(bits & 0xFF);
    const double sign = (bits & 0x100) != 0 ? -1.0 : 1.0;
    const double z = static_cast<double>(bits >> 11) * 0x1.0p-53 * t.x[layer];
    if (z < t.x[layer + 1]) return sign * z;  // inside the part of the layer under f
    const double edge = detail::ziggurat_edge(engine, layer, z);
    if (edge >= 0.0) return sign * edge;
  }
}

/// A deterministic random stream. Normal draws use Box-Muller on our own uniform draws so the
/// sequence is the same with any standard library (std::normal_distribution is not specified).
class RandomStream {
 public:
  RandomStream() : RandomStream(0, 0) {}
  RandomStream(std::uint64_t seed, std::uint64_t stream) : engine_(mix_seed(seed, stream)) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal N(0, 1).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0.0;
    do {
      u1 = uniform();
    } while (u1 <= 0.0);
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    constexpr double kTwoPi = 6.283185307179586476925;
    spare_ = radius * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return radius * std::cos(kTwoPi * u2);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace usv::core
