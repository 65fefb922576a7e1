#include "simgap/replay.hpp"

#include <cmath>

namespace usv::simgap {

ReplayEngine::ReplayEngine(const model::VesselParams& vessel, const Log& log)
    : vessel_(vessel), log_(log) {
  pose_velocity_.resize(log_.size());
  for (std::size_t k = 0; k < log_.size(); ++k) pose_velocity_[k] = pose_velocity(log_, k);
  // A log that starts at rest had zero demand before its first row (the delay queue then
  // holds zeros); one that starts under way is taken to have held its first demand.
  const Vector3 v0 = pose_velocity_.empty() ? Vector3::Zero() : pose_velocity_[0];
  starts_at_rest_ = std::abs(v0.x()) < 0.05 && std::abs(v0.y()) < 0.05 && std::abs(v0.z()) < 0.01;
}

ReplayResult ReplayEngine::run(const EffectSet& effects, const ReplayOptions& options) const {
  ReplayResult out;
  run(effects, options, out);
  return out;
}

void ReplayEngine::run(const EffectSet& e, const ReplayOptions& options, ReplayResult& out) const {
  const std::size_t n = log_.size();
  out.eta.resize(n);
  out.measurement.resize(n);
  if (n == 0) return;

  const model::VesselParams vessel = apply_to_vessel(vessel_, e);
  const model::HydroModel models[2] = {model::HydroModel(vessel.raised),
                                       model::HydroModel(vessel.submerged)};
  const double period = log_.period_s;
  const int substeps = std::max(1, static_cast<int>(std::lround(period / options.step_s)));
  const double dt = period / substeps;
  const double delay_samples = e.delay_s / period;  // delay in sample periods
  const double sub_fraction = 1.0 / substeps;       // one step in sample periods
  const bool lag = e.lag_time_constant_s > 1e-6;
  const double lag_gain = lag ? 1.0 - std::exp(-dt / e.lag_time_constant_s) : 1.0;
  const bool has_current = e.current_north_ms != 0.0 || e.current_east_ms != 0.0;
  const Vector3 current_ned(e.current_north_ms, e.current_east_ms, 0.0);
  const Vector3 before_start = starts_at_rest_ ? Vector3::Zero() : log_.demand[0];

  auto demand_at = [&](long index) -> const Vector3& {
    if (index < 0) return before_start;
    if (index >= static_cast<long>(n)) return log_.demand[n - 1];
    return log_.demand[static_cast<std::size_t>(index)];
  };

  Vector3 eta = log_.eta[0];
  auto reinit_velocity = [&](std::size_t k, const Vector3& pose) {
    Vector3 nu_r = pose_velocity_[k];
    if (has_current) nu_r -= current_body(e, std::cos(pose.z()), std::sin(pose.z()));
    return nu_r;
  };
  Vector3 nu_r = reinit_velocity(0, eta);
  Vector3 active = before_start;  // lag state

  auto measure = [&](std::size_t k) {
    out.eta[k] = eta;
    Vector3 y = nu_r + e.velocity_bias;
    if (has_current && !e.current_measured_relative)
      y += current_body(e, std::cos(eta.z()), std::sin(eta.z()));
    out.measurement[k] = y;
  };
  measure(0);

  for (std::size_t k = 0; k + 1 < n; ++k) {
    const model::HydroModel& hydro = models[log_.stinger[k] ? 1 : 0];
    for (int i = 0; i < substeps; ++i) {
      // Demand in effect over [t, t + dt], in sample periods from the first row.
      const double a = static_cast<double>(k) + i * sub_fraction - delay_samples;
      const double b = a + sub_fraction;
      const double ia = std::floor(a + 1e-9);
      const double ib = std::floor(b - 1e-9);
      Vector3 force;
      if (ia == ib) {
        const Vector3& d = demand_at(static_cast<long>(ia));
        if (lag) {
          active += lag_gain * (d - active);
          force = hydro.thrust(active);
        } else {
          force = hydro.thrust(d);
        }
      } else {
        const double w = (ib - a) / (b - a);  // share of the step under the earlier sample
        const Vector3& da = demand_at(static_cast<long>(ia));
        const Vector3& db = demand_at(static_cast<long>(ib));
        if (lag) {
          active += lag_gain * (w * da + (1.0 - w) * db - active);
          force = hydro.thrust(active);
        } else {
          force = w * hydro.thrust(da) + (1.0 - w) * hydro.thrust(db);
        }
      }
      const double c = std::cos(eta.z());
      const double s = std::sin(eta.z());
      force += world_force_body(e, c, s);
      if (!options.extra_force_ned.empty()) {
        const Vector3& w = options.extra_force_ned[k];
        force += Vector3(c * w.x() + s * w.y(), -s * w.x() + c * w.y(), w.z());
      }
      nu_r += dt * hydro.acceleration(nu_r, force);
      // Semi-implicit Euler: the pose moves with the updated velocity.
      eta.x() += dt * (c * nu_r.x() - s * nu_r.y() + current_ned.x());
      eta.y() += dt * (s * nu_r.x() + c * nu_r.y() + current_ned.y());
      eta.z() += dt * nu_r.z();
    }
    const std::size_t next = k + 1;
    if (options.reinit_every > 0 && next % static_cast<std::size_t>(options.reinit_every) == 0) {
      // Output the prediction first (k-step residual), then re-initialise.
      measure(next);
      eta = log_.eta[next];
      nu_r = reinit_velocity(next, eta);
      continue;
    }
    if (options.anchor_pose) eta = log_.eta[next];
    measure(next);
  }
}

}  // namespace usv::simgap
