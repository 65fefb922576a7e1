#include "simgap/generator.hpp"

#include <cmath>

#include "core/angles.hpp"
#include "simgap/output.hpp"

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

sim::SimParams hidden_effects_params(const EffectSet& effects, const GeneratorOptions& o) {
  sim::SimParams params = simulator_params(effects, o.noise_std);
  params.integrator = o.integrator;
  params.io_period_s = o.period_s;
  sim::validate(params);
  return params;
}

Log simulate_log(const model::VesselParams& vessel, const Log& schedule,
                 const sim::SimParams& params, std::uint64_t seed) {
  Log log = schedule;
  sim::Simulator simulator(vessel, params, seed);
  // From rest at the origin; the AUV far away (it plays no part in these logs).
  simulator.reset(Vector3::Zero(), Vector3::Zero(), core::Pose2D{1e5, 1e5, 0.0});
  for (std::size_t k = 0; k < log.size(); ++k) {
    simulator.set_stinger(log.stinger[k] ? sim::StingerState::kSubmerged
                                         : sim::StingerState::kRaised);
    const sim::NavMeasurement nav = simulator.navigation();
    log.eta[k] = nav.eta;
    if (log.eta[k].z() == -core::kPi) log.eta[k].z() = core::kPi;  // (-pi, pi] as the logs
    log.nu[k] = nav.nu;
    simulator.step(log.demand[k], sim::StingerCommand::kNone);
  }
  return log;
}

Log simulate_log(const model::VesselParams& vessel, const Log& schedule, const EffectSet& effects,
                 const GeneratorOptions& options, std::uint64_t seed) {
  return simulate_log(vessel, schedule, hidden_effects_params(effects, options), seed);
}

EffectSet simulated_truth(const sim::SimParams& params) { return effects_from_sim(params); }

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
      // The navigation measures over ground (INS) or through the water (a log speed).
      e.current_measured_relative = random.uniform() < 0.3;
      break;
    }
    case EffectKind::kStingerAsymmetry:
      e.yaw_moment_per_neg_surge = magnitude(random, 0.5, 3.0);
      // Submerged only (fig. 2.8/2.9), or in both states (a skewed jet allocation).
      e.asymmetry_when_raised = random.uniform() < 0.3;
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
      // Around table 3.2 (K_w 1000, lambda 0.1, omega_n 1.4), not at it; each DOF its own
      // gain (the thesis uses one value for all three).
      e.wave_gain_north = random.uniform(300.0, 1200.0);
      e.wave_gain_east = random.uniform(300.0, 1200.0);
      e.wave_gain_yaw = random.uniform(300.0, 1200.0);
      e.wave_natural_frequency = random.uniform(1.0, 2.0);
      e.wave_damping = random.uniform(0.06, 0.2);
      break;
  }
}

}  // namespace usv::simgap
