#pragma once
// The simulator extensions of thesis chapter 3, each a small value type with its own switch,
// parameters and explicit state (copyable, resettable, no clock: time enters as step sizes).
//
// Units: demands in percent (-100..100), forces in N (surge, sway) and N m (yaw), velocities
// in m/s and rad/s, times in s. Vectors are [surge, sway, yaw] unless stated otherwise.
//
//   actuator_delay      section 3.1.2: a 3 x (N+1) demand queue, N = delay / io period.
//   actuator_transient  section 3.2.2, algorithm 1 and eq. 3.2/3.3; the inputs that move are
//                       decided by the demand ranges of sections 2.1.2 and 3.2.1 (jets.hpp).
//   measurement_noise   section 3.3.2, eq. 3.4 with table 3.1, on the velocities only.
//   waves               section 3.4.2, eq. 3.5-3.7 with table 3.2, bilinear (Tustin) transform.
//   world_force         section 3.4.2, eq. 3.8, plus gusts (beyond the thesis).
//   current             beyond the thesis' eq. 3.8: a true current as a velocity (Fossen's
//                       irrotational current: C and D act on the velocity relative to water).
//   stinger_asymmetry   section 2.3.1: a skewed Stinger turns the USV when it reverses.
//   inertia_mismatch    the true m and I_z of eq. 2.1 differ from the model's.
#include <cstdint>
#include <vector>

#include "config/schema.hpp"
#include "core/angles.hpp"
#include "core/random.hpp"
#include "model/vessel_model.hpp"

namespace usv::sim {

using model::Vector3;

/// Random stream ids: one stream per stochastic part (core::RandomStream), so switching one
/// effect on or off does not change what another draws.
enum class RandomStreamId : std::uint64_t {
  kMeasurementNoise = 1,
  kWaves = 2,
  kGusts = 3,
  kAuvFix = 4,
};
inline core::RandomStream make_stream(std::uint64_t seed, RandomStreamId id) {
  return core::RandomStream(seed, static_cast<std::uint64_t>(id));
}

// ---------------------------------------------------------------------------------------------
// actuator_delay (section 3.1.2)
struct ActuatorDelayParams {
  bool enabled = false;
  double delay_s = 0.4;  // the thesis' "middle ground" of the measured 0.3-0.5 s
};
void declare(config::Schema& schema, ActuatorDelayParams& params);

/// The demand queue of section 3.1.2. The queue holds N+1 entries (N = round(delay / io
/// period)); each tick the new demand is appended and the front is popped as the demand in
/// effect, so a demand appears at the actuator exactly N+1 ticks after it was sent. Stored as
/// a ring of N+1 entries (the slot popped is the one the new demand fills): no allocation
/// per tick.
class ActuatorDelay {
 public:
  ActuatorDelay() = default;
  ActuatorDelay(const ActuatorDelayParams& params, double io_period_s);
  /// Fills the queue with `demand_pct` (the demand in effect before the run starts).
  void reset(const Vector3& demand_pct);
  /// One io tick: push the sent demand, pop the one in effect.
  Vector3 push(const Vector3& sent_pct);
  int delay_ticks() const { return delay_ticks_; }

 private:
  int delay_ticks_ = 0;         // N
  std::vector<Vector3> queue_;  // ring of N+1 entries, the front at front_
  std::size_t front_ = 0;
};

// ---------------------------------------------------------------------------------------------
// actuator_transient (section 3.2.2, algorithm 1)
struct ActuatorTransientParams {
  bool enabled = false;
  double rpm_time_constant_s = 0.15;           // T_rpm, RPM setpoint changes of at most 300 rpm
  double bucket_nozzle_time_constant_s = 0.6;  // T_k, "between 0.5 and 0.7 s"
  double max_rpm_change_pct_per_100ms = 14.3;  // eq. 3.3: 175 rpm per 0.1 s as demand units
};
void declare(config::Schema& schema, ActuatorTransientParams& params);

/// Algorithm 1: each demand component follows a first-order response toward the desired
/// (delayed) demand, with T_rpm when only the RPM moves and T_k (bucket/nozzle) otherwise.
/// The RPM rate limit of eq. 3.3 applies whenever the RPM moves: the thesis derives it from a
/// 0 to 100 surge step, in which the bucket moves too, so the slower bucket response is also
/// capped by what the RPM can do.
class ActuatorTransient {
 public:
  ActuatorTransient() = default;
  ActuatorTransient(const ActuatorTransientParams& params, double io_period_s);
  void reset(const Vector3& active_pct) { active_ = active_pct; }
  /// One io tick toward `desired_pct`; returns the new active demands.
  Vector3 step(const Vector3& desired_pct);
  const Vector3& active() const { return active_; }

 private:
  double rpm_gain_ = 1.0;            // 1 - exp(-dt / T_rpm)
  double bucket_nozzle_gain_ = 1.0;  // 1 - exp(-dt / T_k)
  double max_change_pct_ = 100.0;    // per io tick
  Vector3 active_ = Vector3::Zero();
};

// ---------------------------------------------------------------------------------------------
// measurement_noise (section 3.3.2, eq. 3.4, table 3.1)
struct MeasurementNoiseParams {
  bool enabled = false;
  std::vector<double> white_std{0.01, 0.01, 0.002};  // sigma_w: m/s, m/s, rad/s
  std::vector<double> bias_std{0.0, 0.0, 0.0};       // sigma_b: bias random-walk intensity
};
void declare(config::Schema& schema, MeasurementNoiseParams& params);

/// Eq. 3.4 per velocity: b_i = b_{i-1} + T_s sigma_b w_k, n_i = b_i + sigma_w w'_k. The bias
/// and white terms draw independent samples (the thesis writes w_k for both; with its
/// sigma_b = 0 the two readings coincide).
class MeasurementNoise {
 public:
  MeasurementNoise() = default;
  MeasurementNoise(const MeasurementNoiseParams& params, std::uint64_t seed);
  void reset();
  /// The noise of one measurement taken `step_s` after the previous one.
  Vector3 sample(double step_s);

 private:
  MeasurementNoiseParams params_;
  core::RandomStream random_;
  std::uint64_t seed_ = 0;
  Vector3 bias_ = Vector3::Zero();
};

// ---------------------------------------------------------------------------------------------
// waves (section 3.4.2, eq. 3.5-3.7, table 3.2)
struct WaveParams {
  bool enabled = false;
  std::vector<double> gain{1000.0, 1000.0, 1000.0};      // K_w: N, N, N m (per unit white noise)
  std::vector<double> damping{0.1, 0.1, 0.1};            // lambda [-]
  std::vector<double> natural_frequency{1.4, 1.4, 1.4};  // omega_n [rad/s]
  // Intensity (two-sided PSD) of w_1. The thesis' Gaussian white noise is read as unit-variance
  // samples at its 0.1 s system step, i.e. intensity 0.1 s (the simulator draws exactly those
  // at the default 0.1 s io period); it is kept as an intensity so that the force statistics
  // do not change with the period. Force std then is
  // K_w sqrt(q / (4 lambda omega_n)) = 422 N (N m in yaw).
  double white_noise_intensity = 0.1;  // s (unit^2 s)
  // The thesis gives no intensity for the drift term's white noise w_2 (eq. 3.6). Chosen so
  // that the drift stays a slowly varying bias well below the thesis' 100 N wind-and-current
  // force: after ten minutes its std is sqrt(q 600 s) = 17 N in surge and sway and 3.5 N m in
  // yaw (the yaw damping is weak: 1 N m alone turns the raised USV at ~0.001 rad/s), and it is
  // held within drift_limit.
  std::vector<double> drift_intensity{0.5, 0.5, 0.02};  // N^2/s, N^2/s, N^2 m^2/s
  std::vector<double> drift_limit{100.0, 100.0, 20.0};  // N, N, N m
};
void declare(config::Schema& schema, WaveParams& params);

/// Eq. 3.5-3.7 in each DOF, uncorrelated: y = h(s) w_1 with h(s) = K_w s / (s^2 + 2 lambda
/// omega_n s + omega_n^2), plus the drift d = w_2 / s, both discretised by the bilinear
/// transform at the step given (the simulator's io period: the force is held over it). w_1 is
/// continuous white noise of intensity q (discrete samples of variance q / T_s), so the force
/// statistics do not depend on the step size. The
/// sum is a force in NED (x, y) and yaw; eq. 3.7 rotates it into BODY with R_n^b = R(psi)^T.
class WaveForce {
 public:
  WaveForce() = default;
  WaveForce(const WaveParams& params, double step_s, std::uint64_t seed);
  void reset();
  /// Advances one step; returns the NED-frame force [X_n N, Y_n N, N N m].
  Vector3 step();
  /// Eq. 3.7: the current force rotated into BODY at heading psi.
  Vector3 body_force(double psi_rad) const;
  /// The same from the heading's sine and cosine (the simulator has them for the step).
  Vector3 body_force(const core::SinCos& heading) const;
  const Vector3& ned_force() const { return force_ned_; }

 private:
  struct Biquad {  // Tustin form of h(s): y_k = b0 (x_k - x_{k-2}) - a1 y_{k-1} - a2 y_{k-2}
    double b0 = 0.0, a1 = 0.0, a2 = 0.0;
    double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
  };
  WaveParams params_;
  double step_s_ = 0.1;
  std::uint64_t seed_ = 0;
  core::RandomStream random_;
  Biquad filter_[3];
  double white_scale_ = 0.0;                 // sqrt(q / T): w_1 sample scale
  double drift_scale_[3] = {0.0, 0.0, 0.0};  // sqrt(q_2 / T) per DOF: w_2 sample scale
  double drift_[3] = {0.0, 0.0, 0.0};
  double drift_input_[3] = {0.0, 0.0, 0.0};  // previous w_2 sample (Tustin integrator)
  Vector3 force_ned_ = Vector3::Zero();
};

// ---------------------------------------------------------------------------------------------
// world_force (section 3.4.2, eq. 3.8) with gusts
struct WorldForceParams {
  bool enabled = false;
  double force_N = 100.0;       // F: the thesis' magnitude (0.41 m/s surge, 0.06 m/s sway, raised)
  double direction_deg = 45.0;  // alpha: the NED direction the force pushes toward, cw from N
  bool gusts = false;           // beyond the thesis: a filtered random variation
  double gust_std_N = 30.0;     // stationary std of the magnitude variation
  double gust_direction_std_deg = 10.0;  // stationary std of the direction variation
  double gust_time_constant_s = 20.0;    // first-order (Gauss-Markov) correlation time
};
void declare(config::Schema& schema, WorldForceParams& params);

/// Eq. 3.8: tau = [F cos(alpha - psi), F sin(alpha - psi), 0] in BODY. With gusts, F and alpha
/// carry first-order Gauss-Markov variations updated each step (the simulator's io period;
/// exact discretisation, so the statistics do not depend on the step).
class WorldForce {
 public:
  WorldForce() = default;
  WorldForce(const WorldForceParams& params, double step_s, std::uint64_t seed);
  void reset();
  void step();
  Vector3 body_force(double psi_rad) const;
  /// The same from the heading's sine and cosine (the simulator has them for the step).
  Vector3 body_force(const core::SinCos& heading) const;
  double magnitude_N() const;
  double direction_rad() const;
  /// The force in NED, F [cos alpha, sin alpha, 0]: body_force() is it rotated into BODY.
  Vector3 ned_force() const;

 private:
  void update_direction();

  WorldForceParams params_;
  double step_s_ = 0.1;
  std::uint64_t seed_ = 0;
  core::RandomStream random_;
  double gust_N_ = 0.0;
  double gust_direction_rad_ = 0.0;
  core::SinCos direction_{0.0, 1.0};  // of direction_rad(), updated when it changes
};

// ---------------------------------------------------------------------------------------------
// current (beyond the thesis)
struct CurrentParams {
  bool enabled = false;
  double speed_ms = 0.2;           // water speed over ground
  double direction_deg = 45.0;     // NED direction the water flows toward, cw from north
  bool measured_relative = false;  // navigation velocities through the water, not over ground
};
void declare(config::Schema& schema, CurrentParams& params);
/// The current's velocity in NED [north m/s, east m/s]; zero when disabled.
Vector3 current_velocity_ned(const CurrentParams& params);

// ---------------------------------------------------------------------------------------------
// actuator_lag (a candidate of the sim-vs-measured workflow): a first-order response of the
// jets to the active demand, tau_jet_dot = (tau_active - tau_jet) / T, integrated exactly at
// the internal step. Comes after the delay queue and algorithm 1.
struct ActuatorLagParams {
  bool enabled = false;
  double time_constant_s = 0.5;
};
void declare(config::Schema& schema, ActuatorLagParams& params);

// ---------------------------------------------------------------------------------------------
// velocity_bias (a candidate of the sim-vs-measured workflow): a constant bias of the
// measured BODY velocities (the bias of eq. 3.4 held constant, as a miscalibrated sensor).
struct VelocityBiasParams {
  bool enabled = false;
  double u_ms = 0.0;
  double v_ms = 0.0;
  double r_rads = 0.0;
};
void declare(config::Schema& schema, VelocityBiasParams& params);

// ---------------------------------------------------------------------------------------------
// stinger_asymmetry (section 2.3.1, fig. 2.8/2.9): a Stinger not mounted on the centre line
// and parallel to x gives a yaw moment that grows with the negative surge demand (the yaw
// rate in a reversing zig-zag is almost entirely positive). Modelled as the k7_neg term of
// eq. 2.2 being off by c: N_extra = c max(0, -x_d), x_d the surge demand the jets produce.
// It acts in proportion to how far the Stinger is submerged (fig. 2.8/2.9 are submerged
// runs), or in both states when `when_raised` is set (a skewed jet allocation).
struct StingerAsymmetryParams {
  bool enabled = false;
  double yaw_moment_per_neg_surge = 1.0;  // c [N m per % of negative surge demand]
  bool when_raised = false;
};
void declare(config::Schema& schema, StingerAsymmetryParams& params);
/// The extra generalised force [0, 0, N_extra] in BODY for the jets' demand [%] and the
/// Stinger fraction (0 raised, 1 submerged); zero when disabled.
Vector3 stinger_asymmetry_force(const StingerAsymmetryParams& params, const Vector3& jet_demand_pct,
                                double stinger_fraction);

// ---------------------------------------------------------------------------------------------
// inertia_mismatch: the true mass m and moment of inertia I_z of eq. 2.1 (M and C(nu)) are
// the model's times these scales, in both Stinger models (tables 2.2 and 2.3). Section 4.1.1
// (eq. 4.1/4.2): I_z was estimated from the angular acceleration near zero yaw rate and "is
// especially uncertain".
struct InertiaMismatchParams {
  bool enabled = false;
  double iz_scale = 1.0;
  double m_scale = 1.0;
};
void declare(config::Schema& schema, InertiaMismatchParams& params);
/// The vessel with m and I_z of both models scaled (unchanged when disabled).
model::VesselParams with_inertia_mismatch(const model::VesselParams& vessel,
                                          const InertiaMismatchParams& params);

}  // namespace usv::sim
