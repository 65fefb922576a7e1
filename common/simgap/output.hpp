#pragma once
// What the workflow writes: the updated vessel model, the effects file, the JSON verdict.
//
// Effects file: the simulator's effects-file groups and keys (integration, actuator_delay,
// world_force, current, measurement_noise, waves) where the simulator has the effect, plus
// `actuator_lag {enabled, time_constant_s}` and `velocity_bias {enabled, u, v, r}`, written
// only when found. Inertia mismatch and the Stinger asymmetry change the vessel coefficients
// (m, I_z, k7_neg), so they go into the vessel file, which loads wherever a vessel does.
#include <string>
#include <vector>

#include "config/schema.hpp"
#include "model/vessel_model.hpp"
#include "simgap/analysis.hpp"
#include "simgap/effects.hpp"
#include "simgap/identify.hpp"

namespace usv::simgap {

/// Every key of the effects file, declared once (for loading it back).
struct EffectsFileParams {
  std::string integrator = "euler";
  double internal_step_s = 0.01;
  double io_period_s = 0.1;
  bool delay_enabled = false;
  double delay_s = 0.0;
  bool lag_enabled = false;
  double lag_time_constant_s = 0.0;
  bool world_force_enabled = false;
  double force_N = 0.0;
  double force_direction_deg = 0.0;
  bool current_enabled = false;
  double current_speed_ms = 0.0;
  double current_direction_deg = 0.0;
  bool current_measured_relative = false;
  bool bias_enabled = false;
  double bias_u = 0.0, bias_v = 0.0, bias_r = 0.0;
  bool noise_enabled = true;
  std::vector<double> white_std{0.01, 0.01, 0.002};
  std::vector<double> bias_std{0.0, 0.0, 0.0};
  bool waves_enabled = false;
  std::vector<double> wave_gain{1000.0, 1000.0, 1000.0};
  std::vector<double> wave_damping{0.1, 0.1, 0.1};
  std::vector<double> wave_natural_frequency{1.4, 1.4, 1.4};
};
void declare(config::Schema& schema, EffectsFileParams& params);

/// The effects file text for an effect set (groups only for the effects present).
std::string effects_yaml(const EffectSet& effects, const Vector3& noise_std);
/// Loads an effects file back into an EffectSet (the vessel-side effects stay neutral).
EffectSet load_effects_file(const std::string& path);
EffectSet effects_from_file(const EffectsFileParams& params);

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
