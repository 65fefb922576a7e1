#include "sim/simulator.hpp"

#include <cmath>
#include <sstream>

#include "core/angles.hpp"

namespace usv::sim {

using model::Vector3;

const char* to_string(StingerState state) {
  switch (state) {
    case StingerState::kRaised:
      return "raised";
    case StingerState::kLowering:
      return "lowering";
    case StingerState::kSubmerged:
      return "submerged";
    case StingerState::kRaising:
      return "raising";
  }
  return "unknown";
}

void declare(config::Schema& s, SimParams& p) {
  s.group("integration", "time steps and integrator", [&](config::Schema& g) {
    g.number("io_period_s", p.io_period_s, 0.1, {0.001, 10.0}, "s",
             "input/output period: one step() (10 Hz, thesis 2.4)");
    g.number("internal_step_s", p.internal_step_s, 0.1, {1e-5, 10.0}, "s",
             "physics step; io_period_s must be a whole multiple of it. The demands and the "
             "disturbances are held over each io period, so one RK4 step per period matches "
             "finer steps to ~1e-9 m/s; a finer step resolves actuator_lag");
    g.text("integrator", p.integrator, "rk4", {"rk4", "euler"},
           "fixed-step integrator: rk4 (default) or euler (as the independent reference)");
  });
  s.group("actuator_delay", p.actuator_delay, "demand delay queue (thesis 3.1.2)");
  s.group("actuator_transient", p.actuator_transient, "jet transient response (algorithm 1)");
  s.group("actuator_lag", p.actuator_lag, "first-order jet response (sim-gap candidate)");
  s.group("measurement_noise", p.measurement_noise, "velocity noise (eq. 3.4, table 3.1)");
  s.group("velocity_bias", p.velocity_bias, "constant velocity measurement bias (sim-gap)");
  s.group("waves", p.waves, "wave forces (eq. 3.5-3.7, table 3.2)");
  s.group("world_force", p.world_force, "wind and current as one force (eq. 3.8), gusts");
  s.group("current", p.current, "true current as a velocity (beyond the thesis)");
  s.group("stinger_asymmetry", p.stinger_asymmetry, "Stinger-induced yaw asymmetry (2.3.1)");
  s.group("inertia_mismatch", p.inertia_mismatch, "true m and I_z over the model's");
  s.group("jets", p.jets, "the jets' view of the demands (2.1.2, 3.2.1)");
  s.group("auv", p.auv, "AUV dynamics (beyond the thesis, 6.3)");
  s.group("auv_fix", p.auv_fix, "AUV pose fixes: rate, jitter, dropout, noise");
  s.group("contact", p.contact, "Stinger tip to AUV nose contact classification (2.3)");
}

SimParams load_sim_params(const std::string& path) {
  SimParams params = config::load_params<SimParams>(path);
  try {
    validate(params);
  } catch (const config::ConfigError& error) {
    throw config::ConfigError(path + ": " + error.what());
  }
  return params;
}

namespace {
[[noreturn]] void invalid(const std::string& key, double value, const std::string& reason) {
  std::ostringstream out;
  out << "key '" << key << "' = " << value << ": " << reason;
  throw config::ConfigError(out.str());
}

int whole_substeps(const SimParams& p) {
  const double ratio = p.io_period_s / p.internal_step_s;
  const long rounded = std::lround(ratio);
  if (rounded < 1 || std::abs(ratio - static_cast<double>(rounded)) > 1e-6) {
    invalid("integration.internal_step_s", p.internal_step_s,
            "integration.io_period_s = " + std::to_string(p.io_period_s) +
                " must be a whole multiple of it");
  }
  return static_cast<int>(rounded);
}

// The state derivative of eq. 2.1 with kinematics; current enters the kinematics only, the
// dynamics act on the velocity relative to the water. The kinematics need only the heading's
// sine and cosine: eta_dot = R(psi) nu_r + [V_current; 0], written out.
struct Derivative {
  Vector3 eta_dot;
  Vector3 nu_dot;
};
// The disturbances are fixed in NED over the io period (eq. 3.7, 3.8: R_n^b turns them into
// BODY), so each RK4 stage rotates them by its own heading; the thrust is fixed in BODY.
Derivative derivative(const model::HydroModel& model, const core::SinCos& heading,
                      const Vector3& nu_r, const Vector3& body_force,
                      const Vector3& disturbance_ned, const Vector3& current_ned) {
  const Vector3 eta_dot(heading.cos * nu_r.x() - heading.sin * nu_r.y(),
                        heading.sin * nu_r.x() + heading.cos * nu_r.y(), nu_r.z());
  const Vector3 disturbance_body(
      heading.cos * disturbance_ned.x() + heading.sin * disturbance_ned.y(),
      -heading.sin * disturbance_ned.x() + heading.cos * disturbance_ned.y(), disturbance_ned.z());
  return {eta_dot + current_ned, model.acceleration(nu_r, body_force + disturbance_body)};
}

}  // namespace

void validate(const SimParams& p) {
  whole_substeps(p);
  if (p.contact.min_closing_speed_ms > p.contact.max_closing_speed_ms) {
    invalid("contact.min_closing_speed_ms", p.contact.min_closing_speed_ms,
            "exceeds contact.max_closing_speed_ms");
  }
  if (p.jets.idle_rpm >= p.jets.max_rpm) {
    invalid("jets.idle_rpm", p.jets.idle_rpm, "must be below jets.max_rpm");
  }
  if (p.contact.latch_sideways_tolerance_m > p.contact.hull_half_width_m) {
    invalid("contact.latch_sideways_tolerance_m", p.contact.latch_sideways_tolerance_m,
            "exceeds contact.hull_half_width_m");
  }
}

namespace {
Vector3 body_to_ned(const core::SinCos& heading, double x_m, double y_m) {
  return Vector3(x_m * heading.cos - y_m * heading.sin, x_m * heading.sin + y_m * heading.cos, 0.0);
}
Vector3 body_to_ned(double psi_rad, double x_m, double y_m) {
  return body_to_ned(core::sincos(psi_rad), x_m, y_m);
}
}  // namespace

Simulator::Simulator(const model::VesselParams& vessel, const SimParams& params, std::uint64_t seed)
    : vessel_(with_inertia_mismatch(vessel, params.inertia_mismatch)),
      params_(params),
      seed_(seed),
      integrator_(params.integrator == "euler" ? Integrator::kEuler : Integrator::kRk4),
      substeps_((validate(params), whole_substeps(params))),
      internal_dt_s_(params.io_period_s / substeps_),
      delay_(params.actuator_delay, params.io_period_s),
      transient_(params.actuator_transient, params.io_period_s),
      noise_(params.measurement_noise, seed),
      waves_(params.waves, params.io_period_s, seed),
      world_force_(params.world_force, params.io_period_s, seed),
      current_ned_(current_velocity_ned(params.current)),
      model_(vessel_.raised()) {
  reset(Vector3::Zero(), Vector3::Zero(), core::Pose2D{});
}

void Simulator::reset(const Vector3& usv_eta, const Vector3& usv_nu, const core::Pose2D& auv_nose) {
  now_ns_ = 0;
  eta_ = usv_eta;
  eta_.z() = core::ssa(eta_.z());
  const Vector3& current_ned = current_ned_;
  nu_r_ = usv_nu - model::rotation(eta_.z()).transpose() * current_ned;
  stinger_state_ = StingerState::kRaised;
  stinger_fraction_ = 0.0;
  model_fraction_ = -1.0;
  refresh_model();
  active_demand_ = Vector3::Zero();
  jet_demand_ = Vector3::Zero();
  delay_.reset(Vector3::Zero());
  transient_.reset(Vector3::Zero());
  noise_.reset();
  waves_.reset();
  world_force_.reset();
  fix_random_ = make_stream(seed_, RandomStreamId::kAuvFix);
  disturbance_body_ = Vector3::Zero();
  disturbance_ned_ = Vector3::Zero();
  auv_nose_ = auv_nose;
  auv_velocity_ned_ = Vector3::Zero();
  if (params_.auv.drift_with_current) auv_velocity_ned_ = current_ned;
  latched_ = false;
  latch_offset_ = core::Pose2D{};
  contact_armed_ = true;
  contacts_.clear();
  auv_fix_.reset();
  next_fix_s_ = 0.0;
  take_measurements();
}

Vector3 Simulator::usv_nu() const {
  if (!params_.current.enabled) return nu_r_;
  return nu_r_ + model::rotation(eta_.z()).transpose() * current_ned_;
}

Vector3 Simulator::stinger_tip_ned() const { return stinger_tip_ned(heading_.of(eta_.z())); }

Vector3 Simulator::stinger_tip_ned(const core::SinCos& heading) const {
  const model::StingerParams& tip = vessel_.params().stinger;
  return Vector3(eta_.x(), eta_.y(), 0.0) +
         body_to_ned(heading, tip.tip_offset_x_m, tip.tip_offset_y_m);
}

void Simulator::set_stinger(StingerState state) {
  const bool submerged = state == StingerState::kSubmerged || state == StingerState::kLowering;
  stinger_state_ = submerged ? StingerState::kSubmerged : StingerState::kRaised;
  stinger_fraction_ = submerged ? 1.0 : 0.0;
  refresh_model();
}

void Simulator::advance_stinger(StingerCommand command) {
  if (command == StingerCommand::kLower &&
      (stinger_state_ == StingerState::kRaised || stinger_state_ == StingerState::kRaising)) {
    stinger_state_ = StingerState::kLowering;
  } else if (command == StingerCommand::kRaise && (stinger_state_ == StingerState::kSubmerged ||
                                                   stinger_state_ == StingerState::kLowering)) {
    stinger_state_ = StingerState::kRaising;
  }
  const model::StingerParams& timing = vessel_.params().stinger;
  const double dt = params_.io_period_s;
  if (stinger_state_ == StingerState::kLowering) {
    const double rate = timing.lowering_duration_s > 0.0 ? dt / timing.lowering_duration_s : 1.0;
    stinger_fraction_ = std::min(1.0, stinger_fraction_ + rate);
    if (stinger_fraction_ >= 1.0) stinger_state_ = StingerState::kSubmerged;
  } else if (stinger_state_ == StingerState::kRaising) {
    const double rate = timing.raising_duration_s > 0.0 ? dt / timing.raising_duration_s : 1.0;
    stinger_fraction_ = std::max(0.0, stinger_fraction_ - rate);
    if (stinger_fraction_ <= 0.0) stinger_state_ = StingerState::kRaised;
  }
  refresh_model();
}

void Simulator::refresh_model() {
  // The model in effect follows the Stinger: table 2.3 raised, table 2.2 submerged, blended
  // linearly while it moves (model::Vessel::at).
  if (stinger_fraction_ == model_fraction_) return;
  model_ = vessel_.at(stinger_fraction_);
  model_fraction_ = stinger_fraction_;
}

void Simulator::step(const Vector3& demand_pct, StingerCommand command) {
  // 1. Demands: delay queue (3.1.2), then transient (algorithm 1), held for the period.
  Vector3 demand = demand_pct;
  if (params_.actuator_delay.enabled) demand = delay_.push(demand);
  if (params_.actuator_transient.enabled) demand = transient_.step(demand);
  active_demand_ = demand;

  // 2. Stinger state machine and the model it selects.
  advance_stinger(command);

  // 3. Disturbances, drawn once per io period and held over it as the demands are: the wave
  // filter of eq. 3.5-3.6 is discretised at the io period with unit-variance w_1 samples, as
  // in FFI's simulator (table 3.2's intensity), and gusts are a Gauss-Markov process whose
  // correlation time (20 s) dwarfs the period.
  disturbance_ned_ = Vector3::Zero();
  if (params_.waves.enabled) disturbance_ned_ += waves_.step();
  if (params_.world_force.enabled) {
    world_force_.step();
    disturbance_ned_ += world_force_.ned_force();
  }

  // 4. Physics at the internal step.
  // The heading's sine and cosine serve the tip and the first physics step alike (and were
  // computed for the last step's contact check already).
  const core::SinCos heading_before = heading_.of(eta_.z());
  const Vector3 tip_before = stinger_tip_ned(heading_before);
  const core::Pose2D nose_before = auv_nose_;
  for (int i = 0; i < substeps_; ++i) {
    physics_step(internal_dt_s_, i == 0 ? heading_before : heading_.of(eta_.z()));
  }
  now_ns_ += core::from_seconds(params_.io_period_s);

  // 5. AUV, contact, measurements.
  move_auv(params_.io_period_s);
  check_contact(tip_before, nose_before);
  take_measurements();
}

void Simulator::physics_step(double dt, const core::SinCos& heading) {
  // `heading`: the sine and cosine of eta_.z(), for the first RK4 stage; the later stages
  // turn them by their own heading change.
  const Vector3& disturbance = disturbance_ned_;
  disturbance_body_ =
      Vector3(heading.cos * disturbance.x() + heading.sin * disturbance.y(),
              -heading.sin * disturbance.x() + heading.cos * disturbance.y(), disturbance.z());
  if (params_.actuator_lag.enabled) {
    jet_demand_ += (1.0 - std::exp(-dt / params_.actuator_lag.time_constant_s)) *
                   (active_demand_ - jet_demand_);
  } else {
    jet_demand_ = active_demand_;
  }
  const Vector3 force =
      model_.thrust(jet_demand_) +
      stinger_asymmetry_force(params_.stinger_asymmetry, jet_demand_, stinger_fraction_);
  const Vector3& current = current_ned_;

  if (integrator_ == Integrator::kEuler) {
    const Derivative k1 = derivative(model_, heading, nu_r_, force, disturbance, current);
    eta_ += dt * k1.eta_dot;
    nu_r_ += dt * k1.nu_dot;
  } else {
    // Classical RK4 with the forces held over the step. Stage k evaluates R(psi) at
    // psi + h psi_dot of the previous stage: core::sincos_add turns the step's sine and
    // cosine by that small angle (to rounding, without a new sin/cos).
    const Derivative k1 = derivative(model_, heading, nu_r_, force, disturbance, current);
    const Derivative k2 = derivative(model_, core::sincos_add(heading, 0.5 * dt * k1.eta_dot.z()),
                                     nu_r_ + 0.5 * dt * k1.nu_dot, force, disturbance, current);
    const Derivative k3 = derivative(model_, core::sincos_add(heading, 0.5 * dt * k2.eta_dot.z()),
                                     nu_r_ + 0.5 * dt * k2.nu_dot, force, disturbance, current);
    const Derivative k4 = derivative(model_, core::sincos_add(heading, dt * k3.eta_dot.z()),
                                     nu_r_ + dt * k3.nu_dot, force, disturbance, current);
    eta_ += (dt / 6.0) * (k1.eta_dot + 2.0 * k2.eta_dot + 2.0 * k3.eta_dot + k4.eta_dot);
    nu_r_ += (dt / 6.0) * (k1.nu_dot + 2.0 * k2.nu_dot + 2.0 * k3.nu_dot + k4.nu_dot);
  }
  eta_.z() = core::ssa(eta_.z());
}

void Simulator::move_auv(double dt) {
  if (latched_) {
    // Riding on the Stinger tip: the nose sits at the tip, heading fixed relative to the USV.
    const Vector3 tip = stinger_tip_ned();
    auv_nose_.x_m = tip.x();
    auv_nose_.y_m = tip.y();
    auv_nose_.psi_rad = core::ssa(eta_.z() + latch_offset_.psi_rad);
    auv_velocity_ned_ = Vector3::Zero();
    return;
  }
  const AuvParams& p = params_.auv;
  Vector3 target = Vector3::Zero();  // [north, east] velocity the water gives the AUV
  if (p.drift_with_current) target += current_ned_;
  if (p.jet_wash) {
    const double throttle = throttle_above_idle(jets(), params_.jets);
    const Vector3 outlet =
        Vector3(eta_.x(), eta_.y(), 0.0) + body_to_ned(eta_.z(), p.jet_outlet_x_m, 0.0);
    Vector3 away(auv_nose_.x_m - outlet.x(), auv_nose_.y_m - outlet.y(), 0.0);
    const double distance = away.norm();
    if (throttle > 0.0 && distance < p.wash_range_m) {
      // The wash spreads from the outlets and pushes the AUV away from them (2.1.2).
      const Vector3 direction =
          distance > 1e-6 ? Vector3(away / distance) : body_to_ned(eta_.z(), -1.0, 0.0);
      target +=
          p.wash_speed_ms * throttle * std::exp(-distance / p.wash_decay_length_m) * direction;
    }
  }
  const double relax = 1.0 - std::exp(-dt / p.response_time_constant_s);
  auv_velocity_ned_.x() += relax * (target.x() - auv_velocity_ned_.x());
  auv_velocity_ned_.y() += relax * (target.y() - auv_velocity_ned_.y());
  auv_velocity_ned_.z() *= 1.0 - relax;  // a strike's turn dies out
  auv_nose_.x_m += dt * auv_velocity_ned_.x();
  auv_nose_.y_m += dt * auv_velocity_ned_.y();
  auv_nose_.psi_rad = core::ssa(auv_nose_.psi_rad + dt * auv_velocity_ned_.z());
}

void Simulator::check_contact(const Vector3& tip_before, const core::Pose2D& nose_before) {
  if (latched_) return;
  // Longitudinal (along the AUV heading, + ahead of the nose) and sideways (+ starboard of
  // the AUV) coordinates of the tip relative to the nose. The nose heading's sine and cosine
  // are computed again only when the AUV turned over the step.
  auto along_across = [](const Vector3& tip, const core::Pose2D& nose, const core::SinCos& h) {
    const double dx = tip.x() - nose.x_m;
    const double dy = tip.y() - nose.y_m;
    return std::pair<double, double>(h.cos * dx + h.sin * dy, -h.sin * dx + h.cos * dy);
  };
  const core::SinCos nose_heading_before = nose_heading_.of(nose_before.psi_rad);
  const core::SinCos nose_heading_after = nose_heading_.of(auv_nose_.psi_rad);
  const Vector3 tip_after = stinger_tip_ned();
  const auto [along_before, across_before] =
      along_across(tip_before, nose_before, nose_heading_before);
  const auto [along_after, across_after] = along_across(tip_after, auv_nose_, nose_heading_after);
  if (!contact_armed_) {
    if (along_after > 0.0) contact_armed_ = true;
    return;
  }
  if (!(along_before > 0.0 && along_after <= 0.0)) return;
  const double fraction = along_before / (along_before - along_after);
  const double sideways = across_before + fraction * (across_after - across_before);
  if (std::abs(sideways) > params_.contact.detection_lateral_range_m) return;

  const double dt = params_.io_period_s;
  ContactEvent event{};
  event.t_ns = now_ns_ - core::from_seconds((1.0 - fraction) * dt);
  event.sideways_error_m = sideways;
  event.heading_error_deg = core::rad2deg(core::ssa(eta_.z() - auv_nose_.psi_rad));
  event.closing_speed_ms = (along_before - along_after) / dt;
  event.outcome =
      classify_contact(params_.contact, event.sideways_error_m, event.heading_error_deg,
                       event.closing_speed_ms, stinger_state_ == StingerState::kSubmerged);
  contacts_.push_back(event);
  contact_armed_ = false;

  if (event.outcome == ContactOutcome::kLatched) {
    latched_ = true;
    latch_offset_ = core::Pose2D{0.0, 0.0, core::ssa(auv_nose_.psi_rad - eta_.z())};
    move_auv(0.0);
  } else if (event.outcome == ContactOutcome::kCollision && params_.auv.turn_when_struck) {
    // Struck on its starboard side (sideways > 0) the nose is pushed to port: negative yaw.
    const AuvParams& p = params_.auv;
    const double half_width = params_.contact.hull_half_width_m;
    auv_velocity_ned_.z() -= p.strike_turn_gain * event.closing_speed_ms * (sideways / half_width);
    const double c = std::cos(auv_nose_.psi_rad);
    const double s = std::sin(auv_nose_.psi_rad);
    auv_velocity_ned_.x() -= p.strike_push_fraction * event.closing_speed_ms * c;
    auv_velocity_ned_.y() -= p.strike_push_fraction * event.closing_speed_ms * s;
  }
}

void Simulator::take_measurements() {
  navigation_.stamp_ns = now_ns_;
  navigation_.eta = eta_;
  // Over ground (an INS), or through the water when the current's measured_relative is set.
  navigation_.nu = params_.current.enabled && params_.current.measured_relative ? nu_r_ : usv_nu();
  if (params_.velocity_bias.enabled) {
    const VelocityBiasParams& b = params_.velocity_bias;
    navigation_.nu += Vector3(b.u_ms, b.v_ms, b.r_rads);
  }
  if (params_.measurement_noise.enabled) navigation_.nu += noise_.sample(params_.io_period_s);

  auv_fix_.reset();
  const double now_s = core::to_seconds(now_ns_);
  if (now_s + 1e-9 < next_fix_s_) return;
  const AuvFixParams& p = params_.auv_fix;
  double interval = p.period_s;
  if (p.jitter_s > 0.0) interval += fix_random_.uniform(-p.jitter_s, p.jitter_s);
  next_fix_s_ += std::max(interval, params_.io_period_s);
  if (p.dropout_probability > 0.0 && fix_random_.uniform() < p.dropout_probability) return;
  AuvFix fix{now_ns_, auv_nose_};
  if (p.position_noise_m > 0.0) {
    fix.nose.x_m += fix_random_.normal(0.0, p.position_noise_m);
    fix.nose.y_m += fix_random_.normal(0.0, p.position_noise_m);
  }
  if (p.heading_noise_deg > 0.0) {
    fix.nose.psi_rad =
        core::ssa(fix.nose.psi_rad + fix_random_.normal(0.0, core::deg2rad(p.heading_noise_deg)));
  }
  auv_fix_ = fix;
}

}  // namespace usv::sim
