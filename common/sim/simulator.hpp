#pragma once
// The USV and AUV simulator core: the thesis' vessel models (eq. 2.1-2.3, tables 2.2/2.3,
// switched and blended by the Stinger state) integrated at a fixed internal step under the
// 10 Hz input/output rate, with every chapter-3 extension switchable on its own (effects.hpp).
// All effects off (the default) is the bare model.
//
// Frames and units (thesis table 2.1): eta = [x north m, y east m, psi rad cw from north] in
// local NED; nu = [u m/s, v m/s, r rad/s] in BODY. Demands in percent. Time int64 ns, starting
// at 0 at reset(); each step() advances exactly one io period.
//
// One io period (step()):
//   1. the sent demand passes the delay queue (3.1.2) and the transient (algorithm 1); the
//      result, the active demand, is held for the period (zero-order hold);
//   2. the Stinger state machine advances (raised, lowering, submerged, raising);
//   3. the disturbances (waves, wind and current) advance once and are held in NED;
//   4. io_period / internal_step physics steps (one by default) of RK4 (or Euler) on
//        M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = f(tau_active) + tau_asym + tau_wave + tau_world
//        eta_dot = R(psi) nu_r + [V_current; 0]
//      with nu_r the velocity relative to the water (nu_r = nu without current), the
//      disturbances turned into BODY at each stage's heading;
//   5. the AUV moves, contact is checked, the navigation sample and AUV fix are taken.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/schema.hpp"
#include "core/angles.hpp"
#include "core/pose.hpp"
#include "core/random.hpp"
#include "core/time.hpp"
#include "model/vessel_model.hpp"
#include "sim/contact.hpp"
#include "sim/effects.hpp"
#include "sim/jets.hpp"

namespace usv::sim {

enum class StingerCommand { kNone, kLower, kRaise };
enum class StingerState { kRaised, kLowering, kSubmerged, kRaising };
const char* to_string(StingerState state);

/// What the vessel's navigation reports: pose exact (high-grade INS, section 3.3.1),
/// velocities with measurement noise when that effect is on.
struct NavMeasurement {
  core::TimeNs stamp_ns;
  model::Vector3 eta;
  model::Vector3 nu;
};

/// One AUV fix: the AUV's nose point and heading.
struct AuvFix {
  core::TimeNs stamp_ns;
  core::Pose2D nose;
};

enum class Integrator { kRk4, kEuler };

/// Integration settings and every effect group. Also the effects file format: a YAML mapping
/// with the same groups (integration, actuator_delay, ..., contact), each key optional.
struct SimParams {
  double io_period_s = 0.1;
  double internal_step_s = 0.1;
  std::string integrator = "rk4";  // "rk4" or "euler" (the independent reference used Euler)
  ActuatorDelayParams actuator_delay;
  ActuatorTransientParams actuator_transient;
  ActuatorLagParams actuator_lag;
  MeasurementNoiseParams measurement_noise;
  VelocityBiasParams velocity_bias;
  WaveParams waves;
  WorldForceParams world_force;
  CurrentParams current;
  StingerAsymmetryParams stinger_asymmetry;
  InertiaMismatchParams inertia_mismatch;
  JetParams jets;
  AuvParams auv;
  AuvFixParams auv_fix;
  ContactParams contact;
};
void declare(config::Schema& schema, SimParams& params);
/// Loads an effects file (empty path: defaults); throws config::ConfigError.
SimParams load_sim_params(const std::string& path);
/// Checks what single-key ranges cannot (io period a whole multiple of the internal step,
/// min <= max pairs); throws config::ConfigError naming the key and value. The Simulator
/// constructor calls it.
void validate(const SimParams& params);

class Simulator {
 public:
  Simulator(const model::VesselParams& vessel, const SimParams& params, std::uint64_t seed);

  /// Starts a run at t = 0: USV state, AUV nose pose, Stinger raised, demands zero, every
  /// effect's state reset from the seed.
  void reset(const model::Vector3& usv_eta, const model::Vector3& usv_nu,
             const core::Pose2D& auv_nose);
  /// One io period with the demand the gateway sent this tick [%] and a Stinger command.
  void step(const model::Vector3& demand_pct, StingerCommand command);

  /// Puts the Stinger into a state at once (raised or submerged), e.g. to replay a log whose
  /// Stinger column switches the model directly. Lowering/raising are treated as their end.
  void set_stinger(StingerState state);

  core::TimeNs now() const { return now_ns_; }
  NavMeasurement navigation() const { return navigation_; }
  /// An AUV fix taken this tick, or nullopt (fixes are slower, jittered, may drop out).
  std::optional<AuvFix> auv_fix() const { return auv_fix_; }

  model::Vector3 usv_eta() const { return eta_; }
  /// The sine and cosine of usv_eta().z(), bit for bit those of core::sincos (computed once per
  /// heading: the simulator needs them for its own step).
  core::SinCos usv_heading() const { return heading_.of(eta_.z()); }
  /// BODY velocity over ground (nu_r + the current in BODY).
  model::Vector3 usv_nu() const;
  core::Pose2D auv_nose() const { return auv_nose_; }
  StingerState stinger_state() const { return stinger_state_; }
  /// 0 raised, 1 submerged; linear in time while lowering or raising.
  double stinger_fraction() const { return stinger_fraction_; }
  /// The demand the jets actually produce this period (after delay and transient) [%].
  model::Vector3 active_demand() const { return jet_demand_; }
  JetState jets() const { return jet_state(jet_demand_, params_.jets); }
  model::Vector3 stinger_tip_ned() const;
  /// The same with the heading's sine and cosine given (the simulator has them for the step).
  model::Vector3 stinger_tip_ned(const core::SinCos& heading) const;
  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  /// Once latched the AUV rides on the Stinger tip.
  bool auv_latched() const { return latched_; }

  /// Truth of the disturbances at the start of the last internal step, BODY [N, N, N m].
  model::Vector3 disturbance_force() const { return disturbance_body_; }
  const SimParams& params() const { return params_; }
  int internal_steps_per_io() const { return substeps_; }

 private:
  void advance_stinger(StingerCommand command);
  void refresh_model();
  void physics_step(double dt, const core::SinCos& heading);
  void move_auv(double dt);
  void check_contact(const model::Vector3& tip_before, const core::Pose2D& nose_before);
  void take_measurements();

  model::Vessel vessel_;
  SimParams params_;
  std::uint64_t seed_;
  Integrator integrator_;
  int substeps_;
  double internal_dt_s_;

  ActuatorDelay delay_;
  ActuatorTransient transient_;
  MeasurementNoise noise_;
  WaveForce waves_;
  WorldForce world_force_;
  core::RandomStream fix_random_;
  Vector3 current_ned_;  // current_velocity_ned(params.current), constant over a run

  // State of one run.
  core::TimeNs now_ns_ = 0;
  model::Vector3 eta_ = model::Vector3::Zero();
  // The sine and cosine of eta_.z() and of the AUV nose's heading, each computed once per value
  // (a cache, so mutable: stinger_tip_ned() is const).
  mutable core::SinCosMemo heading_;
  core::SinCosMemo nose_heading_;
  model::Vector3 nu_r_ = model::Vector3::Zero();  // velocity relative to the water, BODY
  model::HydroModel model_;
  StingerState stinger_state_ = StingerState::kRaised;
  double stinger_fraction_ = 0.0;
  double model_fraction_ = -1.0;  // fraction model_ was built for
  model::Vector3 active_demand_ = model::Vector3::Zero();
  model::Vector3 jet_demand_ = model::Vector3::Zero();  // after actuator_lag (= active without)
  model::Vector3 disturbance_body_ = model::Vector3::Zero();
  model::Vector3 disturbance_ned_ = model::Vector3::Zero();  // held over the io period
  core::Pose2D auv_nose_;
  model::Vector3 auv_velocity_ned_ = model::Vector3::Zero();  // [north, east, yaw rate]
  bool latched_ = false;
  core::Pose2D latch_offset_;  // AUV nose relative to the tip, in USV BODY, at latching
  bool contact_armed_ = true;  // re-armed when the tip is ahead of the nose plane again
  std::vector<ContactEvent> contacts_;
  NavMeasurement navigation_{};
  std::optional<AuvFix> auv_fix_;
  double next_fix_s_ = 0.0;
};

}  // namespace usv::sim
