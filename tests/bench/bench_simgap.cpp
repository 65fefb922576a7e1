// Seconds for the sim-vs-measured workflow on a 900 s log at 10 Hz (issue 8 target: <= 10 s):
// replay and localisation before, naming and fitting the effects, re-run after (the HTML
// report and its figures are not included: gnuplot runs as a separate process).
#include <benchmark/benchmark.h>

#include "core/random.hpp"
#include "simgap/analysis.hpp"
#include "simgap/generator.hpp"
#include "simgap/identify.hpp"

using namespace usv::simgap;

namespace {
const std::string kSource = USV_SOURCE_DIR;

void analyse_log(benchmark::State& state, const Log& log) {
  const auto vessel = usv::model::load_vessel(kSource + "/config/vessel/odin_stinger.yaml");
  for (auto _ : state) {
    const ReplayEngine engine(vessel, log);
    const ResidualAnalysis before = analyse(engine, EffectSet{});
    Identifier identifier(engine, IdentifyOptions{});
    const Identification id = identifier.run();
    const ResidualAnalysis after = analyse(engine, id.fitted);
    benchmark::DoNotOptimize(after.gap.pos_m);
    state.counters["effects"] = static_cast<double>(id.effects.size());
  }
  state.counters["samples"] = static_cast<double>(log.size());
}

void BM_SimGap900sDelaySample(benchmark::State& state) {
  analyse_log(state, read_log(kSource + "/tests/data/ex1_delay.csv.gz"));
}
void BM_SimGap900sNullSample(benchmark::State& state) {
  analyse_log(state, read_log(kSource + "/tests/data/ex3_null.csv.gz"));
}
void BM_SimGap900sHiddenPair(benchmark::State& state) {
  const auto vessel = usv::model::load_vessel(kSource + "/config/vessel/odin_stinger.yaml");
  GeneratorOptions options;
  usv::core::RandomStream random(5, 1);
  const Log schedule = demand_schedule(options, random);
  EffectSet truth;
  draw_effect(truth, EffectKind::kWorldForce, random);
  draw_effect(truth, EffectKind::kActuatorLag, random);
  analyse_log(state, simulate_log(vessel, schedule, truth, options, 7));
}
void BM_SimGap900sWavesAndDelay(benchmark::State& state) {
  const auto vessel = usv::model::load_vessel(kSource + "/config/vessel/odin_stinger.yaml");
  GeneratorOptions options;
  usv::core::RandomStream random(6, 1);
  const Log schedule = demand_schedule(options, random);
  EffectSet truth;
  draw_effect(truth, EffectKind::kWaves, random);
  draw_effect(truth, EffectKind::kActuatorDelay, random);
  analyse_log(state, simulate_log(vessel, schedule, truth, options, 7));
}
}  // namespace

BENCHMARK(BM_SimGap900sWavesAndDelay)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_SimGap900sDelaySample)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_SimGap900sNullSample)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_SimGap900sHiddenPair)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_MAIN();
