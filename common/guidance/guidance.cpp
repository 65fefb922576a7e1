#include "guidance/guidance.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace usv::guidance {

double pure_pursuit_heading(double from_x_m, double from_y_m, double to_x_m, double to_y_m) {
  // eq. 2.4: psi_ref = atan2(e_p,y, e_p,x) with e_p = p_wp - p_usv (NED: x north, y east).
  return std::atan2(to_y_m - from_y_m, to_x_m - from_x_m);
}

PathCoordinates path_coordinates(double origin_x_m, double origin_y_m, double path_angle_rad,
                                 double x_m, double y_m) {
  return path_coordinates(origin_x_m, origin_y_m, core::sincos(path_angle_rad), x_m, y_m);
}

PathCoordinates path_coordinates(double origin_x_m, double origin_y_m,
                                 const core::SinCos& path_angle, double x_m, double y_m) {
  const double dx = x_m - origin_x_m;
  const double dy = y_m - origin_y_m;
  const double c = path_angle.cos;
  const double s = path_angle.sin;
  // Rotation of the NED offset into the path frame (Fossen, LOS guidance).
  return PathCoordinates{c * dx + s * dy, -s * dx + c * dy};
}

double los_course(double path_angle_rad, double cross_track_m, double lookahead_m) {
  return core::ssa(path_angle_rad - std::atan(cross_track_m / lookahead_m));
}

void declare(config::Schema& s, IlosParams& p) {
  s.number("lookahead_m", p.lookahead_m, 10.0, {0.5, 500.0}, "m",
           "ILOS lookahead distance Delta (thesis eq. 5.2, section 5.2)");
  s.number("kappa", p.kappa, 0.05, {0.0, 10.0}, "-", "ILOS integral factor kappa (eq. 5.2)");
  s.number("integral_limit_m", p.integral_limit_m, 50.0, {0.0, 1e4}, "m",
           "saturation of the ILOS integral state y_int (anti-windup)");
  s.number("integrate_within_m", p.integrate_within_m, 0.0, {0.0, 1e4}, "m",
           "conditional integration: y_int only moves while |y_e| is below this (0: always)");
}

double NonlinearIlos::course_now(double path_angle_rad, double cross_track_m) const {
  const double kp = 1.0 / params_.lookahead_m;
  const double ki = params_.kappa * kp;
  return core::ssa(path_angle_rad - std::atan(kp * cross_track_m + ki * integral_m_));
}

double NonlinearIlos::course(double path_angle_rad, double cross_track_m, double dt_s) {
  const double delta = params_.lookahead_m;
  const double shifted = cross_track_m + params_.kappa * integral_m_;
  double rate = delta * cross_track_m / (delta * delta + shifted * shifted);
  // Conditional integration: a large initial offset (an RV point to the side) is taken out by
  // the proportional part; integrating it as well would wind y_int up into a crab angle.
  if (params_.integrate_within_m > 0.0 && std::abs(cross_track_m) > params_.integrate_within_m) {
    rate = 0.0;
  }
  integral_m_ =
      std::clamp(integral_m_ + dt_s * rate, -params_.integral_limit_m, params_.integral_limit_m);
  return course_now(path_angle_rad, cross_track_m);
}

core::Pose2D rendezvous_point(const core::Pose2D& auv_nose, double distance_m) {
  return rendezvous_point(auv_nose, core::sincos(auv_nose.psi_rad), distance_m);
}

core::Pose2D rendezvous_point(const core::Pose2D& auv_nose, const core::SinCos& auv_heading,
                              double distance_m) {
  return core::Pose2D{auv_nose.x_m + distance_m * auv_heading.cos,
                      auv_nose.y_m + distance_m * auv_heading.sin, auv_nose.psi_rad};
}

core::Pose2D RvLine::closest_point(double x_m, double y_m) const {
  const core::SinCos axis = core::sincos(auv_nose.psi_rad);
  const PathCoordinates pc = path_coordinates(auv_nose.x_m, auv_nose.y_m, axis, x_m, y_m);
  return rendezvous_point(auv_nose, axis, std::clamp(pc.along_m, near_m, far_m));
}

}  // namespace usv::guidance
