#pragma once
// Blind cases made by the project's simulator (common/sim: its own RK4 integration, delay
// queue, world force, current and noise), not by the workflow's replay engine, so that the
// workflow is judged on logs it did not make itself.
#include <string>
#include <vector>

#include "blind_cases.hpp"
#include "sim/simulator.hpp"

namespace usv::simgap::blind {

/// The effects the simulator can hide, and the truth in the workflow's terms.
struct SimCase {
  std::uint64_t seed = 0;
  std::vector<EffectKind> hidden;
  double duration_s = 360.0;
};

inline Outcome run_sim_case(const model::VesselParams& vessel, const SimCase& c) {
  GeneratorOptions generator;
  generator.duration_s = c.duration_s;
  core::RandomStream random(c.seed, 78);
  const Log schedule = demand_schedule(generator, random);
  sim::SimParams params;
  params.measurement_noise.enabled = true;  // table 3.1
  EffectSet truth;
  for (EffectKind kind : c.hidden) {
    draw_effect(truth, kind, random);
    if (kind == EffectKind::kActuatorDelay) {
      // The simulator's queue of section 3.1.2 puts a demand in effect N+1 ticks after it
      // was sent, N = delay_s / io period: the delay in effect is (N+1) periods.
      const int ticks = static_cast<int>(std::lround(truth.delay_s / 0.1));
      params.actuator_delay.enabled = true;
      params.actuator_delay.delay_s = 0.1 * (ticks - 1);
      truth.delay_s = 0.1 * ticks;
    }
    if (kind == EffectKind::kWorldForce) {
      params.world_force.enabled = true;
      params.world_force.force_N = std::hypot(truth.world_force_north_N, truth.world_force_east_N);
      params.world_force.direction_deg =
          core::rad2deg(std::atan2(truth.world_force_east_N, truth.world_force_north_N));
    }
    if (kind == EffectKind::kCurrent) {
      params.current.enabled = true;
      params.current.speed_ms = std::hypot(truth.current_north_ms, truth.current_east_ms);
      params.current.direction_deg =
          core::rad2deg(std::atan2(truth.current_east_ms, truth.current_north_ms));
    }
  }
  sim::Simulator simulator(vessel, params, c.seed);
  simulator.reset(Vector3::Zero(), Vector3::Zero(), core::Pose2D{5000.0, 5000.0, 0.0});
  Log log = schedule;
  for (std::size_t k = 0; k < log.size(); ++k) {
    simulator.set_stinger(log.stinger[k] ? sim::StingerState::kSubmerged
                                         : sim::StingerState::kRaised);
    const sim::NavMeasurement nav = simulator.navigation();
    log.eta[k] = nav.eta;
    log.nu[k] = nav.nu;
    simulator.step(log.demand[k], sim::StingerCommand::kNone);
  }
  const ReplayEngine engine(vessel, log);
  Identifier identifier(engine, IdentifyOptions{});
  const Identification id = identifier.run();
  Outcome out;
  out.truth = join(c.hidden);
  std::vector<EffectKind> named;
  for (const auto& e : id.effects) named.push_back(e.kind);
  out.named = id.verdict == "effects_found"   ? join(named)
              : id.verdict == "not_separable" ? "not_separable:" + join(named)
                                              : id.verdict;
  out.right = c.hidden.empty() ? id.verdict == "no_missing_effect"
                               : (id.verdict == "effects_found" && join(named) == out.truth);
  if (out.right) {
    for (EffectKind kind : c.hidden)
      out.params_ok = params_within(kind, truth, id.fitted, out.param_detail) && out.params_ok;
  }
  out.gap_ratio = gap_ratio(vessel, log, id.fitted);
  return out;
}

/// Case i of a simulator campaign: null, delay, world force, current, then pairs.
inline SimCase make_sim_case(std::uint64_t campaign_seed, int index, double duration_s) {
  static const std::vector<std::vector<EffectKind>> cycle{
      {},
      {EffectKind::kActuatorDelay},
      {EffectKind::kWorldForce},
      {EffectKind::kCurrent},
      {EffectKind::kActuatorDelay, EffectKind::kWorldForce},
      {EffectKind::kActuatorDelay, EffectKind::kCurrent},
      {EffectKind::kWorldForce, EffectKind::kCurrent}};
  SimCase c;
  c.seed = campaign_seed * 1000 + static_cast<std::uint64_t>(index);
  c.duration_s = duration_s;
  c.hidden = cycle[static_cast<std::size_t>(index) % cycle.size()];
  return c;
}

}  // namespace usv::simgap::blind
