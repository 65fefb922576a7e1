#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "sim/contact.hpp"
#include "sim/simulator.hpp"

using usv::model::Vector3;
using usv::sim::ContactOutcome;
using usv::sim::SimParams;
using usv::sim::Simulator;
using usv::sim::StingerCommand;
using usv::sim::StingerState;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";

struct Approach {
  double sideways_m = 0.0;   // USV origin offset to starboard of the AUV's axis
  double heading_deg = 0.0;  // USV heading relative to the AUV's
  double speed_ms = 0.6;     // reversing speed at the start
  bool submerged = true;
};

// The AUV lies at the origin heading north; the USV, aligned, reverses into it from the north
// with the Stinger tip starting 1 m ahead of the nose, aimed to cross the nose plane
// `sideways_m` to starboard of the nose.
Simulator approach(const Approach& a, const SimParams& params = SimParams{}) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  Simulator sim(vessel, params, 1);
  const double psi = usv::core::deg2rad(a.heading_deg);
  const double tip_back = -vessel.stinger.tip_offset_x_m;
  const double tip_y = a.sideways_m + std::tan(psi);  // the tip moves along -heading
  const Vector3 eta(1.0 + tip_back * std::cos(psi), tip_y + tip_back * std::sin(psi), psi);
  sim.reset(eta, Vector3(-a.speed_ms, 0.0, 0.0), usv::core::Pose2D{0.0, 0.0, 0.0});
  if (a.submerged) sim.set_stinger(StingerState::kSubmerged);
  for (int tick = 0; tick < 60; ++tick) sim.step(Vector3::Zero(), StingerCommand::kNone);
  return sim;
}
}  // namespace

TEST(ContactClassification, LatchesOnlyInsideEveryTolerance) {
  const usv::sim::ContactParams p;
  using usv::sim::classify_contact;
  EXPECT_EQ(classify_contact(p, 0.0, 0.0, 0.5, true), ContactOutcome::kLatched);
  EXPECT_EQ(classify_contact(p, 0.19, -9.0, 0.31, true), ContactOutcome::kLatched);
  EXPECT_EQ(classify_contact(p, -0.19, 9.0, 1.99, true), ContactOutcome::kLatched);
  // Sideways beyond 0.20 m (section 2.3) but on the hull: the tip strikes it off-axis.
  EXPECT_EQ(classify_contact(p, 0.25, 0.0, 0.5, true), ContactOutcome::kCollision);
  EXPECT_EQ(classify_contact(p, -0.40, 0.0, 0.5, true), ContactOutcome::kCollision);
  // Beside the hull: passes it.
  EXPECT_EQ(classify_contact(p, 0.8, 0.0, 0.5, true), ContactOutcome::kMiss);
  // On axis, but wrong heading or closing speed: the rope does not catch.
  EXPECT_EQ(classify_contact(p, 0.0, 12.0, 0.5, true), ContactOutcome::kMiss);
  EXPECT_EQ(classify_contact(p, 0.0, 0.0, 0.2, true), ContactOutcome::kMiss);
  EXPECT_EQ(classify_contact(p, 0.0, 0.0, 2.5, true), ContactOutcome::kMiss);
  // The Stinger raised: the stern meets the nose.
  EXPECT_EQ(classify_contact(p, 0.0, 0.0, 0.5, false), ContactOutcome::kCollision);
}

TEST(ContactClassification, TolerancesAreConfigurable) {
  usv::sim::ContactParams p;
  p.latch_sideways_tolerance_m = 0.3;
  p.latch_heading_tolerance_deg = 20.0;
  p.min_closing_speed_ms = 0.1;
  EXPECT_EQ(usv::sim::classify_contact(p, 0.25, 15.0, 0.15, true), ContactOutcome::kLatched);
}

TEST(Contact, AlignedReverseIntoTheNoseLatchesAndTheAuvRidesOnTheTip) {
  Simulator sim = approach(Approach{});
  ASSERT_EQ(sim.contacts().size(), 1u);
  const auto& event = sim.contacts().front();
  EXPECT_EQ(event.outcome, ContactOutcome::kLatched);
  EXPECT_NEAR(event.sideways_error_m, 0.0, 1e-9);
  EXPECT_NEAR(event.heading_error_deg, 0.0, 1e-9);
  EXPECT_GT(event.closing_speed_ms, 0.5);
  EXPECT_LT(event.closing_speed_ms, 0.6);
  EXPECT_GT(event.t_ns, 0);
  EXPECT_TRUE(sim.auv_latched());
  // A forward "confirm" run: the nose stays at the tip.
  const double nose_start_x = sim.auv_nose().x_m;
  for (int tick = 0; tick < 100; ++tick) {
    sim.step(Vector3(40.0, 0.0, 0.0), StingerCommand::kNone);
    const Vector3 tip = sim.stinger_tip_ned();
    ASSERT_NEAR(sim.auv_nose().x_m, tip.x(), 1e-9);
    ASSERT_NEAR(sim.auv_nose().y_m, tip.y(), 1e-9);
  }
  EXPECT_GT(std::abs(sim.auv_nose().x_m - nose_start_x), 1.0);  // the AUV came along
  EXPECT_EQ(sim.contacts().size(), 1u);
}

TEST(Contact, SidewaysErrorBeyondTwentyCentimetresStrikesTheHull) {
  Simulator sim = approach(Approach{0.3, 0.0, 0.6, true});
  ASSERT_EQ(sim.contacts().size(), 1u);
  EXPECT_EQ(sim.contacts().front().outcome, ContactOutcome::kCollision);
  EXPECT_NEAR(sim.contacts().front().sideways_error_m, 0.3, 1e-9);
  EXPECT_FALSE(sim.auv_latched());
}

TEST(Contact, PassingBesideTheHullIsAMiss) {
  Simulator sim = approach(Approach{-1.0, 0.0, 0.6, true});
  ASSERT_EQ(sim.contacts().size(), 1u);
  EXPECT_EQ(sim.contacts().front().outcome, ContactOutcome::kMiss);
  EXPECT_NEAR(sim.contacts().front().sideways_error_m, -1.0, 1e-9);
}

TEST(Contact, TooSlowOrSkewedOrRaisedDoesNotLatch) {
  EXPECT_EQ(approach(Approach{0.0, 0.0, 0.2, true}).contacts().at(0).outcome,
            ContactOutcome::kMiss);
  const Simulator skewed = approach(Approach{0.0, 15.0, 0.6, true});
  ASSERT_EQ(skewed.contacts().size(), 1u);
  EXPECT_EQ(skewed.contacts().front().outcome, ContactOutcome::kMiss);
  EXPECT_NEAR(skewed.contacts().front().heading_error_deg, 15.0, 0.5);
  EXPECT_EQ(approach(Approach{0.0, 0.0, 0.6, false}).contacts().at(0).outcome,
            ContactOutcome::kCollision);
}

TEST(Contact, FarCrossingOfTheNosePlaneIsNoContact) {
  EXPECT_TRUE(approach(Approach{5.0, 0.0, 0.6, true}).contacts().empty());
}

TEST(Contact, AnOffAxisStrikeTurnsTheAuvOnlyWhenSwitchedOn) {
  SimParams params;
  params.auv.turn_when_struck = true;
  const Simulator struck = approach(Approach{0.3, 0.0, 0.6, true}, params);
  ASSERT_EQ(struck.contacts().at(0).outcome, ContactOutcome::kCollision);
  EXPECT_LT(struck.auv_nose().psi_rad, -0.01);  // struck on its starboard side: turns to port
  const Simulator rigid = approach(Approach{0.3, 0.0, 0.6, true});
  EXPECT_EQ(rigid.auv_nose().psi_rad, 0.0);
  EXPECT_EQ(rigid.auv_nose().x_m, 0.0);
}

TEST(Contact, JetWashPushesANearbyAuvOnlyAboveIdle) {
  SimParams params;
  params.auv.jet_wash = true;
  const auto vessel = usv::model::load_vessel(kVesselFile);
  auto run = [&](double surge_demand) {
    Simulator sim(vessel, params, 1);
    // USV 10 m north of the AUV, heading north: the jets' outlet faces the AUV.
    sim.reset(Vector3(10.0, 0.0, 0.0), Vector3::Zero(), usv::core::Pose2D{0.0, 0.0, 0.0});
    for (int tick = 0; tick < 50; ++tick)
      sim.step(Vector3(surge_demand, 0.0, 0.0), StingerCommand::kNone);
    return sim.auv_nose();
  };
  const auto idle = run(50.0);  // inside [-60, 60]: jets idle (section 2.1.2)
  EXPECT_EQ(idle.x_m, 0.0);
  const auto pushed = run(100.0);
  EXPECT_LT(pushed.x_m, -0.05);  // pushed away from the outlet, to the south
  EXPECT_LT(std::abs(pushed.y_m), 0.1 * std::abs(pushed.x_m));
}
