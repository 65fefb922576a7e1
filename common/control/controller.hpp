#pragma once
// The controller of the chain: one call per nav sample. It predicts the state over the delay
// (eq. 3.1), runs the law the reference names on the predicted state, and allocates the force
// to demands within the phase's bounds (eq. 2.5). Integrators reset when the phase changes.
#include "control/allocation.hpp"
#include "control/laws.hpp"
#include "control/predictor.hpp"
#include "control/preset.hpp"
#include "control/reference.hpp"
#include "model/vessel_model.hpp"

namespace usv::control {

struct ControllerOutput {
  Vector3 demand_pct = Vector3::Zero();
  Vector3 force_ref = Vector3::Zero();    // tau_ref of the law
  Vector3 force_model = Vector3::Zero();  // f(demand) by the controller's model
  bool saturated = false;
  VesselState predicted;  // the state the law acted on
};

class Controller {
 public:
  /// `model` is the controller's own view of the vessel (it may differ from the simulator's).
  Controller(const ControlPreset& preset, const model::VesselParams& model,
             const PredictorParams& predictor);
  ControllerOutput step(const Reference& reference, const VesselState& measured, core::TimeNs t_ns);
  void reset();

 private:
  void reset_integrators();

  ControlPreset preset_;
  model::Vessel vessel_;
  StatePredictor predictor_;
  ApproachController approach_;
  AlignController align_;
  SurgeSpeedPi surge_pi_;
  HeadingSmc heading_smc_;
  std::uint32_t phase_sequence_ = 0;
  bool has_previous_ = false;
  core::TimeNs previous_ns_ = 0;
};

}  // namespace usv::control
