#include <gtest/gtest.h>

#include <cmath>

#include "config/schema.hpp"
#include "core/angles.hpp"
#include "mission/auv_tracker.hpp"
#include "mission/guidance_mission.hpp"

using namespace usv;
using mission::Phase;

namespace {

// A scripted world: the AUV nose at the origin heading north, the RV point 60 m north of it.
// The test moves the USV by hand and reads what the state machine decides.
class ScriptedMission : public ::testing::Test {
 protected:
  ScriptedMission()
      : params_(config::default_params<mission::MissionParams>()),
        preset_(config::default_params<control::ControlPreset>()),
        stinger_(config::default_params<model::StingerParams>()),
        machine_(params_, preset_, stinger_) {}

  mission::MissionOutput step(double x, double y, double psi, double u = 0.0, double v = 0.0,
                              double r = 0.0) {
    mission::MissionInput in;
    in.t_ns = t_ns_;
    in.usv.eta = core::Pose2D{x, y, psi};
    in.usv.nu = model::Vector3(u, v, r);
    in.auv.valid = auv_valid_;
    in.auv.nose = auv_;
    in.auv.last_fix_ns = t_ns_ - (t_ns_ % core::kNsPerSecond);  // a fix each second
    in.auv.last_fix_nose = auv_;
    in.stinger_fraction = stinger_fraction_;
    t_ns_ += core::kControlPeriodNs;
    return machine_.step(in);
  }
  // Holds a pose for `seconds`, returning the last output.
  mission::MissionOutput hold(double seconds, double x, double y, double psi) {
    mission::MissionOutput out;
    for (int i = 0; i < static_cast<int>(seconds * 10); ++i) out = step(x, y, psi);
    return out;
  }
  // Drives from the start to the first tick of a recovery run.
  void reach_recovery_run() {
    step(200.0, 0.0, 0.0);       // IDLE -> TRANSIT
    step(80.0, 0.0, 0.0);        // within 30 m of the RV point -> APPROACH
    step(63.0, 0.0, 0.0);        // within 5 m -> ALIGN
    hold(3.0, 60.3, 0.2, 0.01);  // thresholds of table 2.6 for 2 s -> LOWER_STINGER
    ASSERT_EQ(machine_.phase(), Phase::kLowerStinger);
    stinger_fraction_ = 1.0;
    step(60.3, 0.2, 0.01);  // submerged -> RECOVERY_RUN
    ASSERT_EQ(machine_.phase(), Phase::kRecoveryRun);
  }

  mission::MissionParams params_;
  control::ControlPreset preset_;
  model::StingerParams stinger_;
  mission::GuidanceMission machine_;
  core::TimeNs t_ns_ = 0;
  core::Pose2D auv_{0.0, 0.0, 0.0};
  bool auv_valid_ = true;
  double stinger_fraction_ = 0.0;
};

}  // namespace

TEST_F(ScriptedMission, WaitsInIdleWithoutAnAuvFix) {
  auv_valid_ = false;
  EXPECT_EQ(step(200, 0, 0).phase, Phase::kIdle);
  auv_valid_ = true;
  const auto out = step(200, 0, 0);
  EXPECT_EQ(out.phase, Phase::kTransit);
  ASSERT_TRUE(out.transition.has_value());
  EXPECT_FALSE(out.transition->reason.empty());
  EXPECT_TRUE(out.plan_requested);
}

TEST_F(ScriptedMission, StartingWithTheStingerDownAbortsToReturnAndRaisesIt) {
  // A guidance restarted mid-attempt: the USV near the AUV with the Stinger in the water.
  stinger_fraction_ = 0.6;
  const auto out = step(20.0, 0.5, 0.0);
  EXPECT_EQ(out.phase, Phase::kReturn);
  ASSERT_TRUE(out.transition.has_value());
  EXPECT_NE(out.transition->reason.find("Stinger down"), std::string::npos);
  EXPECT_EQ(out.stinger, mission::StingerCommand::kRaise);
  EXPECT_EQ(out.attempt, 0);
}

TEST_F(ScriptedMission, InitialPhaseUsesTheLawsOfEachPhaseAndItsBounds) {
  EXPECT_EQ(step(200, 0, 0).reference.law, control::ControlLaw::kTransit);
  const auto approach = step(80, 0, 0);
  EXPECT_EQ(approach.phase, Phase::kApproach);
  EXPECT_EQ(approach.reference.law, control::ControlLaw::kApproach);
  EXPECT_NEAR(approach.reference.target.x_m, 60.0, 1e-9);
  const auto align = step(63, 0, 0);
  EXPECT_EQ(align.phase, Phase::kAlign);
  EXPECT_EQ(align.reference.law, control::ControlLaw::kAlign);
  EXPECT_DOUBLE_EQ(align.reference.limits.surge_pct, 80.0);
}

TEST_F(ScriptedMission, AlignmentNeedsTable26ThresholdsForTheDwellTime) {
  step(200, 0, 0);
  step(80, 0, 0);
  step(63, 0, 0);
  // 2 m off: no progress however long.
  EXPECT_EQ(hold(5.0, 62.0, 0.0, 0.0).phase, Phase::kAlign);
  // Inside 1.2 m but heading 4 deg off: still aligning.
  EXPECT_EQ(hold(5.0, 60.5, 0.0, core::deg2rad(4.0)).phase, Phase::kAlign);
  // Inside both thresholds: the Stinger is commanded down after the dwell.
  const auto out = hold(2.5, 60.5, 0.0, core::deg2rad(1.0));
  EXPECT_EQ(out.phase, Phase::kLowerStinger);
  EXPECT_EQ(out.stinger, mission::StingerCommand::kLower);
}

TEST_F(ScriptedMission, RecoveryRunStartsOnlyWhenTheStingerIsSubmerged) {
  step(200, 0, 0);
  step(80, 0, 0);
  step(63, 0, 0);
  hold(3.0, 60.3, 0.2, 0.01);
  stinger_fraction_ = 0.6;
  EXPECT_EQ(hold(5.0, 60.3, 0.2, 0.01).phase, Phase::kLowerStinger);
  stinger_fraction_ = 1.0;
  const auto out = step(60.3, 0.2, 0.01);
  EXPECT_EQ(out.phase, Phase::kRecoveryRun);
  EXPECT_EQ(out.attempt, 1);
  EXPECT_EQ(out.reference.law, control::ControlLaw::kSpeedHeading);
  EXPECT_DOUBLE_EQ(out.reference.speed_ref_m_s, -1.5);
  EXPECT_DOUBLE_EQ(out.reference.submerged_fraction, 1.0);
}

TEST_F(ScriptedMission, RecoveryRunHeadsWithTheAuvAndSteersBackToTheLine) {
  reach_recovery_run();
  // 2 m east of the line (starboard of the AUV axis), reversing south: the heading turns so
  // that the stern points back west of the line's direction, i.e. the heading turns east.
  const auto out = step(40.0, 2.0, 0.0, -1.5);
  EXPECT_GT(out.reference.heading_ref_rad, 0.0);
  EXPECT_LT(out.reference.heading_ref_rad, 0.5);
  const auto on_line = step(39.0, 0.0, 0.0, -1.5);
  EXPECT_NEAR(on_line.reference.heading_ref_rad, 0.0, 0.05);
}

TEST_F(ScriptedMission, AbortsWhenTheAuvTurnsAndRetries) {
  reach_recovery_run();
  step(40.0, 0.0, 0.0, -1.5);
  auv_.psi_rad = core::deg2rad(15.0);
  const auto out = step(39.0, 0.0, 0.0, -1.5);
  EXPECT_EQ(out.phase, Phase::kReturn);
  ASSERT_TRUE(out.transition.has_value());
  EXPECT_NE(out.transition->reason.find("AUV heading"), std::string::npos);
  EXPECT_EQ(out.stinger, mission::StingerCommand::kRaise);
  // The retry: back near the (new) RV point, approach again.
  const core::Pose2D rv = machine_.rv_pose(auv_);
  EXPECT_EQ(step(rv.x_m + 10.0, rv.y_m, auv_.psi_rad).phase, Phase::kApproach);
}

TEST_F(ScriptedMission, AbortsOnALargePredictedSidewaysErrorAtContact) {
  reach_recovery_run();
  // Tip 10 m from the nose (origin 17 m north), 1.5 m to starboard, drifting further.
  const auto out = step(17.0, 1.5, 0.0, -1.5, 0.2, 0.0);
  EXPECT_EQ(out.phase, Phase::kReturn);
  EXPECT_NE(out.transition->reason.find("sideways"), std::string::npos);
}

TEST_F(ScriptedMission, SafeStopAfterTheMaximumNumberOfAttempts) {
  for (int attempt = 1; attempt <= params_.max_attempts; ++attempt) {
    if (attempt == 1) {
      reach_recovery_run();
    } else {
      stinger_fraction_ = 0.0;
      step(80.0, 0.0, 0.0);
      step(63.0, 0.0, 0.0);
      hold(3.0, 60.3, 0.2, 0.01);
      stinger_fraction_ = 1.0;
      step(60.3, 0.2, 0.01);
    }
    ASSERT_EQ(machine_.phase(), Phase::kRecoveryRun);
    EXPECT_EQ(machine_.attempt(), attempt);
    step(17.0, 1.5, 0.0, -1.5, 0.2, 0.0);  // abort
  }
  EXPECT_EQ(machine_.phase(), Phase::kSafeStop);
  const auto out = step(30.0, 0.0, 0.0);
  EXPECT_EQ(out.reference.law, control::ControlLaw::kIdle);
  EXPECT_EQ(out.stinger, mission::StingerCommand::kRaise);
  EXPECT_EQ(machine_.transitions().back().reason, "maximum number of attempts reached");
}

TEST_F(ScriptedMission, ContactThenConstantDistanceConfirmsTheRecovery) {
  reach_recovery_run();
  step(7.5, 0.0, 0.0, -1.5);
  const auto contact = step(7.0, 0.0, 0.0, -1.5);  // tip at the nose plane
  EXPECT_EQ(contact.phase, Phase::kConfirm);
  EXPECT_GT(contact.reference.speed_ref_m_s, 0.0);  // slowly forward
  // A latched AUV moves with the tip: keep the nose at the tip while driving forward.
  mission::MissionOutput out;
  double x = 7.0;
  for (int i = 0; i < 200 && machine_.phase() == Phase::kConfirm; ++i) {
    x += 0.03;
    auv_.x_m = x - 7.0;
    out = step(x, 0.0, 0.0, 0.3);
  }
  EXPECT_EQ(machine_.phase(), Phase::kRecovered);
  EXPECT_EQ(out.stinger, mission::StingerCommand::kRaise);
  EXPECT_EQ(out.reference.law, control::ControlLaw::kIdle);
}

TEST_F(ScriptedMission, ConfirmationFailsWhenTheDistanceGrows) {
  reach_recovery_run();
  step(7.0, 0.0, 0.0, -1.5);
  ASSERT_EQ(machine_.phase(), Phase::kConfirm);
  double x = 7.0;
  for (int i = 0; i < 200 && machine_.phase() == Phase::kConfirm; ++i) {
    x += 0.05;  // the AUV stays where it is: not latched
    step(x, 0.0, 0.0, 0.5);
  }
  EXPECT_EQ(machine_.phase(), Phase::kReturn);
  EXPECT_NE(machine_.transitions().back().reason.find("not latched"), std::string::npos);
}

TEST_F(ScriptedMission, MissionTimeLimitEndsInSafeStop) {
  step(200, 0, 0);
  t_ns_ = core::from_seconds(params_.mission_timeout_s + 1.0);
  EXPECT_EQ(step(200, 0, 0).phase, Phase::kSafeStop);
}

TEST(AuvTracker, EstimatesDriftAndInvalidatesAfterTimeout) {
  mission::AuvTrackerParams p;
  p.velocity_gain = 1.0;
  p.timeout_s = 3.0;
  mission::AuvTracker tracker(p);
  EXPECT_FALSE(tracker.estimate(0).valid);
  tracker.fix(0, core::Pose2D{0, 0, 0});
  tracker.fix(core::kNsPerSecond, core::Pose2D{0.3, 0, 0});
  const auto e = tracker.estimate(core::from_seconds(1.5));
  EXPECT_TRUE(e.valid);
  EXPECT_NEAR(e.velocity_north_m_s, 0.3, 1e-12);
  EXPECT_NEAR(e.nose.x_m, 0.45, 1e-12);
  EXPECT_FALSE(tracker.estimate(core::from_seconds(5.0)).valid);
}

TEST(AuvTracker, AFixCountsOnlyFromTheFirstEstimateAtOrAfterItsStamp) {
  // The fix of tick k+1 can arrive before the nav/state of tick k has been estimated (the
  // tracker held up for longer than a tick): the estimate for tick k must not use it.
  mission::AuvTrackerParams p;
  p.velocity_gain = 1.0;
  mission::AuvTracker tracker(p);
  tracker.fix(0, core::Pose2D{0, 0, 0});
  EXPECT_TRUE(tracker.estimate(0).valid);
  tracker.fix(core::from_seconds(2.0), core::Pose2D{0.6, 0, 0});
  EXPECT_EQ(tracker.waiting_fixes(), 1U);
  const auto before = tracker.estimate(core::from_seconds(1.9));
  EXPECT_EQ(before.last_fix_ns, 0);
  EXPECT_NEAR(before.age_s, 1.9, 1e-12);
  EXPECT_GE(before.age_s, 0.0);
  EXPECT_EQ(before.nose.x_m, 0.0);  // no velocity yet: one fix so far
  const auto at = tracker.estimate(core::from_seconds(2.0));
  EXPECT_EQ(tracker.waiting_fixes(), 0U);
  EXPECT_EQ(at.last_fix_ns, core::from_seconds(2.0));
  EXPECT_EQ(at.age_s, 0.0);
  EXPECT_NEAR(at.velocity_north_m_s, 0.3, 1e-12);
}

TEST(AuvTracker, FixesOutOfStampOrderAreUsedInStampOrder) {
  mission::AuvTrackerParams p;
  p.velocity_gain = 1.0;
  mission::AuvTracker tracker(p);
  tracker.fix(core::from_seconds(2.0), core::Pose2D{0.4, 0, 0});
  tracker.fix(core::from_seconds(1.0), core::Pose2D{0.2, 0, 0});
  const auto e = tracker.estimate(core::from_seconds(2.0));
  EXPECT_EQ(e.last_fix_ns, core::from_seconds(2.0));
  EXPECT_NEAR(e.velocity_north_m_s, 0.2, 1e-12);  // (0.4 - 0.2) / 1 s, not a backward step
  tracker.reset();
  EXPECT_EQ(tracker.waiting_fixes(), 0U);
  EXPECT_FALSE(tracker.estimate(core::from_seconds(3.0)).valid);
}

TEST(CrabCompensation, HeadingReferenceSubtractsTheMeasuredSideslip) {
  // Reversing south along the line (AUV heading north) while sliding east at 0.1 m/s: the
  // course points east of south. To make the course itself south, the heading turns east by
  // the sideslip: the stern then points west of south and the backward motion cancels the slide.
  auto params = config::default_params<mission::MissionParams>();
  auto preset = config::default_params<control::ControlPreset>();
  preset.guidance = control::RecoveryGuidance{0.0, true, false, true, 0.0};
  const auto stinger = config::default_params<model::StingerParams>();
  auto run = [&](bool crab) {
    preset.guidance.crab_compensation = crab;
    mission::GuidanceMission m(params, preset, stinger);
    mission::MissionInput in;
    in.auv.valid = true;
    in.auv.last_fix_nose = in.auv.nose;
    in.usv.eta = core::Pose2D{80.0, 0.0, 0.0};
    m.step(in);  // TRANSIT
    auto step = [&](double x, double y, double u, double v) {
      in.t_ns += core::kControlPeriodNs;
      in.usv.eta = core::Pose2D{x, y, 0.0};
      in.usv.nu = model::Vector3(u, v, 0.0);
      return m.step(in);
    };
    step(63.0, 0.0, 0, 0);
    for (int i = 0; i < 30; ++i) step(60.2, 0.0, 0, 0);
    in.stinger_fraction = 1.0;
    step(60.2, 0.0, 0, 0);
    EXPECT_EQ(m.phase(), Phase::kRecoveryRun);
    return step(40.0, 0.0, -1.0, 0.1).reference.heading_ref_rad;
  };
  const double plain = run(false);
  const double crab = run(true);
  EXPECT_NEAR(plain, 0.0, 1e-9);                  // on the line: straight reverse
  EXPECT_NEAR(crab, std::atan2(0.1, 1.0), 1e-3);  // the sideslip is taken out
}
