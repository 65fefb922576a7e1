// Simulator throughput: io steps (0.1 s each) and internal physics steps (integration.
// internal_step_s: one per io step by default) per second of wall time, for the bare model and
// with every effect on.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim/simulator.hpp"

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";

usv::sim::SimParams every_effect() {
  usv::sim::SimParams p;
  p.actuator_delay.enabled = true;
  p.actuator_transient.enabled = true;
  p.measurement_noise.enabled = true;
  p.waves.enabled = true;
  p.world_force.enabled = true;
  p.world_force.gusts = true;
  p.current.enabled = true;
  p.auv.jet_wash = true;
  p.auv.turn_when_struck = true;
  return p;
}

void run(benchmark::State& state, const usv::sim::SimParams& params) {
  usv::sim::Simulator sim(usv::model::load_vessel(kVesselFile), params, 1);
  sim.reset(usv::model::Vector3::Zero(), usv::model::Vector3::Zero(),
            usv::core::Pose2D{-50.0, 0.0, 0.0});
  std::int64_t tick = 0;
  for (auto _ : state) {
    const double t = 0.1 * static_cast<double>(tick);
    const usv::model::Vector3 demand(80.0 * std::sin(0.05 * t), 30.0 * std::sin(0.11 * t),
                                     60.0 * std::sin(0.07 * t));
    const auto command = tick % 3000 == 1000   ? usv::sim::StingerCommand::kLower
                         : tick % 3000 == 2500 ? usv::sim::StingerCommand::kRaise
                                               : usv::sim::StingerCommand::kNone;
    sim.step(demand, command);
    benchmark::DoNotOptimize(sim.navigation());
    ++tick;
  }
  const double io_steps = static_cast<double>(state.iterations());
  state.counters["io_steps_per_s"] = benchmark::Counter(io_steps, benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_s"] =
      benchmark::Counter(io_steps * sim.internal_steps_per_io(), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(io_steps * params.io_period_s, benchmark::Counter::kIsRate);
}

void BM_SimulatorBareModel(benchmark::State& state) { run(state, usv::sim::SimParams{}); }
void BM_SimulatorEveryEffect(benchmark::State& state) { run(state, every_effect()); }
}  // namespace

BENCHMARK(BM_SimulatorBareModel);
BENCHMARK(BM_SimulatorEveryEffect);
BENCHMARK_MAIN();
