#include "control/predictor.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace usv::control {

void declare(config::Schema& s, PredictorParams& p) {
  s.flag("enabled", p.enabled, true, "predict the state over the delay (thesis eq. 3.1)");
  s.number("alpha_thrust", p.alpha_thrust, 1.0, {0.0, 5.0}, "-",
           "alpha_1: accuracy gain on f(tau) (0.7 in the thesis's imperfect model)");
  s.number("alpha_hydro", p.alpha_hydro, 1.0, {0.0, 5.0}, "-",
           "alpha_2: accuracy gain on C nu + D nu (1.4 in the thesis's imperfect model)");
  s.number("delay_s", p.delay_s, 0.5, {0.0, 5.0}, "s",
           "prediction horizon: chain latency plus actuator delay");
  s.number("step_s", p.step_s, 0.1, {0.01, 1.0}, "s", "Euler step of the prediction");
}

StatePredictor::StatePredictor(const PredictorParams& params) : params_(params) {
  steps_ = params_.enabled ? static_cast<int>(std::lround(params_.delay_s / params_.step_s)) : 0;
  reset();
}

void StatePredictor::reset() {
  sent_.assign(static_cast<std::size_t>(steps_), Vector3::Zero());
  oldest_ = 0;
}

void StatePredictor::record(const Vector3& demand_pct) {
  if (steps_ == 0) return;
  // The newest demand replaces the oldest, and the next one becomes the oldest (no allocation).
  sent_[oldest_] = demand_pct;
  oldest_ = (oldest_ + 1) % sent_.size();
}

VesselState StatePredictor::predict(const VesselState& measured,
                                    const model::HydroModel& model) const {
  VesselState state = measured;
  const double dt = params_.step_s;
  // sin/cos of the predicted heading: computed once, then turned by each step's dt r
  // (core::sincos_add, exact to rounding).
  core::SinCos heading = core::sincos(state.eta.psi_rad);
  std::size_t slot = oldest_;
  for (std::size_t i = 0; i < sent_.size(); ++i) {
    const Vector3& demand = sent_[slot];  // oldest first
    if (++slot == sent_.size()) slot = 0;
    const Vector3 nu = state.nu;
    const double psi = state.eta.psi_rad;
    state.eta.x_m += dt * (heading.cos * nu.x() - heading.sin * nu.y());
    state.eta.y_m += dt * (heading.sin * nu.x() + heading.cos * nu.y());
    state.eta.psi_rad = core::ssa(psi + dt * nu.z());
    heading = core::sincos_add(heading, dt * nu.z());
    const Vector3 hydro = model.hydrodynamic_force(nu);
    state.nu = nu + dt * model.mass_inverse() *
                        (params_.alpha_thrust * model.thrust(demand) - params_.alpha_hydro * hydro);
  }
  return state;
}

}  // namespace usv::control
