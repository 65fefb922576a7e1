#include "control/preset.hpp"

#include <fstream>

namespace usv::control {
namespace {

void declare_limits(config::Schema& s, DemandLimits& l, double surge, double sway, double yaw) {
  const config::Range pct{0.0, 100.0};
  s.number("surge_pct", l.surge_pct, surge, pct, "%", "bound on |surge demand|");
  s.number("sway_pct", l.sway_pct, sway, pct, "%", "bound on |sway demand|");
  s.number("yaw_pct", l.yaw_pct, yaw, pct, "%", "bound on |yaw demand|");
  s.number("surge_forward_pct", l.surge_forward_pct, -1.0, {-1.0, 100.0}, "%",
           "bound on forward surge when it differs from surge_pct (-1: the same)");
}

const config::Range kGain{0.0, 1e7};

}  // namespace

void declare(config::Schema& s, ControlPreset& p) {
  s.text("name", p.name, "table_5_2", {}, "preset name (the file's stem)");
  s.group("transit", "eq. 2.4, start of the initial phase (table 5.2a)", [&](config::Schema& g) {
    g.number("K_p_u", p.transit.K_p_u, 200.0, kGain, "N/m", "surge per metre to the waypoint");
    g.number("K_d_u", p.transit.K_d_u, 0.0, kGain, "N s/m", "surge damping on u (table 5.1a)");
    g.number("K_p_epsi", p.transit.K_p_epsi, 5000.0, kGain, "N/rad",
             "surge reduction per rad of heading error");
    g.number("K_p_psi", p.transit.K_p_psi, 7000.0, kGain, "N m/rad", "heading P gain");
    g.number("K_d_psi", p.transit.K_d_psi, 20000.0, kGain, "N m s/rad", "heading D gain");
  });
  s.group("approach", "eq. 2.6, reaching the RV point (table 5.2b)", [&](config::Schema& g) {
    g.number("K_p_u", p.approach.K_p_u, 60.0, kGain, "N/m", "surge per metre to the RV point");
    g.number("K_i_u", p.approach.K_i_u, 10.0, kGain, "N/(m s)", "surge on the distance integral");
    g.number("K_d_u", p.approach.K_d_u, 2000.0, kGain, "N s/m", "surge on the closing speed");
    g.number("K_p_psi", p.approach.K_p_psi, 7000.0, kGain, "N m/rad", "heading P gain");
    g.number("K_i_psi", p.approach.K_i_psi, 0.0, kGain, "N m/(rad s)", "heading I gain (5.1b)");
    g.number("K_d_psi", p.approach.K_d_psi, 20000.0, kGain, "N m s/rad", "heading D gain");
    g.number("integral_limit_u_m_s", p.approach.integral_limit_u_m_s, 60.0, {0.0, 1e6}, "m s",
             "saturation of the distance integral");
    g.number("integral_limit_psi_rad_s", p.approach.integral_limit_psi_rad_s, 0.5, {0.0, 1e3},
             "rad s", "saturation of the heading-error integral");
  });
  s.group("align", "eq. 2.7, 3-DOF alignment (table 5.2c)", [&](config::Schema& g) {
    g.number("K_p_u", p.align.K_p_u, 300.0, kGain, "N/m", "surge on BODY x error");
    g.number("K_d_u", p.align.K_d_u, 1000.0, kGain, "N s/m", "surge damping on u");
    g.number("K_p_v", p.align.K_p_v, 300.0, kGain, "N/m", "sway on BODY y error");
    g.number("K_d_v", p.align.K_d_v, 1000.0, kGain, "N s/m", "sway damping on v");
    g.number("K_p_psi", p.align.K_p_psi, 5000.0, kGain, "N m/rad", "heading P gain");
    g.number("K_d_psi", p.align.K_d_psi, 30000.0, kGain, "N m s/rad", "heading D gain");
    g.number("K_i_u", p.align.K_i_u, 0.0, kGain, "N/(m s)", "surge I gain (beyond the thesis)");
    g.number("K_i_v", p.align.K_i_v, 0.0, kGain, "N/(m s)", "sway I gain (beyond the thesis)");
    g.number("K_i_psi", p.align.K_i_psi, 0.0, kGain, "N m/(rad s)",
             "heading I gain (beyond the thesis)");
    g.number("integral_limit_m_s", p.align.integral_limit_m_s, 20.0, {0.0, 1e4}, "m s",
             "saturation of the position-error integrals");
    g.number("integral_limit_rad_s", p.align.integral_limit_rad_s, 0.5, {0.0, 1e3}, "rad s",
             "saturation of the heading-error integral");
  });
  s.group("recovery", "eq. 4.4, recovery run (table 5.2d)", [&](config::Schema& g) {
    g.number("K_p_u", p.recovery.K_p_u, 2000.0, kGain, "N s/m", "surge speed P gain");
    g.number("K_i_u", p.recovery.K_i_u, 100.0, kGain, "N/m", "surge speed I gain");
    g.number("K_p_psi", p.recovery.K_p_psi, 6000.0, kGain, "N m/rad", "heading P gain");
    g.number("K_d_psi", p.recovery.K_d_psi, 30000.0, kGain, "N m s/rad", "heading D gain");
    g.number("u_ref_m_s", p.recovery.u_ref_m_s, -1.5, {-3.0, 0.0}, "m/s",
             "surge speed reference while reversing (section 5.2)");
    g.flag("cancel_sway", p.recovery.cancel_sway, false,
           "allocate the recovery run in 3 DOF with zero sway force (cancels k4 n_d)");
    g.number("integral_limit_u_m", p.recovery.integral_limit_u_m, 10.0, {0.0, 1e4}, "m",
             "saturation of the speed-error integral");
  });
  s.group("smc", "eq. 4.5-4.9, sliding-mode heading (table 4.2)", [&](config::Schema& g) {
    g.number("K_p", p.smc.K_p, 2.0, kGain, "1/s", "sliding variable: heading error");
    g.number("K_i", p.smc.K_i, 0.0, kGain, "1/s^2", "sliding variable: error integral");
    g.number("K_d", p.smc.K_d, 8.0, kGain, "-", "sliding variable: error rate");
    g.number("K_sigma", p.smc.K_sigma, 3.0, kGain, "rad/s^2", "switching gain");
    g.number("phi", p.smc.phi, 0.5, {1e-6, 1e3}, "rad/s", "tanh boundary layer width");
    g.number("integral_limit_rad_s", p.smc.integral_limit_rad_s, 0.5, {0.0, 1e3}, "rad s",
             "saturation of the heading-error integral");
  });
  s.text("recovery_heading_law", p.recovery_heading_law, "pd", {"pd", "smc"},
         "heading law in the recovery run: PD of eq. 4.4 or SMC of eq. 4.8");
  s.group("transit_limits", "demand bounds far from the AUV",
          [&](config::Schema& g) { declare_limits(g, p.transit_limits, 80.0, 80.0, 80.0); });
  s.group("near_limits", "demand bounds for approach, alignment, lowering",
          [&](config::Schema& g) { declare_limits(g, p.near_limits, 80.0, 80.0, 80.0); });
  s.group("recovery_limits", "demand bounds for the recovery run and confirmation",
          [&](config::Schema& g) { declare_limits(g, p.recovery_limits, 80.0, 80.0, 80.0); });
  s.group("final_limits", "demand bounds for the last metres of the recovery run",
          [&](config::Schema& g) { declare_limits(g, p.final_limits, 60.0, 30.0, 50.0); });
  s.number("final_approach_m", p.final_approach_m, 0.0, {0.0, 100.0}, "m",
           "tip distance to the AUV inside which final_limits apply (0: never); the defaults "
           "keep the jets at idle (2.1.2), so their wash cannot push the AUV away");
  s.number("rv_distance_m", p.rv_distance_m, 60.0, {5.0, 500.0}, "m",
           "RV point distance in front of the AUV nose (section 5.2)");
  s.group("ilos", p.ilos, "recovery-run guidance, eq. 5.2 (kappa 0: plain LOS eq. 4.3)");
  s.group("guidance", "recovery-run guidance point and switch", [&](config::Schema& g) {
    g.number("pp_switch_m", p.guidance.pp_switch_m, 10.0, {0.0, 100.0}, "m",
             "ILOS -> pure pursuit when the tip is this close to the AUV (4.2.1); 0: never");
    g.flag("steer_tip", p.guidance.steer_tip, false,
           "guide the Stinger tip instead of the USV origin (section 6.3, hand position)");
    g.flag("rv_line", p.guidance.rv_line, false,
           "approach and align anywhere on the RV line instead of at the RV point (6.3)");
    g.flag("crab_compensation", p.guidance.crab_compensation, false,
           "steer the course: heading reference = guidance course - measured sideslip (the "
           "crab-angle compensation section 3.4.4 names; the side force's drift is fed forward)");
    g.number("sideslip_time_constant_s", p.guidance.sideslip_time_constant_s, 4.0, {0.0, 60.0}, "s",
             "low-pass on the measured sideslip");
  });
}

ControlPreset load_preset(const std::string& presets_dir, const std::string& name) {
  const std::string path = presets_dir + "/" + name + ".yaml";
  if (!std::ifstream(path).good()) {
    throw config::ConfigError("preset '" + name + "': no file " + path);
  }
  ControlPreset preset = config::load_params<ControlPreset>(path);
  preset.name = name;
  return preset;
}

}  // namespace usv::control
