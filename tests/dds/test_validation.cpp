// Default validators of the guarded take.
#include <gtest/gtest.h>

#include <limits>

#include "dds/validation.hpp"

namespace usv::dds::validation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Validation, DefaultConstructedSamplesAreValid) {
  EXPECT_EQ(invalid_reason(msg::NavRaw{}), "");
  EXPECT_EQ(invalid_reason(msg::NavState{}), "");
  EXPECT_EQ(invalid_reason(msg::AuvState{}), "");
  EXPECT_EQ(invalid_reason(msg::PlannedPath{}), "");
  EXPECT_EQ(invalid_reason(msg::MissionState{}), "");
  EXPECT_EQ(invalid_reason(msg::GuidanceReference{}), "");
  EXPECT_EQ(invalid_reason(msg::ThrustDemand{}), "");
  EXPECT_EQ(invalid_reason(msg::JetStatus{}), "");
  EXPECT_EQ(invalid_reason(msg::StingerState{}), "");
  EXPECT_EQ(invalid_reason(msg::SimTruth{}), "");
  EXPECT_EQ(invalid_reason(msg::SimClock{}), "");
  EXPECT_EQ(invalid_reason(msg::Health{}), "");
}

TEST(Validation, NonFiniteFieldsAreNamed) {
  msg::ThrustDemand demand;
  demand.yaw_pct(kNaN);
  EXPECT_NE(invalid_reason(demand).find("yaw_pct"), std::string::npos);
  msg::AuvState auv;
  auv.pose().psi_rad(std::numeric_limits<double>::infinity());
  EXPECT_NE(invalid_reason(auv).find("pose"), std::string::npos);
  msg::GuidanceReference reference;
  reference.bounds().surge_max_pct(kNaN);
  EXPECT_NE(invalid_reason(reference).find("bounds.surge_max_pct"), std::string::npos);
  msg::JetStatus status;
  status.starboard().rpm(kNaN);
  EXPECT_NE(invalid_reason(status).find("starboard"), std::string::npos);
}

TEST(Validation, EnumValuesOutsideTheirEnumerationAreRejected) {
  msg::MissionState state;
  state.phase(static_cast<msg::MissionPhase>(42));
  EXPECT_NE(invalid_reason(state).find("phase = 42"), std::string::npos);
  state.phase(msg::SAFE_STOP);
  EXPECT_EQ(invalid_reason(state), "");
}

TEST(Validation, SequencesLongerThanTheirIdlBoundAreRejected) {
  msg::PlannedPath path;
  path.waypoints().resize(512);
  EXPECT_EQ(invalid_reason(path), "");
  path.waypoints().resize(513);
  EXPECT_NE(invalid_reason(path).find("waypoints"), std::string::npos);
}

TEST(Validation, InvertedDemandBoundsAreRejected) {
  msg::MissionState state;
  state.bounds().sway_min_pct(30.0);
  state.bounds().sway_max_pct(-30.0);
  EXPECT_NE(invalid_reason(state).find("bounds"), std::string::npos);
}

}  // namespace
}  // namespace usv::dds::validation
