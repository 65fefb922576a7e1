// Lockstep missions (DESIGN.md section 4, way 3) of the normal scenario: one mission per
// iteration on one thread, and campaigns of 64 missions on one and on two worker threads
// (lockstep::run_campaign, as usv-campaign --jobs J). Counters: missions per second, simulated
// seconds per wall second (the real-time factor) and wall milliseconds per 300 s of simulated
// mission. Targets: a 300 s mission in <= 3 ms on one core, >= 1.8x with two jobs.
#include <benchmark/benchmark.h>

#include "control/preset.hpp"
#include "lockstep/campaign.hpp"
#include "lockstep/runner.hpp"
#include "lockstep/scenario.hpp"

namespace {

const usv::lockstep::RunSetup& normal_setup() {
  static const usv::lockstep::RunSetup setup = [] {
    const usv::lockstep::Scenario scenario =
        usv::lockstep::load_scenario(std::string(USV_SOURCE_DIR) + "/config/scenarios/normal.yaml");
    return usv::lockstep::make_setup(
        scenario, usv::control::load_preset(scenario.presets_dir, scenario.params.preset));
  }();
  return setup;
}

void report(benchmark::State& state, double missions, double simulated_s) {
  state.counters["missions_per_s"] = benchmark::Counter(missions, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  // Inverted rate: wall seconds per simulated second, times 300 s and 1000 ms/s.
  state.counters["ms_per_300s_mission"] = benchmark::Counter(
      simulated_s / 300e3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_LockstepMission(benchmark::State& state) {
  const usv::lockstep::RunSetup& setup = normal_setup();
  std::uint64_t seed = 1;
  double simulated_s = 0.0, missions = 0.0;
  for (auto _ : state) {
    const usv::lockstep::RunResult r = usv::lockstep::run_mission(setup, seed++);
    benchmark::DoNotOptimize(r.recovered);
    simulated_s += r.time_s;
    missions += 1.0;
  }
  report(state, missions, simulated_s);
}

void BM_LockstepCampaign(benchmark::State& state) {
  const usv::lockstep::RunSetup& setup = normal_setup();
  usv::lockstep::CampaignSpec spec;
  spec.scenario = "normal";
  // Missions differ in length (about 150 to 300 s): with few per campaign the last one leaves
  // the other job idle, which a real campaign of hundreds of runs does not see. 64 keeps that
  // tail below a few per cent of a campaign.
  spec.runs = 64;
  const int jobs = static_cast<int>(state.range(0));
  double simulated_s = 0.0, missions = 0.0;
  for (auto _ : state) {
    const auto results = usv::lockstep::run_campaign(setup, spec, jobs, 0, 1);
    for (const auto& r : results) simulated_s += r.time_s;
    missions += static_cast<double>(results.size());
    spec.base_seed += static_cast<std::uint64_t>(spec.runs);
  }
  report(state, missions, simulated_s);
}

}  // namespace

BENCHMARK(BM_LockstepMission)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_LockstepCampaign)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK_MAIN();
