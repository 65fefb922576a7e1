#pragma once
// Synthetic logs for blind tests of the workflow, made by the project's simulator
// (common/sim): identification-style demand sequences like the thesis' test days (held
// steps, zig-zags while reversing, zero demands; the Stinger alternating raised/submerged)
// are sent to sim::Simulator, whose navigation output (pose, velocities with the measurement
// noise of eq. 3.4 / table 3.1) becomes the log. The hidden effects reach the simulator as
// the effects file the workflow itself writes (effects_yaml), loaded through the simulator's
// own schema, so what generated the data is exactly what the workflow's answer would load.
#include <cstdint>
#include <string>
#include <vector>

#include "core/random.hpp"
#include "model/vessel_model.hpp"
#include "sim/simulator.hpp"
#include "simgap/effects.hpp"
#include "simgap/log.hpp"

namespace usv::simgap {

struct GeneratorOptions {
  double duration_s = 900.0;
  double period_s = 0.1;                 // 10 Hz (section 2.4)
  double stinger_period_s = 180.0;       // raised, submerged, raised, ...
  Vector3 noise_std{0.01, 0.01, 0.002};  // table 3.1 sigma_w
  std::string integrator = "rk4";        // the simulator's own default
};

/// Demands and Stinger column of an identification run (pose and velocity left zero).
Log demand_schedule(const GeneratorOptions& options, core::RandomStream& random);

/// The simulator parameters that hide `effects`: the workflow's effects file text for them,
/// loaded by the simulator's schema, with the generator's integrator.
sim::SimParams hidden_effects_params(const EffectSet& effects, const GeneratorOptions& options);

/// Runs the schedule through sim::Simulator with `params` (seeded by `seed`: measurement
/// noise and waves) and fills pose and measured velocities from its navigation output. The
/// Stinger column switches the simulator's model directly (set_stinger), as in a log.
Log simulate_log(const model::VesselParams& vessel, const Log& schedule,
                 const sim::SimParams& params, std::uint64_t seed);

/// Both in one: the simulator log of `schedule` with `effects` hidden.
Log simulate_log(const model::VesselParams& vessel, const Log& schedule, const EffectSet& effects,
                 const GeneratorOptions& options, std::uint64_t seed);

/// The hidden effects as the simulator holds them, in the workflow's terms (e.g. a delay
/// quantised to the queue's io ticks): the truth a blind case is scored against.
EffectSet simulated_truth(const sim::SimParams& params);

/// A random magnitude (and direction) for one effect of the library, sized so that the
/// effect is of the order the thesis reports (e.g. 0.2-1 s delay, 60-300 N force).
void draw_effect(EffectSet& effects, EffectKind kind, core::RandomStream& random);

}  // namespace usv::simgap
