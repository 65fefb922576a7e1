#pragma once
// What the workflow writes: the updated vessel model, the effects file, the JSON verdict.
//
// Effects file: the simulator's effects file (common/sim SimParams: integration,
// actuator_delay, actuator_lag, world_force, current, stinger_asymmetry, inertia_mismatch,
// velocity_bias, waves, measurement_noise), a group written only for an effect found. It goes
// with the vessel file the effects were found for; vessel_yaml() with apply_to_vessel() gives
// the same model with inertia mismatch and Stinger asymmetry folded into m, I_z and k7_neg.
#include <string>
#include <vector>

#include "config/schema.hpp"
#include "model/vessel_model.hpp"
#include "sim/simulator.hpp"
#include "simgap/analysis.hpp"
#include "simgap/effects.hpp"
#include "simgap/identify.hpp"

namespace usv::simgap {

/// The effects file text for an effect set (groups only for the effects present): the
/// simulator's effects file (sim::SimParams), which the simulator and usv-replay load.
std::string effects_yaml(const EffectSet& effects, const Vector3& noise_std);
/// The simulator's parameters of that same text, loaded through the simulator's own schema
/// (what the blind generator runs); throws config::ConfigError.
sim::SimParams simulator_params(const EffectSet& effects, const Vector3& noise_std);
/// The effects of a simulator effects file, in the workflow's terms (the delay in effect is
/// the queue's N+1 io periods). Effects the library does not have (transient, gusts, ...)
/// are ignored.
EffectSet effects_from_sim(const sim::SimParams& params);
/// Loads an effects file (sim::load_sim_params) into an EffectSet.
EffectSet load_effects_file(const std::string& path);

/// The vessel file text (all coefficients of both models and the Stinger).
std::string vessel_yaml(const model::VesselParams& vessel, const std::string& header_comment);

/// The verdict JSON of the issue:
/// {"verdict", "effects": [{"name", "params", "ci", "delta_bic"}], "disagreement": [{"state",
///  "t0", "t1", "regime"}], "gap_before": {"u","v","r","pos_m"}, "gap_after", "model_out"}.
std::string verdict_json(const Identification& identification,
                         const std::vector<FlaggedWindow>& disagreement, const Gap& before,
                         const Gap& after, const std::string& model_out);

/// Writes text to a file; throws std::runtime_error naming the file.
void write_text(const std::string& path, const std::string& text);

}  // namespace usv::simgap
