#pragma once
// Gain presets: one struct holds every gain and bound of one control system of the thesis,
// so that a whole system is selectable by name (config/presets/<name>.yaml). The declared
// defaults are table 5.2, the final system; the other files override what their tables change.
//
//   table_2_4_2_5 : sections 2.5 and 3 (tables 2.4/2.5, heading gains re-tuned in 3.2.4),
//                   recovery by table 4.1, LOS Delta 5 m, RV 30 m, bounds [-60, 60]/[-30, 30]
//   table_4_1     : control system 1 (section 4.2): PD heading in recovery, u_ref -1 m/s
//   table_4_2     : control system 2 (section 4.3): sliding-mode heading in recovery
//   table_5_1     : further development (section 5.2): ILOS, RV 60 m, u_ref -1.5, [-80, 80]
//   table_5_2     : the final system (section 5.3), the default
//   smc_final     : table 5.2 with the sliding-mode heading of table 4.2 in recovery
//   improved      : table 5.2 + tip steering, crab compensation, RV line, align integrals
#include <string>

#include "config/schema.hpp"
#include "control/types.hpp"
#include "guidance/guidance.hpp"

namespace usv::control {

/// eq. 2.4, start of the initial phase (tables 2.4, 5.1a, 5.2a).
struct TransitGains {
  double K_p_u;     // surge per metre of distance [N/m]
  double K_d_u;     // surge damping on u [N s/m] (added in table 5.1a)
  double K_p_epsi;  // surge reduction per rad of heading error [N/rad]
  double K_p_psi;   // yaw per rad of heading error [N m/rad]
  double K_d_psi;   // yaw per rad/s of heading error rate [N m s/rad]
};

/// eq. 2.6, reaching the RV point (tables 2.5 left, 5.1b, 5.2b, with the integrals of 5.1b).
struct ApproachGains {
  double K_p_u;
  double K_i_u;  // on the integral of the distance [N/(m s)]
  double K_d_u;
  double K_p_psi;
  double K_i_psi;  // on the integral of the heading error [N m/(rad s)]
  double K_d_psi;
  double integral_limit_u_m_s;      // saturation of the distance integral [m s]
  double integral_limit_psi_rad_s;  // saturation of the heading-error integral [rad s]
};

/// eq. 2.7, alignment in 3 DOF (tables 2.5 right, 5.1c, 5.2c).
struct AlignGains {
  double K_p_u, K_d_u;  // surge on BODY x position error [N/m], on u [N s/m]
  double K_p_v, K_d_v;  // sway on BODY y position error, on v
  double K_p_psi, K_d_psi;
  // Beyond the thesis: integral terms against a steady side force (0 in the thesis's tables).
  double K_i_u = 0.0, K_i_v = 0.0;  // [N/(m s)]
  double K_i_psi = 0.0;             // [N m/(rad s)]
  double integral_limit_m_s = 20.0;
  double integral_limit_rad_s = 0.5;
};

/// eq. 4.4, recovery: PI surge speed, PD heading (tables 4.1, 5.1d, 5.2d).
struct RecoveryGains {
  double K_p_u;  // [N s/m]
  double K_i_u;  // [N/m]
  double K_p_psi;
  double K_d_psi;
  double u_ref_m_s;           // surge speed reference (-1 m/s in 4.4, -1.5 in 5.2)
  double integral_limit_u_m;  // saturation of the speed-error integral [m]
  // Improvement: allocate in 3 DOF with Y = 0, so that sway demands cancel the sway force the
  // yaw demand makes (k4 n_d of eq. 2.2: up to 340 N at 80 %, as much as the waves).
  bool cancel_sway = false;
};

/// eq. 4.5-4.9 with tanh, the sliding-mode heading controller of control system 2 (table 4.2).
struct SmcGains {
  double K_p, K_i, K_d;  // sliding variable sigma = K_p e + K_i int e + K_d e_dot
  double K_sigma;        // switching gain (must exceed K_d d_max, eq. 4.9)
  double phi;            // tanh boundary layer width
  double integral_limit_rad_s;
};

/// Recovery-run guidance choices that differ between presets.
struct RecoveryGuidance {
  double pp_switch_m = 10.0;  // ILOS -> pure pursuit when the tip is this close (4.2.1); 0: never
  bool steer_tip = false;     // improvement: guide the Stinger tip, not the USV origin (6.3)
  bool rv_line = false;       // improvement: align anywhere on the RV line (section 6.3)
  bool crab_compensation = false;  // improvement: heading = course - measured sideslip (3.4.4)
  double sideslip_time_constant_s = 4.0;  // low-pass on the sideslip (averages out waves)
};

struct ControlPreset {
  std::string name;
  TransitGains transit{};
  ApproachGains approach{};
  AlignGains align{};
  RecoveryGains recovery{};
  SmcGains smc{};
  std::string recovery_heading_law;  // "pd" (eq. 4.4) or "smc" (eq. 4.8)
  DemandLimits transit_limits;       // far from the AUV (WP 1-2: unconstrained)
  DemandLimits near_limits;          // approach, alignment, Stinger lowering
  DemandLimits recovery_limits;      // recovery run and confirmation
  DemandLimits final_limits;         // recovery run with the tip within final_approach_m
  double final_approach_m = 0.0;     // 0: recovery_limits to contact (the thesis)
  double rv_distance_m = 60.0;       // RV point in front of the AUV (30 m before 5.2)
  guidance::IlosParams ilos;         // kappa 0 gives plain LOS (eq. 4.3)
  RecoveryGuidance guidance;
};

/// Declares every field; the defaults are table 5.2, the final system.
void declare(config::Schema& schema, ControlPreset& preset);

/// Loads `<presets_dir>/<name>.yaml` over the table 5.2 defaults; throws config::ConfigError.
ControlPreset load_preset(const std::string& presets_dir, const std::string& name);

}  // namespace usv::control
