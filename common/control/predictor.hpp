#pragma once
// Delay compensation: the state predictor of eq. 3.1 (section 3.1.4, a Smith-predictor-like
// Euler integration of the model over the delay):
//   p_{k+1}  = p_k + dt R(psi_k) nu_k
//   nu_{k+1} = nu_k + dt M^-1 (alpha_1 f(tau_k) - alpha_2 (C(nu_k) nu_k + D(nu_k) nu_k))
// alpha = [1, 1] is a perfect model; the thesis simulates an imperfect one with [0.7, 1.4].
// tau_k are the demands already sent that will act during the delay: the predictor keeps the
// last N of them (N = delay / dt), so the controller acts on the state its demand will meet.
#include <vector>

#include "config/schema.hpp"
#include "control/types.hpp"
#include "model/vessel_model.hpp"

namespace usv::control {

struct PredictorParams {
  bool enabled = true;
  double alpha_thrust = 1.0;  // alpha_1, on f(tau)
  double alpha_hydro = 1.0;   // alpha_2, on C nu + D nu
  double delay_s = 0.5;       // one chain tick (DESIGN.md section 2) + actuator delay 0.4 s
  double step_s = 0.1;        // Euler step, the 10 Hz control period
};
void declare(config::Schema& schema, PredictorParams& params);

class StatePredictor {
 public:
  explicit StatePredictor(const PredictorParams& params = {});
  /// The state predicted `delay_s` ahead of `measured` using the demands recorded so far.
  VesselState predict(const VesselState& measured, const model::HydroModel& model) const;
  /// Records the demand sent this tick (after saturation).
  void record(const Vector3& demand_pct);
  void reset();
  int horizon_steps() const { return steps_; }
  const PredictorParams& params() const { return params_; }

 private:
  PredictorParams params_;
  int steps_ = 0;
  std::vector<Vector3> sent_;  // ring of exactly steps_ entries, the oldest at oldest_
  std::size_t oldest_ = 0;
};

}  // namespace usv::control
