// The message conversions of the service adapter: every field the logic needs survives the
// round trip through its message.
#include <gtest/gtest.h>

#include "adapter/convert.hpp"

namespace usv::adapter {
namespace {

TEST(Convert, ReferenceRoundTripKeepsEveryControllerField) {
  control::Reference r;
  r.stamp_ns = 123'400'000'000;
  r.law = control::ControlLaw::kAlign;
  r.target = core::Pose2D{12.5, -3.25, 1.2};
  r.heading_ref_rad = -0.7;
  r.heading_ref_rate_rad_s = 0.03;
  r.speed_ref_m_s = -0.5;
  r.smc_heading = true;
  r.limits = control::DemandLimits{60.0, 30.0, 45.0};
  r.submerged_fraction = 0.4;
  r.phase_sequence = 17;
  const msg::GuidanceReference m = to_msg(r, mission::Phase::kAlign, {}, 99);
  EXPECT_EQ(m.phase(), msg::ALIGN);
  EXPECT_EQ(m.source_seq(), 99u);
  control::Reference back;
  ASSERT_EQ(from_msg(m, back), "");
  EXPECT_EQ(back.stamp_ns, r.stamp_ns);
  EXPECT_EQ(back.law, r.law);
  EXPECT_DOUBLE_EQ(back.target.x_m, 12.5);
  EXPECT_DOUBLE_EQ(back.target.y_m, -3.25);
  EXPECT_DOUBLE_EQ(back.target.psi_rad, 1.2);
  EXPECT_DOUBLE_EQ(back.heading_ref_rad, -0.7);
  EXPECT_DOUBLE_EQ(back.heading_ref_rate_rad_s, 0.03);
  EXPECT_DOUBLE_EQ(back.speed_ref_m_s, -0.5);
  EXPECT_TRUE(back.smc_heading);
  EXPECT_DOUBLE_EQ(back.limits.surge_pct, 60.0);
  EXPECT_DOUBLE_EQ(back.limits.sway_pct, 30.0);
  EXPECT_DOUBLE_EQ(back.limits.yaw_pct, 45.0);
  EXPECT_DOUBLE_EQ(back.submerged_fraction, 0.4);
  EXPECT_EQ(back.phase_sequence, 17u);
}

TEST(Convert, UnknownLawIsRejected) {
  msg::GuidanceReference m = to_msg(control::Reference{}, mission::Phase::kIdle, {}, 0);
  m.guidance_law("warp_drive");
  control::Reference back;
  EXPECT_NE(from_msg(m, back).find("warp_drive"), std::string::npos);
}

TEST(Convert, AsymmetricBoundsGiveTheLargestSymmetricBoxInside) {
  msg::DemandBounds b = to_msg(control::DemandLimits{80.0, 80.0, 80.0});
  b.surge_min_pct(-20.0);
  b.yaw_min_pct(10.0);  // excludes zero: nothing passes
  const control::DemandLimits l = from_msg(b);
  EXPECT_DOUBLE_EQ(l.surge_pct, 20.0);
  EXPECT_DOUBLE_EQ(l.sway_pct, 80.0);
  EXPECT_DOUBLE_EQ(l.yaw_pct, 0.0);
}

TEST(Convert, AuvStateRoundTripRebuildsTheLastFix) {
  mission::AuvEstimate e;
  e.valid = true;
  e.last_fix_ns = 10'000'000'000;
  e.last_fix_nose = core::Pose2D{4.0, -2.0, 0.5};
  e.velocity_north_m_s = 0.1;
  e.velocity_east_m_s = -0.05;
  e.age_s = 0.7;
  e.nose = core::Pose2D{4.0 + 0.07, -2.0 - 0.035, 0.5};
  const mission::AuvEstimate back = from_msg(to_msg(e, 10'700'000'000, true));
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.last_fix_ns, e.last_fix_ns);
  EXPECT_DOUBLE_EQ(back.age_s, 0.7);
  EXPECT_NEAR(back.last_fix_nose.x_m, 4.0, 1e-12);
  EXPECT_NEAR(back.last_fix_nose.y_m, -2.0, 1e-12);
  EXPECT_DOUBLE_EQ(back.nose.psi_rad, 0.5);
}

TEST(Convert, WithinChecksEveryAxisOfTheBox) {
  const msg::DemandBounds b = to_msg(control::DemandLimits{60.0, 30.0, 60.0});
  EXPECT_TRUE(within(b, to_msg(control::Vector3(60.0, -30.0, 0.0), 0, 0)));
  EXPECT_FALSE(within(b, to_msg(control::Vector3(0.0, 30.5, 0.0), 0, 0)));
  EXPECT_FALSE(within(b, to_msg(control::Vector3(0.0, 0.0, -61.0), 0, 0)));
}

}  // namespace
}  // namespace usv::adapter
