#include "simgap/generator.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "sim/effects.hpp"
#include "simgap/replay.hpp"

namespace usv::simgap {

namespace {
double pick_sign(core::RandomStream& random) { return random.uniform() < 0.5 ? -1.0 : 1.0; }
double magnitude(core::RandomStream& random, double lo, double hi) {
  return pick_sign(random) * random.uniform(lo, hi);
}
}  // namespace

Log demand_schedule(const GeneratorOptions& o, core::RandomStream& random) {
  Log log;
  log.period_s = o.period_s;
  const auto n = static_cast<std::size_t>(std::floor(o.duration_s / o.period_s + 1e-9)) + 1;
  std::size_t k = 0;
  auto emit = [&](const Vector3& demand, double seconds) {
    const auto count = static_cast<std::size_t>(std::max(1.0, std::round(seconds / o.period_s)));
    for (std::size_t i = 0; i < count && k < n; ++i, ++k) {
      const double t = static_cast<double>(k) * o.period_s;
      const int stinger = static_cast<int>(std::floor(t / o.stinger_period_s + 1e-9)) % 2;
      log.push(t, Vector3::Zero(), Vector3::Zero(), demand, stinger);
    }
  };
  while (k < n) {
    const double kind = random.uniform();
    if (kind < 0.15) {
      emit(Vector3::Zero(), random.uniform(10.0, 40.0));  // zero demands
    } else if (kind < 0.40) {
      // Zig-zag while reversing (fig. 2.8): constant negative surge, alternating yaw.
      const double surge = random.uniform(-75.0, -50.0);
      const int legs = 2 + static_cast<int>(random.uniform(0.0, 4.0));
      double yaw = pick_sign(random) * 60.0;
      for (int leg = 0; leg < legs; ++leg, yaw = -yaw) emit(Vector3(surge, 0.0, yaw), 8.0);
    } else {
      // Held step: surge either way, sometimes sway, usually some yaw.
      const double surge = random.uniform() < 0.1 ? 0.0 : random.uniform(-100.0, 80.0);
      const double sway = random.uniform() < 0.75 ? 0.0 : random.uniform(-40.0, 40.0);
      const double yaw = random.uniform() < 0.3 ? 0.0 : random.uniform(-80.0, 80.0);
      emit(Vector3(surge, sway, yaw), random.uniform(15.0, 40.0));
    }
  }
  return log;
}

Log simulate_log(const model::VesselParams& vessel, const Log& schedule, const EffectSet& effects,
                 const GeneratorOptions& o, core::RandomStream& random) {
  Log log = schedule;
  for (auto& e : log.eta) e.setZero();
  for (auto& v : log.nu) v.setZero();
  ReplayOptions replay;
  replay.step_s = o.step_s;
  if (effects.wave_gain > 0.0) {
    // Waves from the simulator's own implementation of eq. 3.5-3.7 (sim::WaveForce, table
    // 3.2 form), stepped at the physics step and averaged over each sample period.
    sim::WaveParams waves;
    waves.enabled = true;
    waves.gain.assign(3, effects.wave_gain);
    waves.damping.assign(3, effects.wave_damping);
    waves.natural_frequency.assign(3, effects.wave_natural_frequency);
    const int sub = std::max(1, static_cast<int>(std::lround(o.period_s / o.step_s)));
    sim::WaveForce force(waves, o.period_s / sub,
                         static_cast<std::uint64_t>(random.uniform() * 4294967296.0));
    replay.extra_force_ned.assign(log.size(), Vector3::Zero());
    for (auto& sample : replay.extra_force_ned) {
      for (int i = 0; i < sub; ++i) sample += force.step();
      sample /= sub;
    }
  }
  // Replay from rest with a noise-free "log" to get the truth.
  const ReplayEngine engine(vessel, log);
  const ReplayResult truth = engine.run(effects, replay);
  for (std::size_t k = 0; k < log.size(); ++k) {
    log.eta[k] = truth.eta[k];
    log.eta[k].z() = core::ssa(truth.eta[k].z());
    if (log.eta[k].z() == -core::kPi) log.eta[k].z() = core::kPi;  // (-pi, pi] as the logs
    Vector3 noise(random.normal(), random.normal(), random.normal());
    log.nu[k] = truth.measurement[k] + noise.cwiseProduct(o.noise_std);
  }
  return log;
}

void draw_effect(EffectSet& e, EffectKind kind, core::RandomStream& random) {
  switch (kind) {
    case EffectKind::kActuatorDelay:
      e.delay_s = random.uniform(0.2, 1.0);
      break;
    case EffectKind::kActuatorLag:
      e.lag_time_constant_s = random.uniform(0.3, 2.0);
      break;
    case EffectKind::kWorldForce: {
      const double force = random.uniform(60.0, 300.0);
      const double direction = random.uniform(0.0, 2.0 * core::kPi);
      e.world_force_north_N = force * std::cos(direction);
      e.world_force_east_N = force * std::sin(direction);
      break;
    }
    case EffectKind::kCurrent: {
      const double speed = random.uniform(0.1, 0.5);
      const double direction = random.uniform(0.0, 2.0 * core::kPi);
      e.current_north_ms = speed * std::cos(direction);
      e.current_east_ms = speed * std::sin(direction);
      break;
    }
    case EffectKind::kStingerAsymmetry:
      e.yaw_moment_per_neg_surge = magnitude(random, 0.5, 3.0);
      e.asymmetry_when_raised = false;
      break;
    case EffectKind::kInertiaMismatch:
      e.iz_scale = random.uniform() < 0.5 ? random.uniform(0.5, 0.8) : random.uniform(1.25, 2.0);
      e.m_scale = random.uniform(0.85, 1.2);
      break;
    case EffectKind::kVelocityBias:
      e.velocity_bias = Vector3(magnitude(random, 0.01, 0.05), magnitude(random, 0.01, 0.05),
                                magnitude(random, 0.002, 0.01));
      break;
    case EffectKind::kWaves:
      // Around table 3.2 (K_w 1000, lambda 0.1, omega_n 1.4), not at it.
      e.wave_gain = random.uniform(300.0, 1200.0);
      e.wave_natural_frequency = random.uniform(1.0, 2.0);
      e.wave_damping = random.uniform(0.06, 0.2);
      break;
  }
}

}  // namespace usv::simgap
