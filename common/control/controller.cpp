#include "control/controller.hpp"

#include <cmath>

namespace usv::control {

const char* law_name(ControlLaw law) {
  switch (law) {
    case ControlLaw::kIdle:
      return "idle";
    case ControlLaw::kTransit:
      return "transit_eq2.4";
    case ControlLaw::kApproach:
      return "approach_eq2.6";
    case ControlLaw::kAlign:
      return "align_eq2.7";
    case ControlLaw::kSpeedHeading:
      return "speed_heading_eq4.4";
  }
  return "unknown";
}

Controller::Controller(const ControlPreset& preset, const model::VesselParams& model,
                       const PredictorParams& predictor)
    : preset_(preset),
      vessel_(model),
      predictor_(predictor),
      approach_(preset.approach),
      align_(preset.align),
      surge_pi_(preset.recovery),
      heading_smc_(preset.smc) {}

void Controller::reset_integrators() {
  approach_.reset();
  align_.reset();
  surge_pi_.reset();
  heading_smc_.reset();
}

void Controller::reset() {
  reset_integrators();
  predictor_.reset();
  has_previous_ = false;
  phase_sequence_ = 0;
}

ControllerOutput Controller::step(const Reference& ref, const VesselState& measured,
                                  core::TimeNs t_ns) {
  const double dt = has_previous_ ? core::clamped_dt_s(previous_ns_, t_ns)
                                  : core::to_seconds(core::kControlPeriodNs);
  has_previous_ = true;
  previous_ns_ = t_ns;
  if (ref.phase_sequence != phase_sequence_) {
    // Integrators saturate and reset when the mission leaves their phase (section 4.2.2).
    reset_integrators();
    phase_sequence_ = ref.phase_sequence;
  }
  const model::HydroModel model = vessel_.at(ref.submerged_fraction);
  ControllerOutput out;
  out.predicted = predictor_.predict(measured, model);
  const VesselState& s = out.predicted;
  AllocationMode mode = AllocationMode::kSurgeYaw;
  switch (ref.law) {
    case ControlLaw::kIdle:
      break;
    case ControlLaw::kTransit:
      out.force_ref = transit_force(preset_.transit, s, ref.target.x_m, ref.target.y_m);
      break;
    case ControlLaw::kApproach:
      out.force_ref = approach_.force(s, ref.target.x_m, ref.target.y_m, dt);
      break;
    case ControlLaw::kAlign:
      out.force_ref = align_.force(s, ref.target, dt);
      mode = AllocationMode::kFull;
      break;
    case ControlLaw::kSpeedHeading: {
      const double surge = surge_pi_.force(ref.speed_ref_m_s, s.nu.x(), dt);
      const double yaw =
          ref.smc_heading
              ? heading_smc_.moment(model, ref.heading_ref_rad, ref.heading_ref_rate_rad_s, s, dt)
              : heading_pd_moment(preset_.recovery.K_p_psi, preset_.recovery.K_d_psi,
                                  ref.heading_ref_rad, ref.heading_ref_rate_rad_s, s.eta.psi_rad,
                                  s.nu.z());
      out.force_ref = Vector3(surge, 0.0, yaw);
      if (preset_.recovery.cancel_sway) mode = AllocationMode::kFull;
      break;
    }
  }
  if (ref.law != ControlLaw::kIdle && out.force_ref.allFinite()) {
    const AllocationResult a = allocate(model, out.force_ref, ref.limits, mode);
    out.demand_pct = a.demand_pct;
    out.force_model = a.force;
    out.saturated = a.saturated;
  }
  predictor_.record(out.demand_pct);
  return out;
}

}  // namespace usv::control
