#include "control/nav_filter.hpp"

namespace usv::control {

void declare(config::Schema& s, NavFilterParams& p) {
  s.flag("low_pass_enabled", p.low_pass_enabled, true,
         "low-pass filter sway and yaw rate (thesis section 3.3.4)");
  s.number("sway_time_constant_s", p.sway_time_constant_s, 0.3, {0.0, 10.0}, "s",
           "time constant of the sway-speed filter");
  s.number("yaw_rate_time_constant_s", p.yaw_rate_time_constant_s, 0.3, {0.0, 10.0}, "s",
           "time constant of the yaw-rate filter");
}

NavIngestFilter::NavIngestFilter(const NavFilterParams& params)
    : params_(params),
      sway_(params.sway_time_constant_s),
      yaw_rate_(params.yaw_rate_time_constant_s) {}

void NavIngestFilter::reset() {
  sway_.reset();
  yaw_rate_.reset();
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
  return state;
}

}  // namespace usv::control
