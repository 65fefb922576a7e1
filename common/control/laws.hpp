#pragma once
// The thesis's control laws, each producing the desired generalised force tau_ref = [X N, Y N,
// N N m] (the controllers work in the force domain, section 4.1.1; allocation turns forces into
// demands, eq. 2.5). Laws with integrators keep them as explicit state, saturate them, and are
// reset by the caller when the mission leaves the phase that uses them (section 4.2.2).
#include "control/preset.hpp"
#include "control/types.hpp"

namespace usv::control {

/// eq. 2.4: heading autopilot toward a waypoint, throttle that waits for the heading.
///   X = max(0, K_p,u |e_p| - K_d,u u - K_p,e_psi |e_psi|),  Y = 0,
///   N = K_d,psi e_psi_dot + K_p,psi e_psi,  e_psi_dot = -r (psi_ref_dot ~ 0, as in 2.5.3).
Vector3 transit_force(const TransitGains& gains, const VesselState& state, double target_x_m,
                      double target_y_m);

/// eq. 2.6 with the integral terms of table 5.1b: slow, accurate approach of the RV point.
///   X = K_d,u |e_p_dot| sgn(d|e_p|) + K_p,u |e_p| + K_i,u int |e_p|,  e_p_dot = -[u, v]
///   N = K_d,psi (-r) + K_p,psi e_psi + K_i,psi int e_psi
class ApproachController {
 public:
  explicit ApproachController(const ApproachGains& gains) : gains_(gains) {}
  Vector3 force(const VesselState& state, double target_x_m, double target_y_m, double dt_s);
  void reset();
  double distance_integral_m_s() const { return distance_integral_; }

 private:
  ApproachGains gains_;
  bool has_previous_ = false;
  double previous_distance_m_ = 0.0;
  double distance_integral_ = 0.0;
  double heading_integral_ = 0.0;
};

/// eq. 2.7: 3-DOF PD alignment on the RV pose, position error taken in BODY.
///   X = -K_d,u u + K_p,u e_x,  Y = -K_d,v v + K_p,v e_y,  N = K_d,psi (-r) + K_p,psi e_psi,
///   e_psi = ssa(psi_target - psi).
Vector3 align_force(const AlignGains& gains, const VesselState& state, const core::Pose2D& target);

/// eq. 2.7 with optional integral terms (beyond the thesis; zero gains give eq. 2.7 exactly).
class AlignController {
 public:
  explicit AlignController(const AlignGains& gains) : gains_(gains) {}
  Vector3 force(const VesselState& state, const core::Pose2D& target, double dt_s);
  void reset() { integral_ = Vector3::Zero(); }
  const Vector3& integral() const { return integral_; }

 private:
  AlignGains gains_;
  Vector3 integral_ = Vector3::Zero();  // BODY x [m s], BODY y [m s], heading [rad s]
};

/// The PI surge-speed part of eq. 4.4: X = K_p,u e_u + K_i,u int e_u, e_u = u_ref - u.
class SurgeSpeedPi {
 public:
  explicit SurgeSpeedPi(const RecoveryGains& gains) : gains_(gains) {}
  double force(double u_ref_m_s, double u_m_s, double dt_s);
  void reset() { integral_m_ = 0.0; }
  double integral_m() const { return integral_m_; }

 private:
  RecoveryGains gains_;
  double integral_m_ = 0.0;
};

/// The PD heading part of eq. 4.4: N = K_p,psi e_psi + K_d,psi (psi_ref_dot - r).
double heading_pd_moment(double K_p_psi, double K_d_psi, double psi_ref_rad,
                         double psi_ref_rate_rad_s, double psi_rad, double r_rad_s);

/// Sliding-mode heading control, eq. 4.5-4.9 with sgn replaced by tanh(sigma/phi):
///   e = ssa(psi_d - psi),  sigma = K_p e + K_i int e + K_d e_dot
///   N = 1/(K_d b_psi) (K_p e_dot + K_i e - K_d f_psi + K_sigma tanh(sigma/phi))
/// with f = -M^-1 (C(nu) nu + D(nu) nu) and b_psi the yaw entry of M^-1 of the model given.
class HeadingSmc {
 public:
  explicit HeadingSmc(const SmcGains& gains) : gains_(gains) {}
  double moment(const model::HydroModel& model, double psi_ref_rad, double psi_ref_rate_rad_s,
                const VesselState& state, double dt_s);
  void reset() { integral_rad_s_ = 0.0; }
  double sigma() const { return sigma_; }

 private:
  SmcGains gains_;
  double integral_rad_s_ = 0.0;
  double sigma_ = 0.0;
};

}  // namespace usv::control
