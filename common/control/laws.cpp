#include "control/laws.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "guidance/guidance.hpp"

namespace usv::control {

Vector3 transit_force(const TransitGains& g, const VesselState& s, double target_x_m,
                      double target_y_m) {
  const double ex = target_x_m - s.eta.x_m;
  const double ey = target_y_m - s.eta.y_m;
  const double distance = std::hypot(ex, ey);
  const double psi_ref =
      guidance::pure_pursuit_heading(s.eta.x_m, s.eta.y_m, target_x_m, target_y_m);
  const double e_psi = core::ssa(psi_ref - s.eta.psi_rad);
  // The heading-error term holds the throttle back until the bow points at the waypoint,
  // which keeps the USV from circling it (section 2.5.3).
  const double surge =
      std::max(0.0, g.K_p_u * distance - g.K_d_u * s.nu.x() - g.K_p_epsi * std::abs(e_psi));
  const double yaw = g.K_d_psi * (-s.nu.z()) + g.K_p_psi * e_psi;
  return Vector3(surge, 0.0, yaw);
}

void ApproachController::reset() {
  has_previous_ = false;
  previous_distance_m_ = 0.0;
  distance_integral_ = 0.0;
  heading_integral_ = 0.0;
}

Vector3 ApproachController::force(const VesselState& s, double target_x_m, double target_y_m,
                                  double dt_s) {
  const double ex = target_x_m - s.eta.x_m;
  const double ey = target_y_m - s.eta.y_m;
  const double distance = std::hypot(ex, ey);
  const double psi_ref =
      guidance::pure_pursuit_heading(s.eta.x_m, s.eta.y_m, target_x_m, target_y_m);
  const double e_psi = core::ssa(psi_ref - s.eta.psi_rad);
  // sgn(Delta |e_p|): +1 moving away, -1 closing in, so the D term brakes the approach.
  double direction = 0.0;
  if (has_previous_) {
    const double change = distance - previous_distance_m_;
    direction = change > 0.0 ? 1.0 : (change < 0.0 ? -1.0 : 0.0);
  }
  previous_distance_m_ = distance;
  has_previous_ = true;
  distance_integral_ = std::clamp(distance_integral_ + dt_s * distance,
                                  -gains_.integral_limit_u_m_s, gains_.integral_limit_u_m_s);
  heading_integral_ = std::clamp(heading_integral_ + dt_s * e_psi, -gains_.integral_limit_psi_rad_s,
                                 gains_.integral_limit_psi_rad_s);
  const double speed = std::hypot(s.nu.x(), s.nu.y());  // |e_p_dot| with e_p_dot = -[u, v]
  const double surge = gains_.K_d_u * speed * direction + gains_.K_p_u * distance +
                       gains_.K_i_u * distance_integral_;
  const double yaw =
      gains_.K_d_psi * (-s.nu.z()) + gains_.K_p_psi * e_psi + gains_.K_i_psi * heading_integral_;
  return Vector3(surge, 0.0, yaw);
}

Vector3 align_force(const AlignGains& g, const VesselState& s, const core::Pose2D& target) {
  // Position error rotated into BODY: e_body = R(psi)^T (p_target - p).
  const double ex = target.x_m - s.eta.x_m;
  const double ey = target.y_m - s.eta.y_m;
  const double c = std::cos(s.eta.psi_rad);
  const double sn = std::sin(s.eta.psi_rad);
  const double e_x_body = c * ex + sn * ey;
  const double e_y_body = -sn * ex + c * ey;
  const double e_psi = core::ssa(target.psi_rad - s.eta.psi_rad);
  return Vector3(-g.K_d_u * s.nu.x() + g.K_p_u * e_x_body, -g.K_d_v * s.nu.y() + g.K_p_v * e_y_body,
                 g.K_d_psi * (-s.nu.z()) + g.K_p_psi * e_psi);
}

Vector3 AlignController::force(const VesselState& s, const core::Pose2D& target, double dt_s) {
  const double ex = target.x_m - s.eta.x_m;
  const double ey = target.y_m - s.eta.y_m;
  const double c = std::cos(s.eta.psi_rad);
  const double sn = std::sin(s.eta.psi_rad);
  const Vector3 error(c * ex + sn * ey, -sn * ex + c * ey,
                      core::ssa(target.psi_rad - s.eta.psi_rad));
  const Vector3 limit(gains_.integral_limit_m_s, gains_.integral_limit_m_s,
                      gains_.integral_limit_rad_s);
  integral_ = (integral_ + dt_s * error).cwiseMax(-limit).cwiseMin(limit);
  return align_force(gains_, s, target) + Vector3(gains_.K_i_u * integral_.x(),
                                                  gains_.K_i_v * integral_.y(),
                                                  gains_.K_i_psi * integral_.z());
}

double SurgeSpeedPi::force(double u_ref_m_s, double u_m_s, double dt_s) {
  const double error = u_ref_m_s - u_m_s;
  integral_m_ =
      std::clamp(integral_m_ + dt_s * error, -gains_.integral_limit_u_m, gains_.integral_limit_u_m);
  return gains_.K_p_u * error + gains_.K_i_u * integral_m_;
}

double heading_pd_moment(double K_p_psi, double K_d_psi, double psi_ref_rad,
                         double psi_ref_rate_rad_s, double psi_rad, double r_rad_s) {
  // NED throughout: psi_ref_dot and r share one sign convention (the ENU/NED slip of
  // section 5.1.2 is exactly a sign error in this term).
  return K_p_psi * core::ssa(psi_ref_rad - psi_rad) + K_d_psi * (psi_ref_rate_rad_s - r_rad_s);
}

double HeadingSmc::moment(const model::HydroModel& model, double psi_ref_rad,
                          double psi_ref_rate_rad_s, const VesselState& s, double dt_s) {
  const double e = core::ssa(psi_ref_rad - s.eta.psi_rad);
  const double e_dot = psi_ref_rate_rad_s - s.nu.z();
  integral_rad_s_ = std::clamp(integral_rad_s_ + dt_s * e, -gains_.integral_limit_rad_s,
                               gains_.integral_limit_rad_s);
  sigma_ = gains_.K_p * e + gains_.K_i * integral_rad_s_ + gains_.K_d * e_dot;
  // eq. 4.5: f = -M^-1 (C nu + D nu), b = M^-1 B with B = I (u is the yaw moment itself).
  const Vector3 hydro = model.hydrodynamic_force(s.nu);
  const double f_psi = -(model.mass_inverse() * hydro).z();
  const double b_psi = model.mass_inverse()(2, 2);
  // eq. 4.8 with tanh(sigma / phi) for sgn(sigma) against chattering (section 4.3.2).
  return (gains_.K_p * e_dot + gains_.K_i * e - gains_.K_d * f_psi +
          gains_.K_sigma * std::tanh(sigma_ / gains_.phi)) /
         (gains_.K_d * b_psi);
}

}  // namespace usv::control
