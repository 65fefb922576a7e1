#pragma once
// The USV's 3-DOF manoeuvring models, thesis eq. 2.1-2.3 (tables 2.2 and 2.3).
//
//   M nu_dot + C(nu) nu + D(nu) nu = f(tau_d)                            (eq. 2.1)
//   eta_dot = R(psi) nu                                                  (kinematics)
//
// Frames and units (thesis table 2.1, SNAME): eta = [x north m, y east m, psi rad clockwise
// from north] in local NED; nu = [u m/s, v m/s, r rad/s] in BODY (x forward, y starboard).
// Demands tau_d = [x_d, y_d, n_d] are Thrust-mode percent, -100..100. f(tau_d) gives
// [X N, Y N, N N m].
//
// Reading of the equations (DESIGN.md section 7):
// - k9 rescales x_d itself when x_d >= 0, and the scaled x_d is used in every term of f that
//   contains x_d (surge force and the k7 yaw term alike); k7 is k7_pos or k7_neg by the sign
//   of x_d (the raised model has one k7: k7_pos = k7_neg).
// - M = [[m,0,0],[0,m,m x_g],[0,m x_g,I_z]] (x_g = 0 when raised).
// - C(nu) = [[0,0,-m v - m x_g r],[0,0,m u],[m v + m x_g r,-m u,0]].
// - D(nu) = -diag(X_u + X_|u|u |u|, Y_v + Y_|v|v |v|, N_r + N_|r|r |r|); the coefficients are
//   negative, so D is positive and damps.
#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "config/schema.hpp"

namespace usv::model {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// Coefficients of one model. Names follow the thesis (SNAME notation).
struct HydroParams {
  double m;           // mass [kg]
  double I_z;         // moment of inertia about z [kg m^2]
  double x_g;         // CO to CG along x [m]
  double X_u;         // linear surge damping [kg/s]
  double X_uu;        // quadratic surge damping X_|u|u [kg/m]
  double Y_v;         // linear sway damping [kg/s]
  double Y_vv;        // quadratic sway damping Y_|v|v [kg/m]
  double N_r;         // linear yaw damping [kg m/s]
  double N_rr;        // quadratic yaw damping N_|r|r [kg m]
  double k0, k1;      // surge: k0 x_d + k1 |x_d| x_d [N per %, N per %^2]
  double k2, k3, k4;  // sway: k2 y_d + k3 |y_d| y_d + k4 n_d
  double k5, k6;      // yaw: k5 n_d + k6 |n_d| n_d + k7 x_d + k8 y_d
  double k7_pos, k7_neg, k8;
  double k9;  // forward thrust factor on x_d >= 0 [-]
};

/// Table 2.2: Stinger submerged.
HydroParams submerged_stinger_table_2_2();
/// Table 2.3: Stinger raised (x_g = 0, a single k7).
HydroParams raised_stinger_table_2_3();

/// Declares the coefficients with `defaults` as their declared defaults.
void declare(config::Schema& schema, HydroParams& params, const HydroParams& defaults);

/// One model of eq. 2.1: const after construction, so one instance serves many simulations.
class HydroModel {
 public:
  explicit HydroModel(const HydroParams& params);

  const HydroParams& params() const { return params_; }

  /// f(tau_d): demands [%] to generalised force [N, N, N m] (eq. 2.2 / 2.3).
  Vector3 thrust(const Vector3& demand_pct) const;
  /// Partial derivatives of f with respect to the demands (for allocation).
  Matrix3 thrust_jacobian(const Vector3& demand_pct) const;
  /// Second derivatives of f: [d2 X / d x_d2, d2 Y / d y_d2, d2 N / d n_d2], the only non-zero
  /// entries of the three Hessians (each force is quadratic in its own demand; the x_d terms of
  /// N and the n_d term of Y are linear). Zero at the kinks is as good as either side.
  Vector3 thrust_curvature(const Vector3& demand_pct) const;

  const Matrix3& mass_matrix() const { return mass_; }
  const Matrix3& mass_inverse() const { return mass_inverse_; }
  Matrix3 coriolis_matrix(const Vector3& nu) const;
  Matrix3 damping_matrix(const Vector3& nu) const;
  /// C(nu) nu + D(nu) nu of eq. 2.1, the products written out (the same values as the
  /// matrices' products, without building them).
  Vector3 hydrodynamic_force(const Vector3& nu) const;

  /// nu_dot = M^-1 (tau - C(nu_r) nu_r - D(nu_r) nu_r). With a current, nu_r is the velocity
  /// relative to the water (Fossen's irrotational-current model); without one, nu_r = nu.
  Vector3 acceleration(const Vector3& nu_relative, const Vector3& force) const;

 private:
  HydroParams params_;
  Matrix3 mass_;
  Matrix3 mass_inverse_;
};

// The model's per-step arithmetic, inline: the simulator, the predictor and the allocation call
// it several times per tick.
inline Vector3 HydroModel::thrust(const Vector3& demand_pct) const {
  const HydroParams& p = params_;
  const double x_raw = demand_pct.x();
  const double y = demand_pct.y();
  const double n = demand_pct.z();
  // eq. 2.2: x_d is rescaled by k9 when non-negative; the scaled x_d enters every term.
  const double x = x_raw >= 0.0 ? p.k9 * x_raw : x_raw;
  const double k7 = x_raw >= 0.0 ? p.k7_pos : p.k7_neg;
  return Vector3(p.k0 * x + p.k1 * std::abs(x) * x, p.k2 * y + p.k3 * std::abs(y) * y + p.k4 * n,
                 p.k5 * n + p.k6 * std::abs(n) * n + k7 * x + p.k8 * y);
}

inline Vector3 HydroModel::hydrodynamic_force(const Vector3& nu) const {
  // Each row of C and D has at most two non-zero entries: the matrix products' arithmetic
  // without building them (the simulator needs it four times per RK4 step, the predictor
  // once per step of its horizon).
  const HydroParams& p = params_;
  const double m = p.m;
  const double m23 = m * p.x_g;
  const double u = nu.x();
  const double v = nu.y();
  const double r = nu.z();
  const Vector3 coriolis((-m * v - m23 * r) * r, (m * u) * r, (m * v + m23 * r) * u + (-m * u) * v);
  const Vector3 damping(-(p.X_u + p.X_uu * std::abs(u)) * u, -(p.Y_v + p.Y_vv * std::abs(v)) * v,
                        -(p.N_r + p.N_rr * std::abs(r)) * r);
  return coriolis + damping;
}

inline Vector3 HydroModel::acceleration(const Vector3& nu_relative, const Vector3& force) const {
  return mass_inverse_ * (force - hydrodynamic_force(nu_relative));  // eq. 2.1
}

/// R(psi): BODY to NED rotation about z.
Matrix3 rotation(double psi_rad);
/// eta_dot = R(psi) nu.
Vector3 eta_dot(const Vector3& eta, const Vector3& nu);

/// Stinger geometry and timing.
struct StingerParams {
  double tip_offset_x_m;       // tip position in BODY x from the USV origin (negative: astern)
  double tip_offset_y_m;       // tip position in BODY y (positive: starboard)
  double lowering_duration_s;  // raised -> submerged
  double raising_duration_s;   // submerged -> raised
};
void declare(config::Schema& schema, StingerParams& params);

/// One vessel file: both models and the Stinger (config/vessel/odin_stinger.yaml).
struct VesselParams {
  HydroParams raised;
  HydroParams submerged;
  StingerParams stinger;
};
void declare(config::Schema& schema, VesselParams& params);

/// Loads a vessel file; throws config::ConfigError naming file, key and value.
VesselParams load_vessel(const std::string& path);

/// The two models of a vessel. `submerged_fraction` 0 is raised, 1 submerged; in between
/// (the Stinger moving) the coefficients are blended linearly.
class Vessel {
 public:
  explicit Vessel(const VesselParams& params);
  const VesselParams& params() const { return params_; }
  const HydroModel& raised() const { return raised_; }
  const HydroModel& submerged() const { return submerged_; }
  /// The model in effect at a given submersion fraction [0, 1].
  HydroModel at(double submerged_fraction) const;

 private:
  VesselParams params_;
  HydroModel raised_;
  HydroModel submerged_;
};

}  // namespace usv::model
