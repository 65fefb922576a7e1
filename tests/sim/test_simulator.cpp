#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "sim/simulator.hpp"

using usv::model::Vector3;
using usv::sim::SimParams;
using usv::sim::Simulator;
using usv::sim::StingerCommand;
using usv::sim::StingerState;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";

usv::model::VesselParams vessel() { return usv::model::load_vessel(kVesselFile); }

// A demand sequence that exercises all three axes, both signs and the Stinger.
Vector3 demand_at(int tick) {
  const double t = 0.1 * tick;
  return Vector3(80.0 * std::sin(0.05 * t), 40.0 * std::sin(0.11 * t + 1.0),
                 70.0 * std::sin(0.07 * t + 2.0));
}
StingerCommand command_at(int tick) {
  if (tick == 300) return StingerCommand::kLower;
  if (tick == 900) return StingerCommand::kRaise;
  return StingerCommand::kNone;
}
}  // namespace

TEST(Simulator, ConstantWorldForceAlongBodyXSettlesAtThesisSurgeSpeed) {
  // Section 3.4.2: F = 100 N along BODY x on the raised model gives 0.41 m/s surge; along
  // BODY y 0.06 m/s sway. Eq. 3.8 with alpha = psi puts the force along x, alpha = psi + 90
  // deg along y. Heading held at 0 (no yaw moment from eq. 3.8).
  SimParams params;
  params.world_force.enabled = true;
  params.world_force.force_N = 100.0;
  params.world_force.direction_deg = 0.0;
  Simulator surge(vessel(), params, 1);
  for (int i = 0; i < 3000; ++i) surge.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_NEAR(surge.usv_nu().x(), 0.41, 0.005);
  EXPECT_NEAR(surge.usv_nu().y(), 0.0, 1e-9);

  params.world_force.direction_deg = 90.0;
  Simulator sway(vessel(), params, 1);
  for (int i = 0; i < 3000; ++i) sway.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_NEAR(sway.usv_nu().y(), 0.06, 0.005);
  EXPECT_NEAR(sway.usv_nu().x(), 0.0, 0.005);
}

TEST(Simulator, AllEffectsOffIsTheBareModelIntegratedByHandToRounding) {
  // Reference: RK4 at 0.01 s on eq. 2.1 with the table 2.3 model, demand held per 0.1 s,
  // R(psi) of every stage from std::sin / std::cos. The simulator turns the step's sin/cos
  // by each stage's heading change instead (core::sincos_add), which differs by rounding
  // only: over 6000 steps the poses agree to 1e-12 (the velocities do not depend on R(psi)).
  double worst_eta = 0.0, worst_nu = 0.0;
  const auto vp = vessel();
  const usv::model::HydroModel raised(vp.raised);
  Vector3 eta(10.0, -5.0, 0.3);
  Vector3 nu(0.5, 0.0, 0.01);
  SimParams params;
  params.internal_step_s = 0.01;
  Simulator sim(vp, params, 7);
  sim.reset(eta, nu, usv::core::Pose2D{100.0, 100.0, 0.0});
  for (int tick = 0; tick < 600; ++tick) {
    const Vector3 demand = demand_at(tick);
    sim.step(demand, StingerCommand::kNone);
    const Vector3 force = raised.thrust(demand);
    for (int i = 0; i < 10; ++i) {
      const double h = 0.01;
      auto f_eta = [](const Vector3& e, const Vector3& n) { return usv::model::eta_dot(e, n); };
      auto f_nu = [&](const Vector3& n) { return raised.acceleration(n, force); };
      const Vector3 k1e = f_eta(eta, nu), k1n = f_nu(nu);
      const Vector3 k2e = f_eta(eta + 0.5 * h * k1e, nu + 0.5 * h * k1n);
      const Vector3 k2n = f_nu(nu + 0.5 * h * k1n);
      const Vector3 k3e = f_eta(eta + 0.5 * h * k2e, nu + 0.5 * h * k2n);
      const Vector3 k3n = f_nu(nu + 0.5 * h * k2n);
      const Vector3 k4e = f_eta(eta + h * k3e, nu + h * k3n);
      const Vector3 k4n = f_nu(nu + h * k3n);
      eta += (h / 6.0) * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
      nu += (h / 6.0) * (k1n + 2.0 * k2n + 2.0 * k3n + k4n);
      eta.z() = usv::core::ssa(eta.z());
    }
    worst_eta = std::max(worst_eta, (sim.usv_eta() - eta).cwiseAbs().maxCoeff());
    worst_nu = std::max(worst_nu, (sim.usv_nu() - nu).cwiseAbs().maxCoeff());
    ASSERT_EQ(sim.navigation().nu, sim.usv_nu());
    ASSERT_EQ(sim.active_demand(), demand);
  }
  EXPECT_LT(worst_eta, 1e-12);
  EXPECT_EQ(worst_nu, 0.0);
}

TEST(Simulator, OneStepPerIoPeriodMatchesFineSubstepsBecauseTheForcesAreHeld) {
  // The default physics step is the io period: the demands, the waves and the wind-and-current
  // force (with gusts) are held over each period, so the RK4 step solves a smooth ODE with
  // constant forcing and finer substeps change nothing that matters. 300 s of every axis, both
  // Stinger positions and the blend between them, against 0.001 s substeps.
  SimParams params;
  params.actuator_delay.enabled = true;
  params.actuator_transient.enabled = true;
  params.waves.enabled = true;
  params.world_force.enabled = true;
  params.world_force.gusts = true;
  params.stinger_asymmetry.enabled = true;
  ASSERT_DOUBLE_EQ(params.internal_step_s, params.io_period_s);
  SimParams fine = params;
  fine.internal_step_s = 0.001;
  const auto vp = vessel();
  Simulator coarse_sim(vp, params, 3), fine_sim(vp, fine, 3);
  ASSERT_EQ(coarse_sim.internal_steps_per_io(), 1);
  ASSERT_EQ(fine_sim.internal_steps_per_io(), 100);
  double worst_position = 0.0, worst_heading = 0.0, worst_velocity = 0.0, travelled = 0.0;
  for (int tick = 0; tick < 3000; ++tick) {
    const Vector3 before = coarse_sim.usv_eta();
    coarse_sim.step(demand_at(tick), command_at(tick));
    fine_sim.step(demand_at(tick), command_at(tick));
    const Vector3 a = coarse_sim.usv_eta(), b = fine_sim.usv_eta();
    travelled += std::hypot(a.x() - before.x(), a.y() - before.y());
    worst_position = std::max(worst_position, std::hypot(a.x() - b.x(), a.y() - b.y()));
    worst_heading = std::max(worst_heading, std::abs(usv::core::ssa(a.z() - b.z())));
    worst_velocity =
        std::max(worst_velocity, (coarse_sim.usv_nu() - fine_sim.usv_nu()).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(travelled, 100.0);  // the run manoeuvres: the comparison is not of a resting hull
  std::printf("worst over 300 s: position %.2e m, heading %.2e rad, velocity %.2e\n",
              worst_position, worst_heading, worst_velocity);
  EXPECT_LT(worst_position, 1e-4) << "m";
  EXPECT_LT(worst_heading, 1e-6) << "rad";
  EXPECT_LT(worst_velocity, 1e-6) << "m/s, rad/s";
}

TEST(Simulator, DisabledEffectsWithAnyParametersAndSeedGiveTheBareModel) {
  SimParams odd;  // every effect off, but with non-default parameters
  odd.actuator_delay.delay_s = 1.3;
  odd.actuator_transient.rpm_time_constant_s = 0.5;
  odd.measurement_noise.white_std = {1.0, 1.0, 1.0};
  odd.waves.gain = {5000.0, 5000.0, 5000.0};
  odd.world_force.force_N = 900.0;
  odd.world_force.gusts = true;
  odd.current.speed_ms = 1.0;
  odd.stinger_asymmetry.yaw_moment_per_neg_surge = 40.0;
  odd.stinger_asymmetry.when_raised = true;
  odd.inertia_mismatch.iz_scale = 3.0;
  odd.inertia_mismatch.m_scale = 0.5;
  Simulator bare(vessel(), SimParams{}, 1);
  Simulator other(vessel(), odd, 99);
  for (int tick = 0; tick < 1500; ++tick) {
    bare.step(demand_at(tick), command_at(tick));
    other.step(demand_at(tick), command_at(tick));
    ASSERT_EQ(bare.usv_eta(), other.usv_eta());
    ASSERT_EQ(bare.navigation().nu, other.navigation().nu);
  }
}

TEST(Simulator, StingerLowersOverItsDurationAndSelectsTheSubmergedModel) {
  auto vp = vessel();
  vp.stinger.lowering_duration_s = 2.0;
  vp.stinger.raising_duration_s = 1.0;
  Simulator sim(vp, SimParams{}, 1);
  EXPECT_EQ(sim.stinger_state(), StingerState::kRaised);
  sim.step(Vector3::Zero(), StingerCommand::kLower);
  EXPECT_EQ(sim.stinger_state(), StingerState::kLowering);
  EXPECT_NEAR(sim.stinger_fraction(), 0.05, 1e-12);
  for (int i = 0; i < 18; ++i) sim.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_EQ(sim.stinger_state(), StingerState::kLowering);
  sim.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_EQ(sim.stinger_state(), StingerState::kSubmerged);
  EXPECT_EQ(sim.stinger_fraction(), 1.0);
  // Raising reverses from wherever it is; lowering again mid-way resumes from there.
  for (int i = 0; i < 5; ++i) sim.step(Vector3::Zero(), StingerCommand::kRaise);
  EXPECT_EQ(sim.stinger_state(), StingerState::kRaising);
  EXPECT_NEAR(sim.stinger_fraction(), 0.5, 1e-12);
  sim.step(Vector3::Zero(), StingerCommand::kLower);
  EXPECT_EQ(sim.stinger_state(), StingerState::kLowering);
  EXPECT_NEAR(sim.stinger_fraction(), 0.55, 1e-12);
}

TEST(Simulator, SubmergedStingerTurnsSlowerThanRaised) {
  // Section 2.3.1: with the Stinger submerged the yaw inertia and damping grow.
  auto vp = vessel();
  vp.stinger.lowering_duration_s = 0.0;
  Simulator raised(vp, SimParams{}, 1);
  Simulator submerged(vp, SimParams{}, 1);
  submerged.step(Vector3::Zero(), StingerCommand::kLower);
  ASSERT_EQ(submerged.stinger_state(), StingerState::kSubmerged);
  for (int i = 0; i < 50; ++i) {
    raised.step(Vector3(0.0, 0.0, 50.0), StingerCommand::kNone);
    submerged.step(Vector3(0.0, 0.0, 50.0), StingerCommand::kNone);
  }
  EXPECT_GT(raised.usv_nu().z(), 0.0);
  EXPECT_GT(submerged.usv_nu().z(), 0.0);
  EXPECT_LT(submerged.usv_nu().z(), raised.usv_nu().z());
}

TEST(Simulator, TimeAdvancesOneIoPeriodPerStep) {
  Simulator sim(vessel(), SimParams{}, 1);
  EXPECT_EQ(sim.now(), 0);
  for (int i = 0; i < 25; ++i) sim.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_EQ(sim.now(), 25 * usv::core::kControlPeriodNs);
  EXPECT_EQ(sim.navigation().stamp_ns, sim.now());
}

TEST(Simulator, HeadingSineAndCosineAreThoseOfTheCurrentHeadingBitForBit) {
  // usv_heading() serves the lockstep runner's metrics from the simulator's own memo: after
  // every step, and after a reset, it must be exactly std::sin / std::cos of the heading now.
  Simulator sim(vessel(), SimParams{}, 7);
  sim.reset(Vector3(0.0, 0.0, 3.0), Vector3::Zero(), usv::core::Pose2D{20.0, 0.0, 0.0});
  int wraps = 0;
  double previous_psi = sim.usv_eta().z();
  for (int tick = 0; tick < 600; ++tick) {
    const double psi = sim.usv_eta().z();
    if (std::abs(psi - previous_psi) > usv::core::kPi) ++wraps;
    previous_psi = psi;
    const usv::core::SinCos heading = sim.usv_heading();
    ASSERT_EQ(heading.sin, std::sin(psi)) << "tick " << tick;
    ASSERT_EQ(heading.cos, std::cos(psi)) << "tick " << tick;
    sim.step(demand_at(tick), command_at(tick));
  }
  // The demands turn the USV through the +-pi wrap, where the heading jumps by 2 pi.
  EXPECT_GE(wraps, 1);
}

TEST(SimParams, EffectsFilesInTheRepositoryLoad) {
  const auto normal =
      usv::sim::load_sim_params(std::string(USV_SOURCE_DIR) + "/config/effects/thesis_normal.yaml");
  EXPECT_TRUE(normal.actuator_delay.enabled);
  EXPECT_TRUE(normal.waves.enabled);
  EXPECT_FALSE(normal.current.enabled);
  EXPECT_EQ(normal.world_force.direction_deg, 45.0);
  const auto hard =
      usv::sim::load_sim_params(std::string(USV_SOURCE_DIR) + "/config/effects/hard.yaml");
  EXPECT_TRUE(hard.current.enabled);
  EXPECT_TRUE(hard.auv.jet_wash);
}

TEST(SimParams, EffectsFileErrorsNameTheKeyAndValue) {
  SimParams params;
  usv::config::Schema schema;
  declare(schema, params);
  try {
    usv::config::load_text("waves:\n  enabled: true\n  damping: [0.1, 0.1]\n", "fx.yaml", schema);
    FAIL() << "a 2-element damping list was accepted";
  } catch (const usv::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("damping"), std::string::npos) << error.what();
  }
  EXPECT_THROW(usv::config::load_text("wavez:\n  enabled: true\n", "fx.yaml", schema),
               usv::config::ConfigError);
  usv::config::load_text("integration:\n  internal_step_s: 0.03\n", "fx.yaml", schema);
  EXPECT_THROW(Simulator(vessel(), params, 1), usv::config::ConfigError);  // 0.1 / 0.03
}

TEST(Simulator, LoweringStingerBlendsTheModelsContinuously) {
  // While lowering, the model in effect is model::Vessel::at(fraction): one io period of yaw
  // demand from rest gives a yaw rate that falls monotonically from the raised model's value
  // to the submerged model's as the Stinger goes down.
  auto vp = vessel();
  vp.stinger.lowering_duration_s = 1.0;
  auto yaw_rate_after_one_period = [&](int lowering_ticks, bool submerged) {
    Simulator sim(vp, SimParams{}, 1);
    if (submerged) sim.set_stinger(StingerState::kSubmerged);
    for (int k = 0; k < lowering_ticks; ++k) sim.step(Vector3::Zero(), StingerCommand::kLower);
    sim.step(Vector3(0.0, 0.0, 50.0), StingerCommand::kNone);
    return sim.usv_nu().z();
  };
  const double raised = yaw_rate_after_one_period(0, false);
  const double submerged = yaw_rate_after_one_period(0, true);
  ASSERT_GT(raised, submerged);
  double previous = raised;
  for (int ticks = 1; ticks <= 8; ++ticks) {
    const double blended = yaw_rate_after_one_period(ticks, false);
    EXPECT_LT(blended, previous) << ticks;
    EXPECT_GT(blended, submerged) << ticks;
    previous = blended;
  }
}

TEST(SimParams, InconsistentPairsAreRejectedNamingTheKey) {
  SimParams params;
  params.contact.min_closing_speed_ms = 2.5;
  try {
    Simulator sim(vessel(), params, 1);
    FAIL() << "min closing speed above max was accepted";
  } catch (const usv::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("contact.min_closing_speed_ms"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("2.5"), std::string::npos);
  }
}
