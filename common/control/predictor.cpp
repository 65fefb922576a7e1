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

void StatePredictor::reset() { sent_.assign(static_cast<std::size_t>(steps_), Vector3::Zero()); }

void StatePredictor::record(const Vector3& demand_pct) {
  if (steps_ == 0) return;
  sent_.push_back(demand_pct);
  sent_.pop_front();
}

VesselState StatePredictor::predict(const VesselState& measured,
                                    const model::HydroModel& model) const {
  VesselState state = measured;
  const double dt = params_.step_s;
  for (const Vector3& demand : sent_) {
    const Vector3 nu = state.nu;
    const double psi = state.eta.psi_rad;
    state.eta.x_m += dt * (std::cos(psi) * nu.x() - std::sin(psi) * nu.y());
    state.eta.y_m += dt * (std::sin(psi) * nu.x() + std::cos(psi) * nu.y());
    state.eta.psi_rad = core::ssa(psi + dt * nu.z());
    const Vector3 hydro = model.coriolis_matrix(nu) * nu + model.damping_matrix(nu) * nu;
    state.nu = nu + dt * model.mass_inverse() *
                        (params_.alpha_thrust * model.thrust(demand) - params_.alpha_hydro * hydro);
  }
  return state;
}

}  // namespace usv::control
