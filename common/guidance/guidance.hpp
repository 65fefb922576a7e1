#pragma once
// Guidance laws of the thesis: pure pursuit (eq. 2.4), line-of-sight (eq. 4.3) and the
// nonlinear integral LOS of eq. 5.2 (Delta 10 m, kappa 0.05 in the final system), plus the
// rendezvous geometry: the RV point 60 m in front of the AUV (section 5.2) and the RV line of
// section 6.3 (reach the line through the AUV along its heading, not one point on it).
//
// Frames: local NED, x north, y east, angles clockwise from north (thesis table 2.1).
// Every function is pure or keeps its state explicit (NonlinearIlos), time comes as input.
#include "config/schema.hpp"
#include "core/angles.hpp"
#include "core/pose.hpp"

namespace usv::guidance {

/// Pure pursuit (eq. 2.4): the heading from (from_x, from_y) straight at (to_x, to_y).
double pure_pursuit_heading(double from_x_m, double from_y_m, double to_x_m, double to_y_m);

/// A point expressed along and across a straight path through `origin` with direction
/// `path_angle_rad` (Fossen's path-fixed frame): along_m is positive ahead along the path,
/// cross_m (the cross-track error y_e^p) positive to the right (starboard) of it.
struct PathCoordinates {
  double along_m = 0.0;
  double cross_m = 0.0;
};
PathCoordinates path_coordinates(double origin_x_m, double origin_y_m, double path_angle_rad,
                                 double x_m, double y_m);
/// The same with the path angle's sine and cosine given (a caller that has them already).
PathCoordinates path_coordinates(double origin_x_m, double origin_y_m,
                                 const core::SinCos& path_angle, double x_m, double y_m);

/// LOS (eq. 4.3): desired course pi_p - atan(y_e / Delta).
double los_course(double path_angle_rad, double cross_track_m, double lookahead_m);

struct IlosParams {
  double lookahead_m = 10.0;        // Delta (section 5.2: increased from 5 to 10)
  double kappa = 0.05;              // integral gain factor, K_i = kappa K_p (eq. 5.2)
  double integral_limit_m = 50.0;   // saturation of y_int (anti-windup on top of eq. 5.2's)
  double integrate_within_m = 0.0;  // integrate only while |y_e| is below this; 0: always
};
void declare(config::Schema& schema, IlosParams& params);

/// Nonlinear integral LOS (eq. 5.2, after Borhaug et al.):
///   psi_ref = pi_p - atan(K_p y_e + K_i y_int),  K_p = 1/Delta,  K_i = kappa K_p
///   y_int_dot = Delta y_e / (Delta^2 + (y_e + kappa y_int)^2)
/// The integrator is what removes the sideways drift that wind and current cause (5.2).
class NonlinearIlos {
 public:
  explicit NonlinearIlos(const IlosParams& params = {}) : params_(params) {}
  /// Desired course [rad] for a cross-track error; integrates y_int over dt_s.
  double course(double path_angle_rad, double cross_track_m, double dt_s);
  /// Course without advancing the integrator (for predictions and logs).
  double course_now(double path_angle_rad, double cross_track_m) const;
  void reset() { integral_m_ = 0.0; }
  double integral_m() const { return integral_m_; }
  const IlosParams& params() const { return params_; }

 private:
  IlosParams params_;
  double integral_m_ = 0.0;
};

/// The RV point (section 5.2): `distance_m` in front of the AUV nose along the AUV's heading,
/// with the AUV's heading (the USV faces away from the AUV and reverses into it).
core::Pose2D rendezvous_point(const core::Pose2D& auv_nose, double distance_m);
/// The same with the sine and cosine of the AUV's heading given.
core::Pose2D rendezvous_point(const core::Pose2D& auv_nose, const core::SinCos& auv_heading,
                              double distance_m);

/// The RV line of section 6.3: the line through the AUV nose along its heading, between
/// near_m and far_m in front of it. Reaching any point of it with the AUV's heading is as good
/// as reaching the RV point, so disturbances can no longer keep the USV from "the" point.
struct RvLine {
  core::Pose2D auv_nose;
  double near_m = 40.0;
  double far_m = 80.0;
  /// The point of the segment closest to (x, y), with the AUV's heading.
  core::Pose2D closest_point(double x_m, double y_m) const;
};

}  // namespace usv::guidance
