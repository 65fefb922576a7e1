#include <gtest/gtest.h>

#include <cmath>

#include "core/time.hpp"
#include "ingest/position_gate.hpp"

namespace usv::ingest {
namespace {

constexpr core::TimeNs kTick = core::kControlPeriodNs;

TEST(PositionJumpGate, PositionsTheVelocitiesExplainPassUnchanged) {
  PositionJumpGate gate;
  // 2 m/s north: 0.2 m per tick.
  for (int k = 0; k < 50; ++k) {
    const GatedPosition out = gate.step(k * kTick, 0.2 * k, 5.0, 0.0, 2.0, 0.0);
    EXPECT_FALSE(out.rejected);
    EXPECT_DOUBLE_EQ(out.north_m, 0.2 * k);
    EXPECT_DOUBLE_EQ(out.east_m, 5.0);
  }
}

TEST(PositionJumpGate, AJumpIsReplacedByDeadReckoning) {
  PositionJumpGate gate;
  for (int k = 0; k < 10; ++k) gate.step(k * kTick, 0.0, 0.0, 0.0, 0.0, 1.0);  // 1 m/s east
  // The receiver jumps 8 m north for one sample (section 5.1.4): the east motion continues.
  const GatedPosition out = gate.step(10 * kTick, 8.0, 1.0, 0.0, 0.0, 1.0);
  EXPECT_TRUE(out.rejected);
  EXPECT_NEAR(out.north_m, 0.0, 1e-12);
  EXPECT_NEAR(out.east_m, 0.1, 1e-12);
  EXPECT_NEAR(out.innovation_m, std::hypot(8.0, 0.9), 1e-9);
  // Back to normal on the next sample.
  EXPECT_FALSE(gate.step(11 * kTick, 0.0, 0.2, 0.0, 0.0, 1.0).rejected);
}

TEST(PositionJumpGate, ASustainedJumpIsAcceptedAfterTheReinitTime) {
  PositionGateParams params;
  params.reinit_after_s = 1.0;
  PositionJumpGate gate(params);
  gate.step(0, 0.0, 0.0, 0.0, 0.0, 0.0);
  int rejected = 0;
  bool reinitialised = false;
  for (int k = 1; k <= 20 && !reinitialised; ++k) {
    const GatedPosition out = gate.step(k * kTick, 10.0, 0.0, 0.0, 0.0, 0.0);
    rejected += out.rejected ? 1 : 0;
    if (out.reinitialised) {
      reinitialised = true;
      EXPECT_DOUBLE_EQ(out.north_m, 10.0);
    }
  }
  EXPECT_TRUE(reinitialised);
  EXPECT_EQ(rejected, 10);  // 1.0 s of 0.1 s samples rejected, then accepted
  EXPECT_FALSE(gate.step(30 * kTick, 10.0, 0.0, 0.0, 0.0, 0.0).rejected);
}

TEST(PositionJumpGate, DisabledPassesEverything) {
  PositionGateParams params;
  params.enabled = false;
  PositionJumpGate gate(params);
  gate.step(0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const GatedPosition out = gate.step(kTick, 100.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_FALSE(out.rejected);
  EXPECT_DOUBLE_EQ(out.north_m, 100.0);
}

}  // namespace
}  // namespace usv::ingest

namespace usv::ingest {
namespace {

// auv_tracker gates the AUV's fixes with zero velocity: a fix may move max_innovation_m +
// speed_margin_m_s x dt from the last accepted one.
TEST(AuvFixGate, AFixThatJumpsIsRejectedUntilTheJumpPersists) {
  PositionJumpGate gate(PositionGateParams{true, 5.0, 2.0, 10.0});
  const core::TimeNs s = core::kNsPerSecond;
  EXPECT_FALSE(gate.step(0, 100.0, 50.0, 0.0, 0.0, 0.0).rejected);
  EXPECT_FALSE(gate.step(1 * s, 100.4, 50.2, 0.0, 0.0, 0.0).rejected);  // drift: fine
  const GatedPosition jump = gate.step(2 * s, 130.0, 50.0, 0.0, 0.0, 0.0);
  EXPECT_TRUE(jump.rejected);
  EXPECT_NEAR(jump.north_m, 100.4, 1e-9);  // held at the last accepted fix
  EXPECT_FALSE(gate.step(3 * s, 100.6, 50.2, 0.0, 0.0, 0.0).rejected);  // back: accepted
  // A jump that persists for reinit_after_s is accepted (the AUV really is there).
  bool reinitialised = false;
  for (int k = 4; k <= 20 && !reinitialised; ++k) {
    reinitialised = gate.step(k * s, 160.0, 50.0, 0.0, 0.0, 0.0).reinitialised;
  }
  EXPECT_TRUE(reinitialised);
}

}  // namespace
}  // namespace usv::ingest
