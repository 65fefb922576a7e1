#include <gtest/gtest.h>

#include <cmath>

#include "config/schema.hpp"
#include "control/laws.hpp"
#include "control/preset.hpp"
#include "core/angles.hpp"

using namespace usv;
using control::Vector3;
using control::VesselState;

namespace {
VesselState state(double x, double y, double psi, double u, double v, double r) {
  VesselState s;
  s.eta = core::Pose2D{x, y, psi};
  s.nu = Vector3(u, v, r);
  return s;
}
const std::string kPresets = std::string(USV_SOURCE_DIR) + "/config/presets";
}  // namespace

TEST(TransitLaw, Equation24ByHand) {
  control::TransitGains g{200.0, 0.0, 5000.0, 7000.0, 20000.0};  // table 5.2a
  // Waypoint 100 m north, USV heading 0.1 rad, r = 0.01: e_psi = -0.1.
  const Vector3 tau = control::transit_force(g, state(0, 0, 0.1, 2.0, 0.0, 0.01), 100.0, 0.0);
  EXPECT_NEAR(tau.x(), 200.0 * 100.0 - 5000.0 * 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(tau.y(), 0.0);
  EXPECT_NEAR(tau.z(), 20000.0 * -0.01 + 7000.0 * -0.1, 1e-9);
}

TEST(TransitLaw, ThrottleIsNeverNegativeWhileTurning) {
  control::TransitGains g{200.0, 0.0, 5000.0, 7000.0, 20000.0};
  // Waypoint straight astern and close: the heading term dominates, max(0, .) holds at 0.
  const Vector3 tau = control::transit_force(g, state(0, 0, 0.0, 0.0, 0.0, 0.0), -5.0, 0.01);
  EXPECT_DOUBLE_EQ(tau.x(), 0.0);
  EXPECT_GT(std::abs(tau.z()), 20000.0);
}

TEST(ApproachLaw, Equation26BrakesWhileClosingAndIntegrates) {
  control::ApproachGains g{60.0, 10.0, 2000.0, 7000.0, 100.0, 20000.0, 1e6, 1e6};
  control::ApproachController c(g);
  // First call: no previous distance, sgn term 0. Target 20 m north, heading north.
  const Vector3 first = c.force(state(0, 0, 0, 1.0, 0.0, 0.0), 20.0, 0.0, 0.1);
  EXPECT_NEAR(first.x(), 60.0 * 20.0 + 10.0 * (0.1 * 20.0), 1e-9);
  // Second call 1 m closer at u = 1, v = 0.5: D term -K_d |[u, v]|.
  const Vector3 second = c.force(state(1, 0, 0, 1.0, 0.5, 0.02), 20.0, 0.0, 0.1);
  const double integral = 0.1 * 20.0 + 0.1 * 19.0;
  EXPECT_NEAR(second.x(), -2000.0 * std::hypot(1.0, 0.5) + 60.0 * 19.0 + 10.0 * integral, 1e-9);
  EXPECT_NEAR(second.z(), 20000.0 * -0.02, 1e-9);
  c.reset();
  EXPECT_DOUBLE_EQ(c.distance_integral_m_s(), 0.0);
}

TEST(ApproachLaw, IntegratorSaturates) {
  control::ApproachGains g{60.0, 10.0, 2000.0, 7000.0, 0.0, 20000.0, 5.0, 0.5};
  control::ApproachController c(g);
  for (int i = 0; i < 1000; ++i) c.force(state(0, 0, 0, 0, 0, 0), 50.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(c.distance_integral_m_s(), 5.0);
}

TEST(AlignLaw, Equation27UsesBodyFrameErrors) {
  control::AlignGains g{300.0, 1000.0, 300.0, 1000.0, 5000.0, 30000.0};  // table 5.2c
  // USV heading east (pi/2) at the origin, target 2 m north: 2 m to port in BODY (y = -2).
  const core::Pose2D target{2.0, 0.0, core::kPi / 2 + 0.02};
  const Vector3 tau =
      control::align_force(g, state(0, 0, core::kPi / 2, 0.1, -0.05, 0.001), target);
  EXPECT_NEAR(tau.x(), -1000.0 * 0.1 + 300.0 * 0.0, 1e-9);
  EXPECT_NEAR(tau.y(), -1000.0 * -0.05 + 300.0 * -2.0, 1e-9);
  EXPECT_NEAR(tau.z(), 30000.0 * -0.001 + 5000.0 * 0.02, 1e-9);
}

TEST(RecoveryLaw, PiSurgeSpeedAndPdHeadingOfEquation44) {
  control::RecoveryGains g{2000.0, 100.0, 6000.0, 30000.0, -1.5, 10.0};  // table 5.2d
  control::SurgeSpeedPi pi(g);
  EXPECT_NEAR(pi.force(-1.5, -1.0, 0.1), 2000.0 * -0.5 + 100.0 * (0.1 * -0.5), 1e-9);
  EXPECT_NEAR(pi.force(-1.5, -1.0, 0.1), 2000.0 * -0.5 + 100.0 * (0.2 * -0.5), 1e-9);
  // NED sign convention of psi_ref_dot and r (the section 5.1.2 slip).
  EXPECT_NEAR(control::heading_pd_moment(6000.0, 30000.0, 0.1, 0.01, 0.05, 0.02),
              6000.0 * 0.05 + 30000.0 * (0.01 - 0.02), 1e-9);
  // The error is wrapped: reference just across +-pi.
  EXPECT_NEAR(control::heading_pd_moment(1.0, 0.0, core::kPi - 0.01, 0.0, -core::kPi + 0.01, 0.0),
              -0.02, 1e-9);
}

TEST(RecoveryLaw, SpeedIntegratorSaturatesAndResets) {
  control::RecoveryGains g{2000.0, 100.0, 6000.0, 30000.0, -1.5, 2.0};
  control::SurgeSpeedPi pi(g);
  for (int i = 0; i < 1000; ++i) pi.force(-1.5, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pi.integral_m(), -2.0);
  pi.reset();
  EXPECT_DOUBLE_EQ(pi.integral_m(), 0.0);
}

TEST(SlidingMode, Equation48ByHand) {
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  control::SmcGains g{2.0, 0.0, 8.0, 3.0, 0.5, 1.0};  // table 4.2
  control::HeadingSmc smc(g);
  const VesselState s = state(0, 0, 0.0, -1.0, 0.1, 0.02);
  const double psi_ref = 0.1, psi_ref_dot = 0.0;
  const double moment = smc.moment(model, psi_ref, psi_ref_dot, s, 0.1);
  // By hand: e = 0.1, e_dot = -0.02, sigma = 2*0.1 + 8*(-0.02) = 0.04.
  const double e = 0.1, e_dot = -0.02, sigma = 2.0 * e + 8.0 * e_dot;
  const Vector3 hydro = model.coriolis_matrix(s.nu) * s.nu + model.damping_matrix(s.nu) * s.nu;
  const double f_psi = -(model.mass_inverse() * hydro).z();
  const double b_psi = model.mass_inverse()(2, 2);
  EXPECT_NEAR(smc.sigma(), sigma, 1e-12);
  EXPECT_NEAR(moment, (2.0 * e_dot - 8.0 * f_psi + 3.0 * std::tanh(sigma / 0.5)) / (8.0 * b_psi),
              1e-6);
}

TEST(SlidingMode, SaturatesTowardTheErrorForLargeErrors) {
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  control::HeadingSmc smc(control::SmcGains{2.0, 0.0, 8.0, 3.0, 0.5, 1.0});
  EXPECT_GT(smc.moment(model, 1.0, 0.0, state(0, 0, 0, 0, 0, 0), 0.1), 0.0);
  EXPECT_LT(smc.moment(model, -1.0, 0.0, state(0, 0, 0, 0, 0, 0), 0.1), 0.0);
}

TEST(Presets, DefaultIsTable52AndFilesLoadByName) {
  const auto defaults = config::default_params<control::ControlPreset>();
  EXPECT_DOUBLE_EQ(defaults.recovery.K_p_psi, 6000.0);
  EXPECT_DOUBLE_EQ(defaults.recovery.K_d_psi, 30000.0);
  EXPECT_DOUBLE_EQ(defaults.align.K_p_v, 300.0);
  EXPECT_DOUBLE_EQ(defaults.recovery_limits.surge_pct, 80.0);
  const auto t41 = control::load_preset(kPresets, "table_4_1");
  EXPECT_DOUBLE_EQ(t41.recovery.u_ref_m_s, -1.0);
  EXPECT_DOUBLE_EQ(t41.ilos.kappa, 0.0);
  EXPECT_DOUBLE_EQ(t41.rv_distance_m, 30.0);
  const auto t42 = control::load_preset(kPresets, "table_4_2");
  EXPECT_EQ(t42.recovery_heading_law, "smc");
  EXPECT_DOUBLE_EQ(t42.smc.K_d, 8.0);
  const auto t51 = control::load_preset(kPresets, "table_5_1");
  EXPECT_DOUBLE_EQ(t51.approach.K_i_psi, 5000.0);
  for (const char* name : {"table_2_4_2_5", "table_5_2", "smc_final", "improved"}) {
    EXPECT_EQ(control::load_preset(kPresets, name).name, name);
  }
  EXPECT_THROW(control::load_preset(kPresets, "no_such_preset"), config::ConfigError);
}
