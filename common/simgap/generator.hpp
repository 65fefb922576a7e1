#pragma once
// Synthetic logs for blind tests of the workflow: identification-style demand sequences like
// the thesis' test days (held steps, zig-zags while reversing, zero demands; the Stinger
// alternating raised/submerged), replayed through the model with hidden effects, with the
// velocity measurement noise of eq. 3.4 / table 3.1.
#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "model/vessel_model.hpp"
#include "simgap/effects.hpp"
#include "simgap/log.hpp"

namespace usv::simgap {

struct GeneratorOptions {
  double duration_s = 900.0;
  double period_s = 0.1;                 // 10 Hz (section 2.4)
  double stinger_period_s = 180.0;       // raised, submerged, raised, ...
  Vector3 noise_std{0.01, 0.01, 0.002};  // table 3.1 sigma_w
  double step_s = 0.01;
};

/// Demands and Stinger column of an identification run (pose and velocity left zero).
Log demand_schedule(const GeneratorOptions& options, core::RandomStream& random);

/// Replays the schedule through the model with `effects` and fills pose (noise-free) and
/// measured velocities (truth + bias + white noise). Waves, when effects.wave_gain > 0, are
/// drawn as eq. 3.5 in each DOF from `random` and added as a NED force.
Log simulate_log(const model::VesselParams& vessel, const Log& schedule, const EffectSet& effects,
                 const GeneratorOptions& options, core::RandomStream& random);

/// A random magnitude (and direction) for one effect of the library, sized so that the
/// effect is of the order the thesis reports (e.g. 0.2-1 s delay, 60-300 N force).
void draw_effect(EffectSet& effects, EffectKind kind, core::RandomStream& random);

}  // namespace usv::simgap
