#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "core/angles.hpp"
#include "sim/effects.hpp"
#include "sim/jets.hpp"
#include "sim/simulator.hpp"

using usv::model::Vector3;
using usv::sim::SimParams;
using usv::sim::Simulator;
using usv::sim::StingerCommand;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";
usv::model::VesselParams vessel() { return usv::model::load_vessel(kVesselFile); }

SimParams all_effects_on() {
  SimParams p;
  p.actuator_delay.enabled = true;
  p.actuator_transient.enabled = true;
  p.measurement_noise.enabled = true;
  p.waves.enabled = true;
  p.world_force.enabled = true;
  p.world_force.gusts = true;
  p.current.enabled = true;
  p.auv.jet_wash = true;
  p.auv.turn_when_struck = true;
  p.auv_fix.jitter_s = 0.3;
  p.auv_fix.dropout_probability = 0.2;
  p.auv_fix.position_noise_m = 0.1;
  return p;
}

Vector3 demand_at(int tick) {
  const double t = 0.1 * tick;
  return Vector3(90.0 * std::sin(0.05 * t), 40.0 * std::sin(0.11 * t + 1.0),
                 70.0 * std::sin(0.07 * t + 2.0));
}
}  // namespace

// ----- actuator_delay (section 3.1.2) --------------------------------------------------------
TEST(ActuatorDelay, DemandStepReachesTheActuatorExactlyNPlusOneTicksLater) {
  usv::sim::ActuatorDelayParams params;
  params.enabled = true;
  params.delay_s = 0.4;  // N = 4
  usv::sim::ActuatorDelay delay(params, 0.1);
  ASSERT_EQ(delay.delay_ticks(), 4);
  const Vector3 step(50.0, -20.0, 10.0);
  int arrival = -1;
  for (int tick = 0; tick < 20; ++tick) {
    const Vector3 out = delay.push(tick >= 3 ? step : Vector3::Zero());
    if (arrival < 0 && out == step) arrival = tick;
    if (arrival < 0) {
      EXPECT_EQ(out, Vector3::Zero()) << tick;
    }
  }
  EXPECT_EQ(arrival, 3 + 4 + 1);
}

TEST(ActuatorDelay, SimulatorAppliesTheDelayedDemand) {
  SimParams params;
  params.actuator_delay.enabled = true;
  params.actuator_delay.delay_s = 0.7;  // N = 7
  Simulator sim(vessel(), params, 1);
  std::vector<Vector3> sent;
  for (int tick = 0; tick < 40; ++tick) {
    sent.push_back(demand_at(tick + 100));
    sim.step(sent.back(), StingerCommand::kNone);
    const Vector3 expected = tick >= 8 ? sent[static_cast<std::size_t>(tick - 8)] : Vector3::Zero();
    EXPECT_EQ(sim.active_demand(), expected) << tick;
  }
}

// ----- actuator_transient (section 3.2.2, algorithm 1) ---------------------------------------
TEST(ActuatorTransient, SurgeStepZeroToHundredRisesAtMost14Point3PerTick) {
  usv::sim::ActuatorTransientParams params;
  params.enabled = true;
  usv::sim::ActuatorTransient transient(params, 0.1);
  double previous = 0.0;
  double largest_rise = 0.0;
  for (int tick = 0; tick < 100; ++tick) {
    const double active = transient.step(Vector3(100.0, 0.0, 0.0)).x();
    EXPECT_LE(active - previous, 14.3 + 1e-12);
    EXPECT_GE(active, previous);
    largest_rise = std::max(largest_rise, active - previous);
    previous = active;
  }
  EXPECT_NEAR(largest_rise, 14.3, 1e-9);  // eq. 3.3: the limit is reached, not just respected
  EXPECT_NEAR(previous, 100.0, 1e-3);
}

TEST(ActuatorTransient, SmallStepOnlyMovingTheRpmFollowsFirstOrderWithTrpm) {
  // Surge 80 -> 85 lies above the bucket range [-60, 70]: only the RPM moves (T = 0.15 s).
  usv::sim::ActuatorTransientParams params;
  params.enabled = true;
  usv::sim::ActuatorTransient transient(params, 0.1);
  transient.reset(Vector3(80.0, 0.0, 0.0));
  for (int k = 1; k <= 10; ++k) {
    const double active = transient.step(Vector3(85.0, 0.0, 0.0)).x();
    EXPECT_NEAR(active, 85.0 - 5.0 * std::exp(-0.1 * k / 0.15), 1e-9) << k;
  }
}

TEST(ActuatorTransient, SmallStepMovingTheBucketOrNozzleFollowsFirstOrderWithTk) {
  // Surge 0 -> 10 moves the bucket only; yaw 0 -> -10 moves the nozzle only (T = 0.6 s).
  usv::sim::ActuatorTransientParams params;
  params.enabled = true;
  usv::sim::ActuatorTransient transient(params, 0.1);
  for (int k = 1; k <= 20; ++k) {
    const Vector3 active = transient.step(Vector3(10.0, 0.0, -10.0));
    const double response = 1.0 - std::exp(-0.1 * k / 0.6);
    EXPECT_NEAR(active.x(), 10.0 * response, 1e-9) << k;
    EXPECT_NEAR(active.z(), -10.0 * response, 1e-9) << k;
    EXPECT_EQ(active.y(), 0.0);
  }
}

TEST(JetInputs, DemandRangesDecideWhichInputsMove) {
  using usv::sim::moving_inputs;
  EXPECT_TRUE(moving_inputs(0, 80.0, 90.0).only_rpm());    // surge above the bucket range
  EXPECT_TRUE(moving_inputs(0, -70.0, -90.0).only_rpm());  // surge below it
  const auto bucket_only = moving_inputs(0, 0.0, 50.0);
  EXPECT_TRUE(bucket_only.bucket && !bucket_only.rpm && !bucket_only.nozzle);
  const auto surge_full = moving_inputs(0, 0.0, 100.0);
  EXPECT_TRUE(surge_full.bucket && surge_full.rpm);
  const auto sway = moving_inputs(1, 0.0, 35.0);  // above the sway idle range, inside [-30, 40]
  EXPECT_TRUE(sway.rpm && sway.nozzle && sway.bucket);
  EXPECT_TRUE(moving_inputs(1, 45.0, 60.0).only_rpm());
  const auto yaw = moving_inputs(2, 0.0, 40.0);
  EXPECT_TRUE(yaw.nozzle && !yaw.rpm && !yaw.bucket);
  EXPECT_TRUE(moving_inputs(2, 60.0, 80.0).only_rpm());
  EXPECT_FALSE(moving_inputs(2, 30.0, 30.0).rpm);
}

TEST(JetInputs, JetsIdleInsideTheIdleRangesAndSpeedUpOutside) {
  const usv::sim::JetParams params;
  const auto idle = usv::sim::jet_state(Vector3(60.0, 30.0, 0.0), params);
  EXPECT_EQ(idle.rpm[0], 700.0);
  EXPECT_EQ(idle.rpm[1], 700.0);
  EXPECT_EQ(usv::sim::throttle_above_idle(idle, params), 0.0);
  const auto full = usv::sim::jet_state(Vector3(100.0, 0.0, 0.0), params);
  EXPECT_EQ(full.rpm[0], 1925.0);  // section 3.2.2: 0 to 100 surge is 700 to 1925 rpm
  EXPECT_EQ(full.bucket[0], 100.0);
  const auto astern = usv::sim::jet_state(Vector3(-80.0, 0.0, 0.0), params);
  EXPECT_GT(astern.rpm[0], 700.0);
  EXPECT_EQ(astern.bucket[0], -100.0);
  const auto turning = usv::sim::jet_state(Vector3(0.0, 0.0, 25.0), params);
  EXPECT_EQ(turning.rpm[0], 700.0);
  EXPECT_NEAR(turning.nozzle[0], 50.0, 1e-12);
  EXPECT_EQ(turning.nozzle[0], turning.nozzle[1]);
  EXPECT_EQ(turning.bucket[0], 0.0);
  const auto sway = usv::sim::jet_state(Vector3(0.0, 20.0, 0.0), params);
  EXPECT_GT(sway.bucket[0], 0.0);
  EXPECT_LT(sway.bucket[1], 0.0);
}

// ----- measurement_noise (eq. 3.4, table 3.1) -------------------------------------------------
TEST(MeasurementNoise, StandardDeviationsMatchTable3Point1WithZeroMean) {
  usv::sim::MeasurementNoiseParams params;
  params.enabled = true;
  usv::sim::MeasurementNoise noise(params, 42);
  const int n = 100000;
  Vector3 sum = Vector3::Zero();
  Vector3 sum_squares = Vector3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vector3 sample = noise.sample(0.1);
    sum += sample;
    sum_squares += sample.cwiseAbs2();
  }
  const Vector3 mean = sum / n;
  const Vector3 stddev = (sum_squares / n - mean.cwiseAbs2()).cwiseSqrt();
  const double expected[3] = {0.01, 0.01, 0.002};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(stddev[i], expected[i], 0.05 * expected[i]) << i;
    EXPECT_NEAR(mean[i], 0.0, 5.0 * expected[i] / std::sqrt(n)) << i;  // 5 standard errors
  }
}

TEST(MeasurementNoise, OnlyTheVelocitiesAreNoisy) {
  SimParams noisy;
  noisy.measurement_noise.enabled = true;
  Simulator a(vessel(), noisy, 3);
  Simulator bare(vessel(), SimParams{}, 3);
  for (int tick = 0; tick < 200; ++tick) {
    a.step(demand_at(tick), StingerCommand::kNone);
    bare.step(demand_at(tick), StingerCommand::kNone);
  }
  EXPECT_EQ(a.navigation().eta, bare.navigation().eta);  // truth is unaffected, pose exact
  EXPECT_EQ(a.usv_nu(), bare.usv_nu());
  EXPECT_NE(a.navigation().nu, bare.navigation().nu);
}

// ----- waves (eq. 3.5-3.7, table 3.2) ----------------------------------------------------------
TEST(WaveForce, ForceSpectrumPeaksAtTheNaturalFrequency) {
  usv::sim::WaveParams params;
  params.enabled = true;
  params.drift_intensity = {0.0, 0.0, 0.0};  // the spectrum of the second-order process alone
  const double dt = 0.05;
  usv::sim::WaveForce waves(params, dt, 11);
  // Averaged periodograms (Welch without overlap) over 250 segments of 80 s on a 0.02 rad/s
  // grid, then smoothed over 5 grid points (the segment resolution is 0.08 rad/s).
  const int segment = 1600;
  const int segments = 250;
  std::vector<double> omegas;
  for (double w = 0.4; w <= 3.0 + 1e-9; w += 0.02) omegas.push_back(w);
  std::vector<std::vector<double>> raw(3, std::vector<double>(omegas.size(), 0.0));
  std::vector<Vector3> samples(segment);
  for (int s = 0; s < segments; ++s) {
    for (int k = 0; k < segment; ++k) samples[static_cast<std::size_t>(k)] = waves.step();
    for (std::size_t j = 0; j < omegas.size(); ++j) {
      const std::complex<double> rotate = std::polar(1.0, -omegas[j] * dt);
      std::complex<double> phase = 1.0;
      std::complex<double> acc[3];
      for (int k = 0; k < segment; ++k) {
        for (int i = 0; i < 3; ++i) acc[i] += samples[static_cast<std::size_t>(k)][i] * phase;
        phase *= rotate;
      }
      for (int i = 0; i < 3; ++i) raw[static_cast<std::size_t>(i)][j] += std::norm(acc[i]);
    }
  }
  std::vector<std::vector<double>> power(3, std::vector<double>(omegas.size(), 0.0));
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < omegas.size(); ++j) {
      const std::size_t lo = j < 2 ? 0 : j - 2;
      const std::size_t hi = std::min(omegas.size() - 1, j + 2);
      for (std::size_t m = lo; m <= hi; ++m)
        power[i][j] += raw[i][m] / static_cast<double>(hi - lo + 1);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const auto& p = power[static_cast<std::size_t>(i)];
    const std::size_t peak =
        static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
    EXPECT_NEAR(omegas[peak], 1.4, 0.06) << "DOF " << i;
    // Band-pass: well below the peak at low and high frequency.
    EXPECT_LT(p.front(), 0.1 * p[peak]);
    EXPECT_LT(p.back(), 0.1 * p[peak]);
  }
}

TEST(WaveForce, ForceStandardDeviationMatchesTheContinuousModelAtAnyStep) {
  // For h(s) = K s / (s^2 + 2 l w s + w^2) driven by white noise of intensity q the output
  // variance is K^2 q / (4 l w): 1000 sqrt(0.1 / 0.56) = 422.6 N with table 3.2.
  usv::sim::WaveParams params;
  params.enabled = true;
  params.drift_intensity = {0.0, 0.0, 0.0};
  const double expected = 1000.0 * std::sqrt(0.1 / (4.0 * 0.1 * 1.4));
  for (const double dt : {0.01, 0.05}) {
    usv::sim::WaveForce waves(params, dt, 4);
    const int n = static_cast<int>(20000.0 / dt);
    Vector3 sum_squares = Vector3::Zero();
    for (int k = 0; k < n; ++k) sum_squares += waves.step().cwiseAbs2();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::sqrt(sum_squares[i] / n), expected, 0.05 * expected) << dt << " " << i;
    }
  }
}

TEST(WaveForce, ForceIsRotatedFromNedIntoBody) {
  usv::sim::WaveParams params;
  params.enabled = true;
  usv::sim::WaveForce waves(params, 0.01, 5);
  for (int i = 0; i < 100; ++i) waves.step();
  const Vector3 ned = waves.ned_force();
  const Vector3 body = waves.body_force(usv::core::kPi / 2.0);  // heading east
  EXPECT_NEAR(body.x(), ned.y(), 1e-9);   // east force is surge when heading east
  EXPECT_NEAR(body.y(), -ned.x(), 1e-9);  // north force pushes to port
  EXPECT_EQ(body.z(), ned.z());
}

// ----- world_force (eq. 3.8) with gusts ------------------------------------------------------
TEST(WorldForce, PushesTowardItsDirectionClockwiseFromNorth) {
  usv::sim::WorldForceParams params;
  params.enabled = true;
  params.force_N = 100.0;
  params.direction_deg = 90.0;  // pushes toward east
  usv::sim::WorldForce force(params, 0.01, 1);
  const Vector3 heading_north = force.body_force(0.0);
  EXPECT_NEAR(heading_north.x(), 0.0, 1e-9);
  EXPECT_NEAR(heading_north.y(), 100.0, 1e-9);  // east is starboard when heading north
  const Vector3 heading_east = force.body_force(usv::core::kPi / 2.0);
  EXPECT_NEAR(heading_east.x(), 100.0, 1e-9);
  EXPECT_EQ(heading_east.z(), 0.0);
}

TEST(WorldForce, GustsVaryTheMagnitudeWithTheConfiguredStatistics) {
  usv::sim::WorldForceParams params;
  params.enabled = true;
  params.gusts = true;
  params.gust_std_N = 30.0;
  params.gust_time_constant_s = 2.0;
  usv::sim::WorldForce force(params, 0.1, 8);
  double sum = 0.0, sum_squares = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    force.step();
    const double deviation = force.magnitude_N() - params.force_N;
    sum += deviation;
    sum_squares += deviation * deviation;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 2.0);
  EXPECT_NEAR(std::sqrt(sum_squares / n - mean * mean), 30.0, 3.0);
}

// ----- current --------------------------------------------------------------------------------
TEST(Current, UndrivenUsvAndAuvDriftWithTheWater) {
  SimParams params;
  params.current.enabled = true;
  params.current.speed_ms = 0.3;
  params.current.direction_deg = 90.0;  // toward east
  Simulator sim(vessel(), params, 1);
  sim.reset(Vector3(0.0, 0.0, 0.0), Vector3::Zero(), usv::core::Pose2D{-20.0, 0.0, 0.0});
  for (int tick = 0; tick < 3000; ++tick) sim.step(Vector3::Zero(), StingerCommand::kNone);
  // Relative to the water the hull settles at rest: over ground it moves with the current.
  EXPECT_NEAR(sim.usv_nu().y(), 0.3, 0.01);
  EXPECT_NEAR(sim.usv_nu().x(), 0.0, 0.01);
  EXPECT_NEAR(sim.auv_nose().y_m, 0.3 * 300.0, 1e-6);  // the AUV started with the water
  EXPECT_NEAR(sim.auv_nose().x_m, -20.0, 1e-6);
  EXPECT_LT(std::abs(sim.usv_eta().y() - sim.auv_nose().y_m), 3.0);
}

// ----- determinism ----------------------------------------------------------------------------
TEST(Simulator, RunWithEveryEffectIsDeterministicForItsSeedAndSeedsDiffer) {
  auto run = [](std::uint64_t seed) {
    Simulator sim(vessel(), all_effects_on(), seed);
    sim.reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-30.0, 0.0, 0.0});
    std::vector<double> trace;
    int fixes = 0;
    for (int tick = 0; tick < 1200; ++tick) {
      sim.step(demand_at(tick), tick == 200 ? StingerCommand::kLower : StingerCommand::kNone);
      trace.push_back(sim.navigation().nu.x());
      trace.push_back(sim.usv_eta().y());
      if (sim.auv_fix()) {
        ++fixes;
        trace.push_back(sim.auv_fix()->nose.x_m);
      }
    }
    trace.push_back(fixes);
    return trace;
  };
  const auto first = run(17);
  EXPECT_EQ(first, run(17));
  EXPECT_NE(first, run(18));
}

TEST(Simulator, ResetRestartsTheSameRun) {
  Simulator sim(vessel(), all_effects_on(), 5);
  auto run = [&sim]() {
    sim.reset(Vector3(1.0, 2.0, 0.5), Vector3(0.3, 0.0, 0.0), usv::core::Pose2D{-30.0, 0.0, 0.0});
    for (int tick = 0; tick < 500; ++tick) sim.step(demand_at(tick), StingerCommand::kNone);
    return std::make_pair(sim.usv_eta(), sim.navigation().nu);
  };
  const auto first = run();
  EXPECT_EQ(first, run());
}

TEST(AuvFix, FixesComeAtTheConfiguredPeriodAndDropOut) {
  SimParams params;
  params.auv_fix.period_s = 1.0;
  Simulator regular(vessel(), params, 1);
  int fixes = 0;
  for (int tick = 0; tick < 1000; ++tick) {
    regular.step(Vector3::Zero(), StingerCommand::kNone);
    if (regular.auv_fix()) ++fixes;
  }
  EXPECT_EQ(fixes, 100);
  params.auv_fix.dropout_probability = 0.5;
  params.auv_fix.jitter_s = 0.4;
  Simulator lossy(vessel(), params, 1);
  fixes = 0;
  for (int tick = 0; tick < 10000; ++tick) {
    lossy.step(Vector3::Zero(), StingerCommand::kNone);
    if (lossy.auv_fix()) ++fixes;
  }
  EXPECT_GT(fixes, 400);
  EXPECT_LT(fixes, 600);
}

TEST(Simulator, ACopyMidRunContinuesIdentically) {
  Simulator original(vessel(), all_effects_on(), 23);
  for (int tick = 0; tick < 300; ++tick) original.step(demand_at(tick), StingerCommand::kNone);
  Simulator copy = original;
  for (int tick = 300; tick < 600; ++tick) {
    original.step(demand_at(tick), StingerCommand::kNone);
    copy.step(demand_at(tick), StingerCommand::kNone);
  }
  EXPECT_EQ(original.usv_eta(), copy.usv_eta());
  EXPECT_EQ(original.navigation().nu, copy.navigation().nu);
  EXPECT_EQ(original.auv_nose().x_m, copy.auv_nose().x_m);
}

TEST(ActuatorLag, JetsFollowTheActiveDemandAsAFirstOrderResponse) {
  SimParams p;
  p.actuator_lag.enabled = true;
  p.actuator_lag.time_constant_s = 0.5;
  Simulator sim(vessel(), p, 1);
  sim.reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-200.0, 0.0, 0.0});
  for (int tick = 0; tick < 5; ++tick) sim.step(Vector3(50.0, 0.0, 0.0), StingerCommand::kNone);
  // After 0.5 s = one time constant: 50 (1 - e^-1), integrated exactly per internal step.
  EXPECT_NEAR(sim.active_demand().x(), 50.0 * (1.0 - std::exp(-1.0)), 1e-9);
  for (int tick = 0; tick < 50; ++tick) sim.step(Vector3(50.0, 0.0, 0.0), StingerCommand::kNone);
  EXPECT_NEAR(sim.active_demand().x(), 50.0, 1e-3);
}

TEST(ActuatorLag, OffLeavesTheActiveDemandUntouched) {
  SimParams p;
  Simulator sim(vessel(), p, 1);
  sim.reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-200.0, 0.0, 0.0});
  sim.step(Vector3(50.0, -10.0, 20.0), StingerCommand::kNone);
  EXPECT_EQ(sim.active_demand(), Vector3(50.0, -10.0, 20.0));
}

TEST(VelocityBias, AddsAConstantToTheMeasuredVelocitiesOnly) {
  SimParams p;
  p.velocity_bias.enabled = true;
  p.velocity_bias.u_ms = 0.03;
  p.velocity_bias.v_ms = -0.02;
  p.velocity_bias.r_rads = 0.004;
  Simulator biased(vessel(), p, 1);
  Simulator clean(vessel(), SimParams{}, 1);
  for (Simulator* sim : {&biased, &clean}) {
    sim->reset(Vector3::Zero(), Vector3(1.0, 0.0, 0.0), usv::core::Pose2D{-200.0, 0.0, 0.0});
    for (int tick = 0; tick < 30; ++tick) sim->step(demand_at(tick), StingerCommand::kNone);
  }
  EXPECT_EQ(biased.usv_eta(), clean.usv_eta());  // the motion itself is unchanged
  const Vector3 offset = biased.navigation().nu - clean.navigation().nu;
  EXPECT_NEAR(offset.x(), 0.03, 1e-12);
  EXPECT_NEAR(offset.y(), -0.02, 1e-12);
  EXPECT_NEAR(offset.z(), 0.004, 1e-12);
}

TEST(Current, MeasuredThroughTheWaterReportsTheRelativeVelocity) {
  SimParams p;
  p.current.enabled = true;
  p.current.speed_ms = 0.3;
  p.current.direction_deg = 90.0;  // flows east
  p.current.measured_relative = true;
  Simulator sim(vessel(), p, 1);
  // Heading north, drifting east with the water (reset takes the velocity over ground):
  // through the water the USV is at rest, and stays so without demands.
  sim.reset(Vector3::Zero(), Vector3(0.0, 0.3, 0.0), usv::core::Pose2D{-200.0, 0.0, 0.0});
  for (int tick = 0; tick < 20; ++tick) sim.step(Vector3::Zero(), StingerCommand::kNone);
  EXPECT_NEAR(sim.navigation().nu.norm(), 0.0, 1e-9);
  EXPECT_NEAR(sim.usv_nu().y(), 0.3, 1e-9);  // over ground it drifts east at 0.3 m/s
}

namespace {
// Reversing straight (fig. 2.9: pure negative surge demands) for `ticks` io periods.
Vector3 yaw_after_reversing(const SimParams& p, const usv::model::VesselParams& hull,
                            usv::sim::StingerState stinger, int ticks) {
  Simulator sim(hull, p, 1);
  sim.reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-200.0, 0.0, 0.0});
  sim.set_stinger(stinger);
  for (int tick = 0; tick < ticks; ++tick)
    sim.step(Vector3(-80.0, 0.0, 0.0), StingerCommand::kNone);
  return sim.usv_eta();
}
}  // namespace

TEST(StingerAsymmetry, ReversingWithTheStingerSubmergedTurnsToOneSide) {
  SimParams p;
  p.stinger_asymmetry.enabled = true;
  p.stinger_asymmetry.yaw_moment_per_neg_surge = 5.0;  // N m per % reversing
  const auto submerged = usv::sim::StingerState::kSubmerged;
  const auto raised = usv::sim::StingerState::kRaised;
  const double skewed = yaw_after_reversing(p, vessel(), submerged, 200).z();
  const double straight = yaw_after_reversing(SimParams{}, vessel(), submerged, 200).z();
  EXPECT_GT(skewed - straight, 0.05);  // a positive moment turns clockwise (positive yaw)
  // Raised, the asymmetry is off unless flagged for both states.
  EXPECT_EQ(yaw_after_reversing(p, vessel(), raised, 200),
            yaw_after_reversing({}, vessel(), raised, 200));
  p.stinger_asymmetry.when_raised = true;
  EXPECT_GT(yaw_after_reversing(p, vessel(), raised, 200).z() -
                yaw_after_reversing({}, vessel(), raised, 200).z(),
            0.05);
}

TEST(StingerAsymmetry, IsTheK7NegTermOffByTheConfiguredMoment) {
  // Section 2.3.1 / eq. 2.2: the extra moment c max(0, -x_d) is k7_neg -> k7_neg - c.
  SimParams p;
  p.stinger_asymmetry.enabled = true;
  p.stinger_asymmetry.yaw_moment_per_neg_surge = 5.0;
  usv::model::VesselParams changed = vessel();
  changed.submerged.k7_neg -= 5.0;
  const auto submerged = usv::sim::StingerState::kSubmerged;
  const Vector3 a = yaw_after_reversing(p, vessel(), submerged, 300);
  const Vector3 b = yaw_after_reversing(SimParams{}, changed, submerged, 300);
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-9);
  // No effect while going forward.
  EXPECT_EQ(usv::sim::stinger_asymmetry_force(p.stinger_asymmetry, Vector3(60.0, 0.0, 0.0), 1.0),
            Vector3::Zero());
  EXPECT_NEAR(
      usv::sim::stinger_asymmetry_force(p.stinger_asymmetry, Vector3(-60.0, 0.0, 0.0), 0.5).z(),
      0.5 * 5.0 * 60.0, 1e-12);
}

TEST(InertiaMismatch, DoubleYawInertiaHalvesTheFirstYawAcceleration) {
  SimParams p;
  p.inertia_mismatch.enabled = true;
  p.inertia_mismatch.iz_scale = 2.0;
  Simulator heavy(vessel(), p, 1);
  Simulator nominal(vessel(), SimParams{}, 1);
  for (Simulator* sim : {&heavy, &nominal}) {
    sim->reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-200.0, 0.0, 0.0});
    sim->step(Vector3(0.0, 0.0, 60.0), StingerCommand::kNone);
  }
  // From rest the yaw damping is still negligible after 0.1 s: r ~ N t / I_z.
  EXPECT_NEAR(heavy.usv_nu().z() / nominal.usv_nu().z(), 0.5, 0.01);
  // The mass scale slows the surge response the same way.
  p.inertia_mismatch.iz_scale = 1.0;
  p.inertia_mismatch.m_scale = 1.25;
  Simulator massive(vessel(), p, 1);
  Simulator light(vessel(), SimParams{}, 1);
  for (Simulator* sim : {&massive, &light}) {
    sim->reset(Vector3::Zero(), Vector3::Zero(), usv::core::Pose2D{-200.0, 0.0, 0.0});
    sim->step(Vector3(60.0, 0.0, 0.0), StingerCommand::kNone);
  }
  EXPECT_NEAR(massive.usv_nu().x() / light.usv_nu().x(), 0.8, 0.01);
}
