// Default validators of the guarded take.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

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

namespace usv::dds::validation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Each message type the stack's services read: a NaN, an infinity and an out-of-range value
// are each rejected with the right kind; a typical sample passes.
TEST(ValidationKinds, NavRawNonFiniteAndOutOfRange) {
  msg::NavRaw s;
  s.latitude_deg(59.43);
  s.longitude_deg(10.5);
  s.u_mps(3.0);
  s.fix(msg::FIX_RTK);
  EXPECT_TRUE(check(s).ok());
  msg::NavRaw nan = s;
  nan.heading_rad(kNaN);
  EXPECT_EQ(check(nan).kind, RejectKind::kNonFinite);
  msg::NavRaw inf = s;
  inf.v_mps(-kInf);
  EXPECT_EQ(check(inf).kind, RejectKind::kNonFinite);
  msg::NavRaw latitude = s;
  latitude.latitude_deg(90.5);
  EXPECT_EQ(check(latitude).kind, RejectKind::kOutOfRange);
  msg::NavRaw fast = s;
  fast.u_mps(kMaxSpeedMps + 1.0);
  EXPECT_EQ(check(fast).kind, RejectKind::kOutOfRange);
  msg::NavRaw spinning = s;
  spinning.r_radps(-kMaxYawRateRadps - 0.1);
  EXPECT_EQ(check(spinning).kind, RejectKind::kOutOfRange);
  msg::NavRaw fix = s;
  fix.fix(static_cast<msg::FixStatus>(9));
  EXPECT_EQ(check(fix).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, NavStateNonFiniteAndOutOfRange) {
  msg::NavState s;
  s.x_m(-120.0);
  s.origin_latitude_deg(59.43);
  EXPECT_TRUE(check(s).ok());
  msg::NavState nan = s;
  nan.psi_rad(kNaN);
  EXPECT_EQ(check(nan).kind, RejectKind::kNonFinite);
  msg::NavState far = s;
  far.y_m(2.0e7);
  EXPECT_EQ(check(far).kind, RejectKind::kOutOfRange);
  msg::NavState origin = s;
  origin.origin_longitude_deg(181.0);
  EXPECT_EQ(check(origin).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, AuvFixAndAuvState) {
  msg::AuvFix fix;
  fix.latitude_deg(59.43);
  EXPECT_TRUE(check(fix).ok());
  fix.longitude_deg(kInf);
  EXPECT_EQ(check(fix).kind, RejectKind::kNonFinite);
  fix.longitude_deg(-200.0);
  EXPECT_EQ(check(fix).kind, RejectKind::kOutOfRange);
  msg::AuvState state;
  EXPECT_TRUE(check(state).ok());
  state.velocity_east_mps(kNaN);
  EXPECT_EQ(check(state).kind, RejectKind::kNonFinite);
  state.velocity_east_mps(60.0);
  EXPECT_EQ(check(state).kind, RejectKind::kOutOfRange);
  state.velocity_east_mps(0.0);
  state.fix_age_ns(-1);
  EXPECT_EQ(check(state).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, PlannedPathWaypoints) {
  msg::PlannedPath path;
  msg::Waypoint w;
  w.x_m(10.0);
  path.waypoints().push_back(w);
  path.length_m(10.0);
  EXPECT_TRUE(check(path).ok());
  path.waypoints()[0].y_m(kNaN);
  EXPECT_EQ(check(path).kind, RejectKind::kNonFinite);
  path.waypoints()[0].y_m(-3.0e7);
  EXPECT_EQ(check(path).kind, RejectKind::kOutOfRange);
  path.waypoints()[0].y_m(0.0);
  path.length_m(-1.0);
  EXPECT_EQ(check(path).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, MissionStateBoundsAndPhaseTime) {
  msg::MissionState state;
  state.stamp_ns(5'000'000'000);
  state.phase_since_ns(4'000'000'000);
  state.bounds().surge_min_pct(-60.0);
  state.bounds().surge_max_pct(60.0);
  EXPECT_TRUE(check(state).ok());
  msg::MissionState wide = state;
  wide.bounds().surge_max_pct(150.0);  // beyond the IDL's -100..100
  EXPECT_EQ(check(wide).kind, RejectKind::kOutOfRange);
  msg::MissionState nan = state;
  nan.bounds().yaw_min_pct(kNaN);
  EXPECT_EQ(check(nan).kind, RejectKind::kNonFinite);
  msg::MissionState later = state;
  later.phase_since_ns(6'000'000'000);
  EXPECT_EQ(check(later).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, GuidanceReferenceEveryNumberTheControllerUses) {
  msg::GuidanceReference r;
  r.surge_speed_ref_mps(-1.0);
  r.submerged_fraction(0.5);
  EXPECT_TRUE(check(r).ok());
  for (auto set : std::vector<void (*)(msg::GuidanceReference&)>{
           [](msg::GuidanceReference& m) { m.target_psi_rad(kNaN); },
           [](msg::GuidanceReference& m) { m.heading_ref_rate_radps(kInf); },
           [](msg::GuidanceReference& m) { m.submerged_fraction(kNaN); },
           [](msg::GuidanceReference& m) { m.target().x_m(-kInf); }}) {
    msg::GuidanceReference bad = r;
    set(bad);
    EXPECT_EQ(check(bad).kind, RejectKind::kNonFinite) << check(bad).reason;
  }
  msg::GuidanceReference fraction = r;
  fraction.submerged_fraction(1.5);
  EXPECT_EQ(check(fraction).kind, RejectKind::kOutOfRange);
  msg::GuidanceReference speed = r;
  speed.surge_speed_ref_mps(-80.0);
  EXPECT_EQ(check(speed).kind, RejectKind::kOutOfRange);
}

TEST(ValidationKinds, ThrustDemandBeyondHundredPercentIsOutOfRange) {
  msg::ThrustDemand d;
  d.surge_pct(100.0);
  d.sway_pct(-100.0);
  EXPECT_TRUE(check(d).ok());
  d.yaw_pct(100.5);
  EXPECT_EQ(check(d).kind, RejectKind::kOutOfRange);
  d.yaw_pct(kInf);
  EXPECT_EQ(check(d).kind, RejectKind::kNonFinite);
}

TEST(ValidationKinds, StingerSimClockAndHealth) {
  msg::StingerState stinger;
  stinger.submerged_fraction(1.0);
  EXPECT_TRUE(check(stinger).ok());
  stinger.submerged_fraction(kNaN);
  EXPECT_EQ(check(stinger).kind, RejectKind::kNonFinite);
  stinger.submerged_fraction(-0.1);
  EXPECT_EQ(check(stinger).kind, RejectKind::kOutOfRange);
  msg::StingerCommand command;
  command.request(static_cast<msg::StingerRequest>(2));
  EXPECT_EQ(check(command).kind, RejectKind::kOutOfRange);
  msg::SimClock clock;
  clock.time_warp(10.0);
  EXPECT_TRUE(check(clock).ok());
  clock.time_warp(kMaxTimeWarp * 2);
  EXPECT_EQ(check(clock).kind, RejectKind::kOutOfRange);
  clock.time_warp(kNaN);
  EXPECT_EQ(check(clock).kind, RejectKind::kNonFinite);
  msg::Health health;
  health.counters().resize(17);
  EXPECT_EQ(check(health).kind, RejectKind::kOutOfRange);
  msg::JetStatus jets;
  jets.port().nozzle_pct(120.0);
  EXPECT_EQ(check(jets).kind, RejectKind::kOutOfRange);
}

}  // namespace
}  // namespace usv::dds::validation
