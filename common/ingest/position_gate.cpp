#include "ingest/position_gate.hpp"

#include <cmath>

namespace usv::ingest {

void declare(config::Schema& s, PositionGateParams& p) {
  s.flag("enabled", p.enabled, true, "reject position jumps the velocities cannot explain");
  s.number("max_innovation_m", p.max_innovation_m, 3.0, {0.1, 1000.0}, "m",
           "measured minus dead-reckoned position accepted per sample (section 5.1.4 jumps)");
  s.number("speed_margin_m_s", p.speed_margin_m_s, 1.0, {0.0, 50.0}, "m/s",
           "velocity error allowed on top, times the sample interval");
  s.number("reinit_after_s", p.reinit_after_s, 3.0, {0.1, 600.0}, "s",
           "a jump rejected this long without a break is accepted (re-initialisation)");
}

GatedPosition PositionJumpGate::step(core::TimeNs t_ns, double north_m, double east_m,
                                     double psi_rad, double u_m_s, double v_m_s) {
  GatedPosition out{north_m, east_m, false, false, 0.0};
  if (params_.enabled && has_previous_) {
    const double dt = core::clamped_dt_s(previous_ns_, t_ns);
    // Dead reckoning over the interval with the previous sample's heading and velocity.
    const double c = std::cos(psi_rad_), s = std::sin(psi_rad_);
    const double predicted_n = north_m_ + dt * (c * u_m_s_ - s * v_m_s_);
    const double predicted_e = east_m_ + dt * (s * u_m_s_ + c * v_m_s_);
    out.innovation_m = std::hypot(north_m - predicted_n, east_m - predicted_e);
    if (out.innovation_m > params_.max_innovation_m + params_.speed_margin_m_s * dt) {
      if (rejecting_since_ns_ < 0) rejecting_since_ns_ = t_ns;
      if (core::to_seconds(t_ns - rejecting_since_ns_) >= params_.reinit_after_s) {
        out.reinitialised = true;
        rejecting_since_ns_ = -1;
      } else {
        out.rejected = true;
        out.north_m = predicted_n;
        out.east_m = predicted_e;
      }
    } else {
      rejecting_since_ns_ = -1;
    }
  }
  has_previous_ = true;
  previous_ns_ = t_ns;
  north_m_ = out.north_m;
  east_m_ = out.east_m;
  psi_rad_ = psi_rad;
  u_m_s_ = u_m_s;
  v_m_s_ = v_m_s;
  return out;
}

}  // namespace usv::ingest
