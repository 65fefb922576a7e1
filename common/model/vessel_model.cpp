#include "model/vessel_model.hpp"

#include <cmath>

namespace usv::model {

HydroParams submerged_stinger_table_2_2() {
  HydroParams p{};
  p.m = 7787.0;
  p.I_z = 51688.3;
  p.x_g = 0.294;
  p.X_u = -220.0;
  p.X_uu = -207.9;
  p.Y_v = -2004.3;
  p.Y_vv = -2186.9;
  p.N_r = -4403.9;
  p.N_rr = -9.3;
  p.k0 = 5.275;
  p.k1 = 0.092;
  p.k2 = 1.104;
  p.k3 = 0.013;
  p.k4 = -4.246;
  p.k5 = 4.692;
  p.k6 = -0.002;
  p.k7_pos = -0.043;
  p.k7_neg = -0.229;
  p.k8 = 1.462;
  p.k9 = 1.134;
  return p;
}

HydroParams raised_stinger_table_2_3() {
  HydroParams p{};
  p.m = 7787.0;
  p.I_z = 22367.8;
  p.x_g = 0.0;
  p.X_u = -198.7;
  p.X_uu = -111.0;
  p.Y_v = -1500.0;
  p.Y_vv = -2100.0;
  p.N_r = -1113.0;
  p.N_rr = -12936.5;
  p.k0 = 12.273;
  p.k1 = 0.023;
  p.k2 = 4.059;
  p.k3 = 0.032;
  p.k4 = -6.601;
  p.k5 = 2.881;
  p.k6 = 0.092;
  p.k7_pos = 1.075;
  p.k7_neg = 1.075;
  p.k8 = 0.916;
  p.k9 = 1.536;
  return p;
}

void declare(config::Schema& s, HydroParams& p, const HydroParams& d) {
  const config::Range positive{1e-6, 1e9};
  const config::Range damping{-1e9, 0.0};
  const config::Range gain{-1e4, 1e4};
  s.number("m", p.m, d.m, positive, "kg", "mass");
  s.number("I_z", p.I_z, d.I_z, positive, "kg m^2", "moment of inertia about the vertical axis");
  s.number("x_g", p.x_g, d.x_g, {-10.0, 10.0}, "m", "CO to CG along BODY x (0 when raised)");
  s.number("X_u", p.X_u, d.X_u, damping, "kg/s", "linear surge damping");
  s.number("X_uu", p.X_uu, d.X_uu, damping, "kg/m", "quadratic surge damping X_|u|u");
  s.number("Y_v", p.Y_v, d.Y_v, damping, "kg/s", "linear sway damping");
  s.number("Y_vv", p.Y_vv, d.Y_vv, damping, "kg/m", "quadratic sway damping Y_|v|v");
  s.number("N_r", p.N_r, d.N_r, damping, "kg m/s", "linear yaw damping");
  s.number("N_rr", p.N_rr, d.N_rr, damping, "kg m", "quadratic yaw damping N_|r|r");
  s.number("k0", p.k0, d.k0, gain, "N/%", "surge force per surge demand");
  s.number("k1", p.k1, d.k1, gain, "N/%^2", "surge force per |x_d| x_d");
  s.number("k2", p.k2, d.k2, gain, "N/%", "sway force per sway demand");
  s.number("k3", p.k3, d.k3, gain, "N/%^2", "sway force per |y_d| y_d");
  s.number("k4", p.k4, d.k4, gain, "N/%", "sway force per yaw demand");
  s.number("k5", p.k5, d.k5, gain, "N m/%", "yaw moment per yaw demand");
  s.number("k6", p.k6, d.k6, gain, "N m/%^2", "yaw moment per |n_d| n_d");
  s.number("k7_pos", p.k7_pos, d.k7_pos, gain, "N m/%", "yaw moment per surge demand, x_d >= 0");
  s.number("k7_neg", p.k7_neg, d.k7_neg, gain, "N m/%", "yaw moment per surge demand, x_d < 0");
  s.number("k8", p.k8, d.k8, gain, "N m/%", "yaw moment per sway demand");
  s.number("k9", p.k9, d.k9, {0.1, 10.0}, "-", "forward thrust factor on x_d >= 0");
}

void declare(config::Schema& s, StingerParams& p) {
  // The thesis gives no geometry: the hull is 10.5 m (section 2.1) and the Stinger reaches
  // past the stern. The default puts the tip 7 m astern of the origin on the centre line.
  s.number("tip_offset_x_m", p.tip_offset_x_m, -7.0, {-30.0, 0.0}, "m",
           "Stinger tip in BODY x from the USV origin (negative: astern)");
  s.number("tip_offset_y_m", p.tip_offset_y_m, 0.0, {-3.0, 3.0}, "m",
           "Stinger tip in BODY y from the USV origin (positive: starboard)");
  s.number("lowering_duration_s", p.lowering_duration_s, 8.0, {0.0, 120.0}, "s",
           "time from raised to submerged");
  s.number("raising_duration_s", p.raising_duration_s, 8.0, {0.0, 120.0}, "s",
           "time from submerged to raised");
}

void declare(config::Schema& s, VesselParams& p) {
  s.group("raised", "model with the Stinger raised (thesis table 2.3, eq. 2.3)",
          [&](config::Schema& g) { declare(g, p.raised, raised_stinger_table_2_3()); });
  s.group("submerged", "model with the Stinger submerged (thesis table 2.2, eq. 2.2)",
          [&](config::Schema& g) { declare(g, p.submerged, submerged_stinger_table_2_2()); });
  s.group("stinger", p.stinger, "Stinger geometry and timing");
}

VesselParams load_vessel(const std::string& path) {
  return config::load_params<VesselParams>(path);
}

HydroModel::HydroModel(const HydroParams& params) : params_(params) {
  const double m = params.m;
  mass_ << m, 0.0, 0.0, 0.0, m, m * params.x_g, 0.0, m * params.x_g, params.I_z;
  mass_inverse_ = mass_.inverse();
}

Matrix3 HydroModel::thrust_jacobian(const Vector3& demand_pct) const {
  const HydroParams& p = params_;
  const double x_raw = demand_pct.x();
  const double scale = x_raw >= 0.0 ? p.k9 : 1.0;
  const double x = scale * x_raw;
  const double k7 = x_raw >= 0.0 ? p.k7_pos : p.k7_neg;
  const double y = demand_pct.y();
  const double n = demand_pct.z();
  Matrix3 jacobian;
  jacobian << scale * (p.k0 + 2.0 * p.k1 * std::abs(x)), 0.0, 0.0,  //
      0.0, p.k2 + 2.0 * p.k3 * std::abs(y), p.k4,                   //
      scale * k7, p.k8, p.k5 + 2.0 * p.k6 * std::abs(n);
  return jacobian;
}

Vector3 HydroModel::thrust_curvature(const Vector3& demand_pct) const {
  const HydroParams& p = params_;
  auto sign = [](double value) { return value > 0.0 ? 1.0 : value < 0.0 ? -1.0 : 0.0; };
  const double scale = demand_pct.x() >= 0.0 ? p.k9 : 1.0;
  // d2/dd2 (k d + k_q |d| d) = 2 k_q sgn(d); x = scale x_d in eq. 2.2.
  return Vector3(2.0 * p.k1 * scale * scale * sign(demand_pct.x()),
                 2.0 * p.k3 * sign(demand_pct.y()), 2.0 * p.k6 * sign(demand_pct.z()));
}

Matrix3 HydroModel::coriolis_matrix(const Vector3& nu) const {
  const double m = params_.m;
  const double m23 = m * params_.x_g;
  const double u = nu.x();
  const double v = nu.y();
  const double r = nu.z();
  Matrix3 c;
  c << 0.0, 0.0, -m * v - m23 * r,  //
      0.0, 0.0, m * u,              //
      m * v + m23 * r, -m * u, 0.0;
  return c;
}

Matrix3 HydroModel::damping_matrix(const Vector3& nu) const {
  const HydroParams& p = params_;
  Matrix3 d = Matrix3::Zero();
  d(0, 0) = -(p.X_u + p.X_uu * std::abs(nu.x()));
  d(1, 1) = -(p.Y_v + p.Y_vv * std::abs(nu.y()));
  d(2, 2) = -(p.N_r + p.N_rr * std::abs(nu.z()));
  return d;
}

Matrix3 rotation(double psi_rad) {
  const double c = std::cos(psi_rad);
  const double s = std::sin(psi_rad);
  Matrix3 rot;
  rot << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return rot;
}

Vector3 eta_dot(const Vector3& eta, const Vector3& nu) {
  // R(psi) nu of eq. 2.1 written out (the product of rotation() without building it).
  const double c = std::cos(eta.z());
  const double s = std::sin(eta.z());
  return Vector3(c * nu.x() + (-s) * nu.y(), s * nu.x() + c * nu.y(), nu.z());
}

namespace {
HydroParams blend(const HydroParams& a, const HydroParams& b, double w) {
  auto mix = [w](double x, double y) { return (1.0 - w) * x + w * y; };
  HydroParams p{};
  p.m = mix(a.m, b.m);
  p.I_z = mix(a.I_z, b.I_z);
  p.x_g = mix(a.x_g, b.x_g);
  p.X_u = mix(a.X_u, b.X_u);
  p.X_uu = mix(a.X_uu, b.X_uu);
  p.Y_v = mix(a.Y_v, b.Y_v);
  p.Y_vv = mix(a.Y_vv, b.Y_vv);
  p.N_r = mix(a.N_r, b.N_r);
  p.N_rr = mix(a.N_rr, b.N_rr);
  p.k0 = mix(a.k0, b.k0);
  p.k1 = mix(a.k1, b.k1);
  p.k2 = mix(a.k2, b.k2);
  p.k3 = mix(a.k3, b.k3);
  p.k4 = mix(a.k4, b.k4);
  p.k5 = mix(a.k5, b.k5);
  p.k6 = mix(a.k6, b.k6);
  p.k7_pos = mix(a.k7_pos, b.k7_pos);
  p.k7_neg = mix(a.k7_neg, b.k7_neg);
  p.k8 = mix(a.k8, b.k8);
  p.k9 = mix(a.k9, b.k9);
  return p;
}
}  // namespace

Vessel::Vessel(const VesselParams& params)
    : params_(params), raised_(params.raised), submerged_(params.submerged) {}

HydroModel Vessel::at(double submerged_fraction) const {
  if (submerged_fraction <= 0.0) return raised_;
  if (submerged_fraction >= 1.0) return submerged_;
  return HydroModel(blend(params_.raised, params_.submerged, submerged_fraction));
}

}  // namespace usv::model
