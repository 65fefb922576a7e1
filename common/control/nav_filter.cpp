#include "control/nav_filter.hpp"

namespace usv::control {

void declare(config::Schema& s, NavFilterParams& p) {
  s.flag("low_pass_enabled", p.low_pass_enabled, true,
         "low-pass filter sway and yaw rate (thesis section 3.3.4)");
  s.number("sway_time_constant_s", p.sway_time_constant_s, 0.3, {0.0, 10.0}, "s",
           "time constant of the sway-speed filter");
  s.number("yaw_rate_time_constant_s", p.yaw_rate_time_constant_s, 0.3, {0.0, 10.0}, "s",
           "time constant of the yaw-rate filter");
  s.flag("wave_notch_enabled", p.wave_notch_enabled, false,
         "notch the wave band out of the yaw rate (wave filtering, beyond the thesis)");
  s.number("wave_frequency_rad_s", p.wave_frequency_rad_s, 1.4, {0.1, 10.0}, "rad/s",
           "centre of the wave notch (table 3.2 omega_n)");
  s.number("wave_notch_zeta_zero", p.wave_notch_zeta_zero, 0.05, {0.0, 1.0}, "-",
           "notch depth: damping of its zeros");
  s.number("wave_notch_zeta_pole", p.wave_notch_zeta_pole, 0.7, {0.05, 2.0}, "-",
           "notch width: damping of its poles");
  s.number("sample_period_s", p.sample_period_s, 0.1, {0.01, 1.0}, "s",
           "nominal nav sample period the notch is designed for");
}

NavIngestFilter::NavIngestFilter(const NavFilterParams& params)
    : params_(params),
      sway_(params.sway_time_constant_s),
      yaw_rate_(params.yaw_rate_time_constant_s),
      yaw_rate_notch_(params.wave_frequency_rad_s, params.wave_notch_zeta_zero,
                      params.wave_notch_zeta_pole, params.sample_period_s) {}

void NavIngestFilter::reset() {
  sway_.reset();
  yaw_rate_.reset();
  yaw_rate_notch_.reset();
  has_previous_ = false;
}

VesselState NavIngestFilter::step(core::TimeNs t_ns, const core::Pose2D& eta, const Vector3& nu) {
  const double dt = has_previous_ ? core::clamped_dt_s(previous_ns_, t_ns)
                                  : core::to_seconds(core::kControlPeriodNs);
  has_previous_ = true;
  previous_ns_ = t_ns;
  VesselState state;
  state.eta = eta;
  state.nu = nu;
  if (params_.low_pass_enabled) {
    state.nu.y() = sway_.filter(nu.y(), dt);
    state.nu.z() = yaw_rate_.filter(nu.z(), dt);
  }
  if (params_.wave_notch_enabled) state.nu.z() = yaw_rate_notch_.filter(state.nu.z());
  return state;
}

}  // namespace usv::control
