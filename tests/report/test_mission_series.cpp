// The series behind the mission report, on small synthetic logs whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/time.hpp"
#include "usv_report/mission_report.hpp"
#include "usv_report/mission_series.hpp"

namespace usv::report {
namespace {

std::int64_t ns(double seconds) { return core::from_seconds(seconds); }

msg::MissionState mission_state(double t_s, msg::MissionPhase phase, double since_s,
                                std::uint32_t attempt, const std::string& reason = "") {
  msg::MissionState m;
  m.stamp_ns(ns(t_s));
  m.phase(phase);
  m.phase_since_ns(ns(since_s));
  m.attempt(attempt);
  m.reason(reason);
  return m;
}

msg::Pose2D pose(double x, double y, double psi) {
  msg::Pose2D p;
  p.x_m(x);
  p.y_m(y);
  p.psi_rad(psi);
  return p;
}

/// A truth sample: USV at (x, y), Stinger tip at `tip`, AUV nose fixed at the origin heading
/// north.
msg::SimTruth truth(double t_s, double x, double y, double tip_x, double tip_y) {
  msg::SimTruth s;
  s.stamp_ns(ns(t_s));
  s.usv_eta(pose(x, y, 0.0));
  msg::Point2D tip;
  tip.x_m(tip_x);
  tip.y_m(tip_y);
  s.stinger_tip(tip);
  s.auv_pose(pose(0.0, 0.0, 0.0));
  return s;
}

TEST(PhaseChanges, OneMarkerPerPhaseOrAttemptChangeAtTheTimeThePhaseBegan) {
  // Reports at 1 Hz repeat the phase; the change times come from phase_since_ns.
  const std::vector<msg::MissionState> stream = {
      mission_state(0.0, msg::IDLE, 0.0, 0),
      mission_state(1.0, msg::TRANSIT, 0.5, 0, "mission started"),
      mission_state(2.0, msg::TRANSIT, 0.5, 0),
      mission_state(3.0, msg::RECOVERY_RUN, 2.7, 1),
      mission_state(4.0, msg::RETURN, 3.9, 1, "sideways error"),
      mission_state(5.0, msg::RECOVERY_RUN, 4.2, 2),  // same phase as before RETURN, new attempt
      mission_state(6.0, msg::RECOVERY_RUN, 4.2, 2),
  };
  const std::vector<PhaseChange> changes = phase_changes(stream, 0.0);
  ASSERT_EQ(changes.size(), 5u);
  EXPECT_EQ(changes[0].from, "");
  EXPECT_EQ(changes[0].to, "IDLE");
  EXPECT_EQ(changes[1].from, "IDLE");
  EXPECT_EQ(changes[1].to, "TRANSIT");
  EXPECT_NEAR(changes[1].t_s, 0.5, 1e-9);
  EXPECT_EQ(changes[1].reason, "mission started");
  EXPECT_EQ(changes[2].to, "RECOVERY_RUN");
  EXPECT_NEAR(changes[2].t_s, 2.7, 1e-9);
  EXPECT_EQ(changes[3].to, "RETURN");
  EXPECT_EQ(changes[4].to, "RECOVERY_RUN");
  EXPECT_EQ(changes[4].attempt, 2);
}

TEST(PhaseChanges, MarkersSitWhereTheUsvWasAtTheChange) {
  MissionLog log;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    log.truth.push_back(truth(t, 2.0 * t, -1.0 * t, 0.0, 0.0));  // 2 m/s north, 1 m/s west
  }
  log.mission = {mission_state(0.0, msg::IDLE, 0.0, 0), mission_state(5.0, msg::TRANSIT, 4.0, 0)};
  const MissionSeries series = compute_series(log);
  ASSERT_EQ(series.phase_changes.size(), 2u);
  const PhaseChange& c = series.phase_changes[1];
  ASSERT_TRUE(c.has_position);
  EXPECT_NEAR(c.north_m, 8.0, 1e-9);
  EXPECT_NEAR(c.east_m, -4.0, 1e-9);
  EXPECT_EQ(series.usv_path_source, "sim/truth");
}

TEST(AlongAcross, StarboardOfAnAuvHeadingEastIsSouth) {
  double along = 0.0, across = 0.0;
  along_across(-1.0, 10.0, pose(0.0, 10.0, core::kPi / 2.0), along, across);
  EXPECT_NEAR(along, 0.0, 1e-12);
  EXPECT_NEAR(across, 1.0, 1e-12);
  along_across(0.0, 13.0, pose(0.0, 10.0, core::kPi / 2.0), along, across);
  EXPECT_NEAR(along, 3.0, 1e-12);
  EXPECT_NEAR(across, 0.0, 1e-12);
}

TEST(SidewaysError, EachRecoveryRunGetsItsOwnTrackOfTipAgainstDistance) {
  MissionLog log;
  // Attempt 1 (t 10..20): tip closes from 20 m to 10 m ahead, 0.5 m to starboard, then
  // RETURN; attempt 2 (t 30..40): from 20 m to 0 m on the axis, contact, captured.
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.1 * k;
    double tip_x = 30.0, tip_y = 0.0;
    if (t >= 10.0 && t < 20.0) {
      tip_x = 20.0 - (t - 10.0);
      tip_y = 0.5;
    } else if (t >= 30.0 && t < 40.0) {
      tip_x = 20.0 - 2.0 * (t - 30.0);
      tip_y = -0.05;
    }
    msg::SimTruth s = truth(t, tip_x + 5.0, tip_y, tip_x, tip_y);
    if (k == 400) {
      msg::ContactEvent contact;
      contact.stamp_ns(ns(39.95));
      contact.lateral_error_m(-0.05);
      contact.closing_speed_mps(0.4);
      contact.captured(true);
      s.contacts().push_back(contact);
    }
    log.truth.push_back(s);
  }
  log.mission = {
      mission_state(0.0, msg::IDLE, 0.0, 0),           mission_state(1.0, msg::TRANSIT, 1.0, 0),
      mission_state(10.0, msg::RECOVERY_RUN, 10.0, 1), mission_state(20.0, msg::RETURN, 20.0, 1),
      mission_state(30.0, msg::RECOVERY_RUN, 30.0, 2), mission_state(40.0, msg::CONFIRM, 40.0, 2),
      mission_state(45.0, msg::RECOVERED, 45.0, 2)};
  const MissionSeries series = compute_series(log);
  ASSERT_EQ(series.attempts.size(), 2u);
  const AttemptTrack& first = series.attempts[0];
  EXPECT_EQ(first.attempt, 1);
  EXPECT_EQ(first.ended_in, "RETURN");
  EXPECT_TRUE(first.from_truth);
  ASSERT_EQ(first.distance_m.size(), 100u);  // only the samples of the run
  EXPECT_NEAR(first.distance_m.front(), 20.0, 1e-9);
  EXPECT_NEAR(first.distance_m.back(), 10.1, 1e-9);
  for (double s : first.sideways_m) EXPECT_NEAR(s, 0.5, 1e-12);
  const AttemptTrack& second = series.attempts[1];
  EXPECT_EQ(second.attempt, 2);
  EXPECT_EQ(second.ended_in, "CONFIRM");
  EXPECT_NEAR(second.distance_m.back(), 0.2, 1e-9);
  for (double s : second.sideways_m) EXPECT_NEAR(s, -0.05, 1e-12);

  ASSERT_EQ(series.contacts.size(), 1u);
  EXPECT_EQ(series.contacts[0].attempt, 2);
  EXPECT_NEAR(series.contacts[0].sideways_m, -0.05, 1e-12);
  EXPECT_TRUE(series.summary.captured);
  EXPECT_EQ(series.summary.outcome, "RECOVERED");
  EXPECT_EQ(series.summary.attempts, 2);
  EXPECT_NEAR(series.summary.start_s, 1.0, 1e-9);
  EXPECT_NEAR(series.summary.mission_time_s, 44.0, 1e-9);
}

msg::NavState nav(std::uint64_t seq, double t_s, double x, double y, double psi, double u) {
  msg::NavState n;
  n.stamp_ns(ns(t_s));
  n.seq(seq);
  n.x_m(x);
  n.y_m(y);
  n.psi_rad(psi);
  n.u_mps(u);
  n.position_valid(true);
  n.heading_valid(true);
  n.velocity_valid(true);
  return n;
}

msg::GuidanceReference reference(std::uint64_t source_seq, double t_s, msg::MissionPhase phase,
                                 const std::string& law) {
  msg::GuidanceReference r;
  r.stamp_ns(ns(t_s));
  r.source_seq(source_seq);
  r.phase(phase);
  r.guidance_law(law);
  r.control_mode("pid_heading");
  msg::DemandBounds b;
  b.surge_min_pct(-60);
  b.surge_max_pct(60);
  b.sway_min_pct(-60);
  b.sway_max_pct(60);
  b.yaw_min_pct(-60);
  b.yaw_max_pct(60);
  r.bounds(b);
  return r;
}

TEST(HeadingError, UsesTheReferenceOfEachPhasesControlLaw) {
  MissionLog log;
  log.nav = {nav(1, 0.0, 0.0, 0.0, 0.0, 1.0), nav(2, 0.1, 0.0, 0.0, 0.1, 1.0),
             nav(3, 0.2, 0.0, 0.0, 0.2, -1.0), nav(4, 0.3, 0.0, 0.0, 0.0, 0.0)};
  // Transit (eq. 2.4): pure pursuit to a target due east -> psi_ref = 90 deg.
  msg::GuidanceReference transit = reference(1, 0.0, msg::TRANSIT, "transit_eq2.4");
  msg::Point2D east;
  east.x_m(0.0);
  east.y_m(50.0);
  transit.target(east);
  // Align (eq. 2.7): the target's heading, -30 deg.
  msg::GuidanceReference align = reference(2, 0.1, msg::ALIGN, "align_eq2.7");
  align.target_psi_rad(core::deg2rad(-30.0));
  // Recovery run (eq. 4.4): guidance's heading, 10 deg, and a speed reference -1.5 m/s.
  msg::GuidanceReference run = reference(3, 0.2, msg::RECOVERY_RUN, "speed_heading_eq4.4");
  run.heading_ref_rad(core::deg2rad(10.0));
  run.surge_speed_ref_mps(-1.5);
  // Idle: no reference.
  msg::GuidanceReference idle = reference(4, 0.3, msg::RECOVERED, "idle");
  log.reference = {transit, align, run, idle};
  const MissionSeries series = compute_series(log);
  ASSERT_EQ(series.heading_error_deg.value.size(), 4u);
  EXPECT_NEAR(series.heading_error_deg.value[0], 90.0, 1e-9);
  EXPECT_NEAR(series.heading_error_deg.value[1], -30.0 - core::rad2deg(0.1), 1e-9);
  EXPECT_NEAR(series.heading_error_deg.value[2], 10.0 - core::rad2deg(0.2), 1e-9);
  EXPECT_TRUE(std::isnan(series.heading_error_deg.value[3]));
  EXPECT_TRUE(std::isnan(series.surge_ref_mps.value[0]));
  EXPECT_NEAR(series.surge_ref_mps.value[2], -1.5, 1e-12);
}

TEST(RvMarker, IsTheAlignTargetJustBeforeEachRecoveryRun) {
  MissionLog log;
  log.truth = {truth(0.0, 0.0, 0.0, 0.0, 0.0)};
  msg::GuidanceReference a1 = reference(0, 1.0, msg::ALIGN, "align_eq2.7");
  msg::Point2D early, late;
  early.x_m(30.0);
  early.y_m(1.0);
  late.x_m(25.0);
  late.y_m(0.2);
  a1.target(early);
  msg::GuidanceReference a2 = reference(0, 2.0, msg::LOWER_STINGER, "align_eq2.7");
  a2.target(late);
  msg::GuidanceReference r = reference(0, 3.0, msg::RECOVERY_RUN, "speed_heading_eq4.4");
  log.reference = {a1, a2, r};
  log.mission = {mission_state(0.0, msg::ALIGN, 0.0, 0),
                 mission_state(3.0, msg::RECOVERY_RUN, 3.0, 1)};
  const MissionSeries series = compute_series(log);
  ASSERT_EQ(series.rv.size(), 1u);
  EXPECT_EQ(series.rv[0].attempt, 1);
  EXPECT_NEAR(series.rv[0].rv_north_m, 25.0, 1e-12);
  EXPECT_NEAR(series.rv[0].rv_east_m, 0.2, 1e-12);
  EXPECT_TRUE(series.rv[0].has_nose);
  EXPECT_NEAR(series.rv[0].nose_north_m, 0.0, 1e-12);
}

TEST(MissionFigures, WithoutMissionTopicsTheAttemptFigureIsOmittedAndSaysWhy) {
  MissionLog log;
  log.nav = {nav(1, 0.0, 0.0, 0.0, 0.0, 1.0), nav(2, 0.1, 0.1, 0.0, 0.0, 1.0)};
  const MissionSeries series = compute_series(log);
  EXPECT_FALSE(series.topics_missing.empty());
  EXPECT_EQ(series.usv_path_source, "nav/state");
  bool path_drawn = false, sideways_omitted = false;
  for (const PlannedFigure& f : mission_figures(series)) {
    if (f.figure.name == "path") path_drawn = f.omitted_because.empty();
    if (f.figure.name == "sideways_error") {
      sideways_omitted = f.omitted_because.find("no recovery run") != std::string::npos;
    }
  }
  EXPECT_TRUE(path_drawn);
  EXPECT_TRUE(sideways_omitted);
}

TEST(LoadMissionLog, ReadsTheStackTopicsByName) {
  // A recording with one encoded nav/state and one mission/state on their topic names.
  adapter::Recording recording;
  auto encode = [](auto sample) {
    typename idl::TypeSupport<decltype(sample)>::PubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(
        type.getSerializedSizeProvider(&sample)());
    EXPECT_TRUE(type.serialize(&sample, &payload));
    mcap::Message m;
    m.data.assign(reinterpret_cast<const char*>(payload.data), payload.length);
    return m;
  };
  recording.messages["nav/state"].push_back(encode(nav(7, 1.0, 3.0, 4.0, 0.0, 1.0)));
  recording.messages["mission/state"].push_back(encode(mission_state(1.0, msg::TRANSIT, 1.0, 0)));
  recording.messages["nav/state"].push_back(mcap::Message{});  // undecodable: skipped
  const MissionLog log = load_mission_log(recording);
  ASSERT_EQ(log.nav.size(), 1u);
  EXPECT_EQ(log.nav[0].seq(), 7u);
  EXPECT_EQ(log.mission.size(), 1u);
  EXPECT_TRUE(log.truth.empty());
}

}  // namespace
}  // namespace usv::report
