#pragma once
// The candidate library of the sim-vs-measured workflow: effects the model of eq. 2.1-2.3 may
// be missing, each with its parameters. An EffectSet holds one value for every parameter;
// "absent" is the neutral value (zero delay, unit scales, zero force, ...), so the same
// replay serves the bare model and any combination.
//
//   actuator_delay     {delay_s}                 thesis 3.1.2: demands take effect delay_s later
//   actuator_lag       {time_constant_s}         first-order response of the jets to demands
//                                                (algorithm 1 of 3.2.2 with one time constant)
//   world_force        {force_N, direction_deg}  eq. 3.8, direction it pushes toward, cw from N
//   current            {speed_ms, direction_deg} water velocity, direction it flows toward; C
//                                                and D act on the velocity relative to water
//   stinger_asymmetry  {yaw_moment_per_neg_surge} section 2.3.1: extra yaw moment [N m] per
//                                                percent of negative surge demand
//   inertia_mismatch   {iz_scale, m_scale}       true I_z and m over the model's
//   velocity_bias      {u, v, r}                 constant bias of the measured velocities
//   waves              {gain_north, gain_east, gain_yaw, natural_frequency_rad_s, damping}
//                                                eq. 3.5-3.7 (stochastic): K_w per NED DOF
#include <map>
#include <string>
#include <vector>

#include "model/vessel_model.hpp"

namespace usv::simgap {

using model::Vector3;

enum class EffectKind {
  kActuatorDelay,
  kActuatorLag,
  kWorldForce,
  kCurrent,
  kStingerAsymmetry,
  kInertiaMismatch,
  kVelocityBias,
  kWaves,
};
inline constexpr int kEffectKinds = 8;

struct EffectSet {
  double delay_s = 0.0;
  double lag_time_constant_s = 0.0;
  double world_force_north_N = 0.0;
  double world_force_east_N = 0.0;
  double current_north_ms = 0.0;
  double current_east_ms = 0.0;
  /// Extra yaw moment per percent of negative surge demand: N += c max(0, -x_d). In eq. 2.2
  /// this is exactly k7_neg -> k7_neg - c, so the replay folds it into the model.
  double yaw_moment_per_neg_surge = 0.0;
  /// Whether the asymmetry also acts with the Stinger raised (section 2.3.1 shows it with the
  /// Stinger submerged; a skewed mounting may act in both states).
  bool asymmetry_when_raised = false;
  /// Whether the logged velocities are relative to the water (e.g. a water-track log)
  /// instead of over ground (the INS, default). The pose always moves over ground.
  bool current_measured_relative = false;
  double iz_scale = 1.0;
  double m_scale = 1.0;
  Vector3 velocity_bias = Vector3::Zero();  // [u m/s, v m/s, r rad/s]
  // Waves (eq. 3.5-3.7) are stochastic: the deterministic replay does not draw them; the
  // workflow detects them from the residual spectrum and the generator draws them.
  double wave_gain_north = 0.0;         // K_w of the NED x force [N per unit white noise]
  double wave_gain_east = 0.0;          // K_w of the NED y force [N]
  double wave_gain_yaw = 0.0;           // K_w of yaw [N m per unit white noise]
  double wave_natural_frequency = 1.4;  // omega_n [rad/s]
  double wave_damping = 0.1;            // lambda [-]
};

/// One candidate of the library: its public name and parameters, and the internal
/// parameterisation the fit works in (Cartesian for forces and currents, so that the fit is
/// smooth through zero).
struct Candidate {
  EffectKind kind;
  std::string name;
  std::vector<std::string> internal_names;
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<double> neutral;  // the value meaning "absent"
  std::vector<double> scale;    // typical size: finite-difference steps and start offsets
};

const std::vector<Candidate>& candidate_library();
const Candidate& candidate(EffectKind kind);
/// Parses a public name ("actuator_delay", ...); throws std::invalid_argument.
EffectKind effect_kind(const std::string& name);

/// Internal parameters of one effect, read from or written into an EffectSet.
std::vector<double> get_internal(const EffectSet& effects, EffectKind kind);
void set_internal(EffectSet& effects, EffectKind kind, const std::vector<double>& values);
/// Resets one effect to its neutral value.
void clear_effect(EffectSet& effects, EffectKind kind);

/// Public parameters of an effect, with 95 % intervals from the covariance of the internal
/// parameters (delta method).
struct PublicParams {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<double> ci_low;
  std::vector<double> ci_high;
};
PublicParams public_params(const EffectSet& effects, EffectKind kind,
                           const std::vector<std::vector<double>>& internal_covariance);

/// The vessel with the model-side effects folded in: inertia scales on m and I_z (both
/// models), the Stinger asymmetry on k7_neg (submerged; raised too when flagged).
model::VesselParams apply_to_vessel(const model::VesselParams& vessel, const EffectSet& effects);

/// Eq. 3.8 in BODY at heading psi: [F cos(alpha - psi), F sin(alpha - psi), 0].
inline Vector3 world_force_body(const EffectSet& e, double cos_psi, double sin_psi) {
  return Vector3(e.world_force_north_N * cos_psi + e.world_force_east_N * sin_psi,
                 -e.world_force_north_N * sin_psi + e.world_force_east_N * cos_psi, 0.0);
}
/// The current in BODY at heading psi (R(psi)^T V_c).
inline Vector3 current_body(const EffectSet& e, double cos_psi, double sin_psi) {
  return Vector3(e.current_north_ms * cos_psi + e.current_east_ms * sin_psi,
                 -e.current_north_ms * sin_psi + e.current_east_ms * cos_psi, 0.0);
}

}  // namespace usv::simgap
