#include "sim/effects.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "sim/jets.hpp"

namespace usv::sim {

namespace {
const config::Range kNonNegative{0.0, 1e9};
}  // namespace

// ----- actuator_delay -------------------------------------------------------------------------
void declare(config::Schema& s, ActuatorDelayParams& p) {
  s.flag("enabled", p.enabled, false, "switch the demand delay queue on (thesis 3.1.2)");
  s.number("delay_s", p.delay_s, 0.4, {0.0, 10.0}, "s",
           "delay N = delay_s / io period; a demand reaches the jets N+1 ticks after it is sent");
}

ActuatorDelay::ActuatorDelay(const ActuatorDelayParams& params, double io_period_s)
    : delay_ticks_(params.enabled ? static_cast<int>(std::lround(params.delay_s / io_period_s))
                                  : 0) {
  reset(Vector3::Zero());
}

void ActuatorDelay::reset(const Vector3& demand_pct) {
  queue_.assign(static_cast<std::size_t>(delay_ticks_) + 1, demand_pct);
  front_ = 0;
}

Vector3 ActuatorDelay::push(const Vector3& sent_pct) {
  // Section 3.1.2: append the new demand to the 3 x (N+1) queue, pop the first as in effect.
  // In the ring the appended demand takes the popped one's slot, which becomes the back.
  const Vector3 in_effect = queue_[front_];
  queue_[front_] = sent_pct;
  front_ = (front_ + 1) % queue_.size();
  return in_effect;
}

// ----- actuator_transient ---------------------------------------------------------------------
void declare(config::Schema& s, ActuatorTransientParams& p) {
  s.flag("enabled", p.enabled, false, "switch the jet transient response on (algorithm 1)");
  s.number("rpm_time_constant_s", p.rpm_time_constant_s, 0.15, {1e-3, 10.0}, "s",
           "T_rpm: first-order time constant when only the RPM moves (3.2.2)");
  s.number("bucket_nozzle_time_constant_s", p.bucket_nozzle_time_constant_s, 0.6, {1e-3, 10.0}, "s",
           "T_k: time constant when the bucket or nozzle moves (3.2.2: 0.5-0.7 s)");
  s.number("max_rpm_change_pct_per_100ms", p.max_rpm_change_pct_per_100ms, 14.3, {0.1, 200.0},
           "%/0.1s", "largest active demand change per 0.1 s while the RPM moves (eq. 3.3)");
}

ActuatorTransient::ActuatorTransient(const ActuatorTransientParams& p, double io_period_s)
    : rpm_gain_(1.0 - std::exp(-io_period_s / p.rpm_time_constant_s)),
      bucket_nozzle_gain_(1.0 - std::exp(-io_period_s / p.bucket_nozzle_time_constant_s)),
      max_change_pct_(p.max_rpm_change_pct_per_100ms * io_period_s / 0.1) {}

Vector3 ActuatorTransient::step(const Vector3& desired_pct) {
  // Algorithm 1, each demand uncoupled; the step is taken from the previous active demand.
  for (int axis = 0; axis < 3; ++axis) {
    const double step = desired_pct[axis] - active_[axis];
    const MovingInputs moving = moving_inputs(axis, active_[axis], desired_pct[axis]);
    double change = 0.0;
    if (moving.only_rpm()) {
      change = step * rpm_gain_;
    } else {
      change = step * bucket_nozzle_gain_;  // the slowest moving input (3.2.2)
    }
    if (moving.rpm) change = std::clamp(change, -max_change_pct_, max_change_pct_);
    active_[axis] += change;
  }
  return active_;
}

// ----- measurement_noise ----------------------------------------------------------------------
void declare(config::Schema& s, MeasurementNoiseParams& p) {
  s.flag("enabled", p.enabled, false, "switch velocity measurement noise on (eq. 3.4)");
  s.numbers("white_std", p.white_std, {0.01, 0.01, 0.002}, 3, kNonNegative, "m/s, m/s, rad/s",
            "sigma_w of u, v, r (table 3.1)");
  s.numbers("bias_std", p.bias_std, {0.0, 0.0, 0.0}, 3, kNonNegative, "m/s^2, m/s^2, rad/s^2",
            "sigma_b of u, v, r: bias random-walk rate (table 3.1: zero)");
}

MeasurementNoise::MeasurementNoise(const MeasurementNoiseParams& params, std::uint64_t seed)
    : params_(params), seed_(seed) {
  reset();
}

void MeasurementNoise::reset() {
  random_ = make_stream(seed_, RandomStreamId::kMeasurementNoise);
  bias_ = Vector3::Zero();
}

Vector3 MeasurementNoise::sample(double step_s) {
  Vector3 noise;
  for (int i = 0; i < 3; ++i) {
    const double bias_std = params_.bias_std[static_cast<std::size_t>(i)];
    // Table 3.1's bias is zero: no draw for a walk that does not move.
    if (bias_std > 0.0) bias_[i] += step_s * bias_std * random_.normal();
    noise[i] = bias_[i] + params_.white_std[static_cast<std::size_t>(i)] * random_.normal();
  }
  return noise;
}

// ----- waves ----------------------------------------------------------------------------------
void declare(config::Schema& s, WaveParams& p) {
  s.flag("enabled", p.enabled, false, "switch the wave forces on (eq. 3.5-3.7)");
  s.numbers("gain", p.gain, {1000.0, 1000.0, 1000.0}, 3, kNonNegative, "N, N, N m",
            "K_w per DOF (table 3.2)");
  s.numbers("damping", p.damping, {0.1, 0.1, 0.1}, 3, {1e-3, 10.0}, "-",
            "lambda per DOF (table 3.2)");
  s.numbers("natural_frequency", p.natural_frequency, {1.4, 1.4, 1.4}, 3, {1e-3, 100.0}, "rad/s",
            "omega_n per DOF (table 3.2)");
  s.number("white_noise_intensity", p.white_noise_intensity, 0.1, {0.0, 100.0}, "s",
           "intensity of w_1 (eq. 3.5): unit-variance samples at a 0.1 s step give 0.1");
  s.numbers("drift_intensity", p.drift_intensity, {0.5, 0.5, 0.02}, 3, kNonNegative,
            "N^2/s, N^2/s, N^2 m^2/s",
            "intensity of w_2 driving the drift d = w_2/s (eq. 3.6; not given by the thesis)");
  s.numbers("drift_limit", p.drift_limit, {100.0, 100.0, 20.0}, 3, kNonNegative, "N, N, N m",
            "the drift force is held within +- this bound");
}

WaveForce::WaveForce(const WaveParams& params, double step_s, std::uint64_t seed)
    : params_(params), step_s_(step_s), seed_(seed) {
  // Bilinear transform s = c (z - 1) / (z + 1), c = 2 / T, of h(s) = K s / (s^2 + 2 l w s + w^2):
  //   H(z) = K c (1 - z^-2) / (a0 + a1' z^-1 + a2' z^-2),
  //   a0 = c^2 + 2 l w c + w^2, a1' = 2 (w^2 - c^2), a2' = c^2 - 2 l w c + w^2.
  // Continuous white noise of intensity q sampled at T: discrete variance q / T.
  const double unit_scale = 1.0 / std::sqrt(step_s);
  white_scale_ = std::sqrt(params.white_noise_intensity) * unit_scale;
  for (int i = 0; i < 3; ++i) {
    drift_scale_[i] = std::sqrt(params.drift_intensity[static_cast<std::size_t>(i)]) * unit_scale;
  }
  const double c = 2.0 / step_s;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double w = params.natural_frequency[k];
    const double l = params.damping[k];
    const double a0 = c * c + 2.0 * l * w * c + w * w;
    filter_[i].b0 = params.gain[k] * c / a0;
    filter_[i].a1 = 2.0 * (w * w - c * c) / a0;
    filter_[i].a2 = (c * c - 2.0 * l * w * c + w * w) / a0;
  }
  reset();
}

void WaveForce::reset() {
  random_ = make_stream(seed_, RandomStreamId::kWaves);
  for (int i = 0; i < 3; ++i) {
    filter_[i].x1 = filter_[i].x2 = filter_[i].y1 = filter_[i].y2 = 0.0;
    drift_[i] = 0.0;
    drift_input_[i] = 0.0;
  }
  force_ned_ = Vector3::Zero();
}

Vector3 WaveForce::step() {
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    Biquad& f = filter_[i];
    const double w1 = white_scale_ * random_.normal();
    const double y = f.b0 * (w1 - f.x2) - f.a1 * f.y1 - f.a2 * f.y2;
    f.x2 = f.x1;
    f.x1 = w1;
    f.y2 = f.y1;
    f.y1 = y;
    // Drift d = w_2 / s, Tustin: d_k = d_{k-1} + T/2 (w_k + w_{k-1}); w_2 of intensity q.
    const double w2 = drift_scale_[i] * random_.normal();
    drift_[i] += 0.5 * step_s_ * (w2 + drift_input_[i]);
    drift_input_[i] = w2;
    drift_[i] = std::clamp(drift_[i], -params_.drift_limit[k], params_.drift_limit[k]);
    force_ned_[i] = y + drift_[i];
  }
  return force_ned_;
}

Vector3 WaveForce::body_force(double psi_rad) const { return body_force(core::sincos(psi_rad)); }

Vector3 WaveForce::body_force(const core::SinCos& heading) const {
  // Eq. 3.7: tau_wave^b = R_n^b [..], R_n^b = R(psi)^T (yaw passes unchanged), written out.
  const double c = heading.cos, s = heading.sin;
  return Vector3(c * force_ned_.x() + s * force_ned_.y(), -s * force_ned_.x() + c * force_ned_.y(),
                 force_ned_.z());
}

// ----- world_force ----------------------------------------------------------------------------
void declare(config::Schema& s, WorldForceParams& p) {
  s.flag("enabled", p.enabled, false, "switch the wind-and-current force on (eq. 3.8)");
  s.number("force_N", p.force_N, 100.0, {0.0, 1e5}, "N", "F: magnitude of the force (3.4.2)");
  s.number("direction_deg", p.direction_deg, 45.0, {-360.0, 360.0}, "deg",
           "alpha: NED direction the force pushes toward, clockwise from north");
  s.flag("gusts", p.gusts, false, "add a filtered random variation of magnitude and direction");
  s.number("gust_std_N", p.gust_std_N, 30.0, {0.0, 1e5}, "N",
           "stationary standard deviation of the magnitude variation");
  s.number("gust_direction_std_deg", p.gust_direction_std_deg, 10.0, {0.0, 180.0}, "deg",
           "stationary standard deviation of the direction variation");
  s.number("gust_time_constant_s", p.gust_time_constant_s, 20.0, {0.01, 1e4}, "s",
           "correlation time of the first-order gust filter");
}

WorldForce::WorldForce(const WorldForceParams& params, double step_s, std::uint64_t seed)
    : params_(params), step_s_(step_s), seed_(seed) {
  reset();
}

void WorldForce::reset() {
  random_ = make_stream(seed_, RandomStreamId::kGusts);
  gust_N_ = 0.0;
  gust_direction_rad_ = 0.0;
  update_direction();
}

void WorldForce::update_direction() { direction_ = core::sincos(direction_rad()); }

void WorldForce::step() {
  if (!params_.gusts) return;
  // Exact discretisation of a first-order Gauss-Markov process with stationary std sigma:
  //   g_k = a g_{k-1} + sigma sqrt(1 - a^2) w_k,  a = exp(-T / T_gust).
  const double a = std::exp(-step_s_ / params_.gust_time_constant_s);
  const double b = std::sqrt(1.0 - a * a);
  gust_N_ = a * gust_N_ + params_.gust_std_N * b * random_.normal();
  gust_direction_rad_ = a * gust_direction_rad_ +
                        core::deg2rad(params_.gust_direction_std_deg) * b * random_.normal();
  update_direction();
}

double WorldForce::magnitude_N() const { return std::max(0.0, params_.force_N + gust_N_); }
double WorldForce::direction_rad() const {
  return core::deg2rad(params_.direction_deg) + gust_direction_rad_;
}

Vector3 WorldForce::ned_force() const {
  const double f = magnitude_N();
  return Vector3(f * direction_.cos, f * direction_.sin, 0.0);
}

Vector3 WorldForce::body_force(double psi_rad) const { return body_force(core::sincos(psi_rad)); }

Vector3 WorldForce::body_force(const core::SinCos& heading) const {
  // Eq. 3.8: [F cos(alpha - psi), F sin(alpha - psi), 0], by the angle-difference rule from
  // the trig of alpha (kept while alpha is unchanged) and of psi (the simulator's, per step).
  const double f = magnitude_N();
  const double cos_relative = direction_.cos * heading.cos + direction_.sin * heading.sin;
  const double sin_relative = direction_.sin * heading.cos - direction_.cos * heading.sin;
  return Vector3(f * cos_relative, f * sin_relative, 0.0);
}

// ----- current --------------------------------------------------------------------------------
void declare(config::Schema& s, CurrentParams& p) {
  s.flag("enabled", p.enabled, false,
         "switch a true current on (damping and Coriolis on the velocity relative to water)");
  s.number("speed_ms", p.speed_ms, 0.2, {0.0, 5.0}, "m/s", "current speed over ground");
  s.number("direction_deg", p.direction_deg, 45.0, {-360.0, 360.0}, "deg",
           "NED direction the water flows toward, clockwise from north");
  s.flag("measured_relative", p.measured_relative, false,
         "navigation reports velocities through the water (a log speed), not over ground");
}

void declare(config::Schema& s, ActuatorLagParams& p) {
  s.flag("enabled", p.enabled, false, "switch the first-order jet lag on");
  s.number("time_constant_s", p.time_constant_s, 0.5, {0.001, 10.0}, "s",
           "time constant of the jets' first-order response to the active demand");
}

void declare(config::Schema& s, VelocityBiasParams& p) {
  s.flag("enabled", p.enabled, false, "switch the constant velocity measurement bias on");
  s.number("u", p.u_ms, 0.0, {-1.0, 1.0}, "m/s", "bias of the measured surge speed");
  s.number("v", p.v_ms, 0.0, {-1.0, 1.0}, "m/s", "bias of the measured sway speed");
  s.number("r", p.r_rads, 0.0, {-0.5, 0.5}, "rad/s", "bias of the measured yaw rate");
}

void declare(config::Schema& s, StingerAsymmetryParams& p) {
  s.flag("enabled", p.enabled, false, "switch the Stinger-induced yaw asymmetry on (2.3.1)");
  s.number("yaw_moment_per_neg_surge", p.yaw_moment_per_neg_surge, 1.0, {-500.0, 500.0}, "N m/%",
           "extra yaw moment per percent of negative surge demand (k7_neg off by it)");
  s.flag("when_raised", p.when_raised, false,
         "act with the Stinger raised too (default: in proportion to how far it is submerged)");
}

Vector3 stinger_asymmetry_force(const StingerAsymmetryParams& p, const Vector3& jet_demand_pct,
                                double stinger_fraction) {
  if (!p.enabled) return Vector3::Zero();
  // Section 2.3.1: the asymmetry grows with the (negative) surge demand; eq. 2.2's k7_neg
  // term is linear in x_d, so an error c of k7_neg is N_extra = c max(0, -x_d).
  const double share = p.when_raised ? 1.0 : std::clamp(stinger_fraction, 0.0, 1.0);
  return Vector3(0.0, 0.0, share * p.yaw_moment_per_neg_surge * std::max(0.0, -jet_demand_pct.x()));
}

void declare(config::Schema& s, InertiaMismatchParams& p) {
  s.flag("enabled", p.enabled, false, "switch the true-inertia scales on");
  s.number("iz_scale", p.iz_scale, 1.0, {0.2, 5.0}, "-", "true I_z over the model's (both models)");
  s.number("m_scale", p.m_scale, 1.0, {0.2, 5.0}, "-", "true m over the model's (both models)");
}

model::VesselParams with_inertia_mismatch(const model::VesselParams& vessel,
                                          const InertiaMismatchParams& p) {
  model::VesselParams out = vessel;
  if (!p.enabled) return out;
  // Eq. 2.1: m enters M (and m x_g) and C(nu); I_z enters M.
  for (model::HydroParams* hydro : {&out.raised, &out.submerged}) {
    hydro->m *= p.m_scale;
    hydro->I_z *= p.iz_scale;
  }
  return out;
}

Vector3 current_velocity_ned(const CurrentParams& p) {
  if (!p.enabled) return Vector3::Zero();
  const double a = core::deg2rad(p.direction_deg);
  return Vector3(p.speed_ms * std::cos(a), p.speed_ms * std::sin(a), 0.0);
}

}  // namespace usv::sim
