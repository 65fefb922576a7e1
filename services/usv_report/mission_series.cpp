#include "usv_report/mission_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "adapter/convert.hpp"
#include "control/reference.hpp"
#include "core/angles.hpp"
#include "dds/topics.hpp"
#include "guidance/guidance.hpp"
#include "mission/phase.hpp"

namespace usv::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double seconds(std::int64_t stamp_ns) { return static_cast<double>(stamp_ns) * 1e-9; }

std::string phase_text(msg::MissionPhase phase) {
  return mission::phase_name(adapter::from_msg(phase));
}

template <class T>
void first_last(const std::vector<T>& samples, std::int64_t& first, std::int64_t& last, bool& any) {
  for (const T& s : samples) {
    if (!any || s.stamp_ns() < first) first = s.stamp_ns();
    if (!any || s.stamp_ns() > last) last = s.stamp_ns();
    any = true;
  }
}

/// The sample of `path` nearest in time to t (path sorted by time, not empty).
const PathPoint& nearest(const std::vector<PathPoint>& path, double t_s) {
  auto it = std::lower_bound(path.begin(), path.end(), t_s,
                             [](const PathPoint& p, double t) { return p.t_s < t; });
  if (it == path.end()) return path.back();
  if (it == path.begin()) return *it;
  const auto before = std::prev(it);
  return (t_s - before->t_s) <= (it->t_s - t_s) ? *before : *it;
}

/// The attempt number in force at time t, from the phase changes.
int attempt_at(const std::vector<PhaseChange>& changes, double t_s) {
  int attempt = 0;
  for (const PhaseChange& c : changes) {
    if (c.t_s > t_s) break;
    attempt = c.attempt;
  }
  return attempt;
}

bool is_terminal(const std::string& phase) {
  return phase == mission::phase_name(mission::Phase::kRecovered) ||
         phase == mission::phase_name(mission::Phase::kSafeStop);
}

}  // namespace

MissionLog load_mission_log(const adapter::Recording& recording) {
  namespace t = dds::topics;
  MissionLog log;
  log.nav = recording.all<msg::NavState>(t::kNavState.name);
  log.auv = recording.all<msg::AuvState>(t::kAuvState.name);
  log.reference = recording.all<msg::GuidanceReference>(t::kGuidanceReference.name);
  log.control_demand = recording.all<msg::ThrustDemand>(t::kControlThrustDemand.name);
  log.jet_demand = recording.all<msg::ThrustDemand>(t::kJetThrustDemand.name);
  log.jet_status = recording.all<msg::JetStatus>(t::kJetStatus.name);
  log.mission = recording.all<msg::MissionState>(t::kMissionState.name);
  log.stinger = recording.all<msg::StingerState>(t::kStingerState.name);
  log.stinger_command = recording.all<msg::StingerCommand>(t::kStingerCommand.name);
  log.truth = recording.all<msg::SimTruth>(t::kSimTruth.name);
  return log;
}

void along_across(double north_m, double east_m, const msg::Pose2D& nose, double& along_m,
                  double& across_m) {
  const double dx = north_m - nose.x_m();
  const double dy = east_m - nose.y_m();
  const double c = std::cos(nose.psi_rad());
  const double s = std::sin(nose.psi_rad());
  along_m = c * dx + s * dy;
  across_m = -s * dx + c * dy;
}

std::vector<PhaseChange> phase_changes(const std::vector<msg::MissionState>& mission, double t0_s) {
  std::vector<PhaseChange> changes;
  const msg::MissionState* previous = nullptr;
  for (const msg::MissionState& m : mission) {
    if (previous != nullptr && previous->phase() == m.phase() &&
        previous->attempt() == m.attempt()) {
      continue;
    }
    PhaseChange c;
    // The phase began at phase_since_ns (a 1 Hz report may come later than the change).
    const std::int64_t since = m.phase_since_ns() > 0 ? m.phase_since_ns() : m.stamp_ns();
    c.t_s = seconds(since) - t0_s;
    c.from = previous ? phase_text(previous->phase()) : "";
    c.to = phase_text(m.phase());
    c.attempt = static_cast<int>(m.attempt());
    c.reason = m.reason();
    changes.push_back(c);
    previous = &m;
  }
  return changes;
}

MissionSeries compute_series(const MissionLog& log) {
  MissionSeries out;
  namespace t = dds::topics;
  auto note_missing = [&](bool empty, const char* topic) {
    if (empty) out.topics_missing.push_back(topic);
  };
  note_missing(log.nav.empty(), t::kNavState.name);
  note_missing(log.auv.empty(), t::kAuvState.name);
  note_missing(log.reference.empty(), t::kGuidanceReference.name);
  note_missing(log.control_demand.empty(), t::kControlThrustDemand.name);
  note_missing(log.jet_demand.empty(), t::kJetThrustDemand.name);
  note_missing(log.jet_status.empty(), t::kJetStatus.name);
  note_missing(log.mission.empty(), t::kMissionState.name);
  note_missing(log.stinger.empty(), t::kStingerState.name);
  note_missing(log.stinger_command.empty(), t::kStingerCommand.name);
  note_missing(log.truth.empty(), t::kSimTruth.name);

  // Time base: the first stamp, rounded down to a whole second (a simulated clock that starts
  // at 0 keeps its own times, as usv-stack prints them).
  std::int64_t first = 0, last = 0;
  bool any = false;
  first_last(log.nav, first, last, any);
  first_last(log.auv, first, last, any);
  first_last(log.reference, first, last, any);
  first_last(log.control_demand, first, last, any);
  first_last(log.jet_demand, first, last, any);
  first_last(log.jet_status, first, last, any);
  first_last(log.mission, first, last, any);
  first_last(log.stinger, first, last, any);
  first_last(log.truth, first, last, any);
  out.t0_s = any ? std::floor(seconds(first)) : 0.0;
  const double t0 = out.t0_s;
  auto rel = [t0](std::int64_t stamp_ns) { return seconds(stamp_ns) - t0; };
  out.summary.duration_s = any ? seconds(last) - seconds(first) : 0.0;

  // Paths.
  if (!log.truth.empty()) {
    out.usv_path_source = t::kSimTruth.name;
    out.auv_path_source = t::kSimTruth.name;
    for (const msg::SimTruth& s : log.truth) {
      out.usv_path.push_back({rel(s.stamp_ns()), s.usv_eta().x_m(), s.usv_eta().y_m()});
      out.auv_path.push_back({rel(s.stamp_ns()), s.auv_pose().x_m(), s.auv_pose().y_m()});
    }
  } else {
    out.usv_path_source = t::kNavState.name;
    for (const msg::NavState& n : log.nav) {
      if (n.position_valid()) out.usv_path.push_back({rel(n.stamp_ns()), n.x_m(), n.y_m()});
    }
    out.auv_path_source = t::kAuvState.name;
    for (const msg::AuvState& a : log.auv) {
      if (a.valid()) out.auv_path.push_back({rel(a.stamp_ns()), a.pose().x_m(), a.pose().y_m()});
    }
  }
  auto by_time = [](const PathPoint& a, const PathPoint& b) { return a.t_s < b.t_s; };
  std::stable_sort(out.usv_path.begin(), out.usv_path.end(), by_time);
  std::stable_sort(out.auv_path.begin(), out.auv_path.end(), by_time);

  // Phase changes, placed on the path.
  out.phase_changes = phase_changes(log.mission, t0);
  for (PhaseChange& c : out.phase_changes) {
    if (out.usv_path.empty()) break;
    const PathPoint& p = nearest(out.usv_path, c.t_s);
    c.has_position = true;
    c.north_m = p.north_m;
    c.east_m = p.east_m;
  }

  // Heading error and speed reference per control law (the nav sample each reference was
  // computed from is the one with seq == source_seq).
  std::map<std::uint64_t, const msg::NavState*> nav_by_seq;
  for (const msg::NavState& n : log.nav) nav_by_seq[n.seq()] = &n;
  for (const msg::GuidanceReference& m : log.reference) {
    const double t_s = rel(m.stamp_ns());
    control::Reference r;
    if (!adapter::from_msg(m, r).empty()) continue;
    const auto nav_it = nav_by_seq.find(m.source_seq());
    const msg::NavState* nav = nav_it == nav_by_seq.end() ? nullptr : nav_it->second;
    double psi_ref = kNaN;
    switch (r.law) {
      case control::ControlLaw::kTransit:
      case control::ControlLaw::kApproach:
        if (nav) {
          psi_ref = guidance::pure_pursuit_heading(nav->x_m(), nav->y_m(), m.target().x_m(),
                                                   m.target().y_m());
        }
        break;
      case control::ControlLaw::kAlign:
        psi_ref = m.target_psi_rad();
        break;
      case control::ControlLaw::kSpeedHeading:
        psi_ref = m.heading_ref_rad();
        break;
      case control::ControlLaw::kIdle:
        break;
    }
    const double error = (nav && std::isfinite(psi_ref) && nav->heading_valid())
                             ? core::rad2deg(core::ssa(psi_ref - nav->psi_rad()))
                             : kNaN;
    out.heading_error_deg.add(t_s, error);
    out.surge_ref_mps.add(
        t_s, r.law == control::ControlLaw::kSpeedHeading ? m.surge_speed_ref_mps() : kNaN);
  }

  // Demands: what reached the jets, or the controller's when the gateway is not recorded.
  const auto& demands = log.jet_demand.empty() ? log.control_demand : log.jet_demand;
  for (const msg::ThrustDemand& d : demands) {
    out.yaw_demand_pct.add(rel(d.stamp_ns()), d.yaw_pct());
    out.surge_demand_pct.add(rel(d.stamp_ns()), d.surge_pct());
  }

  for (const msg::NavState& n : log.nav) {
    if (!n.velocity_valid()) continue;
    out.surge_mps.add(rel(n.stamp_ns()), n.u_mps());
    out.sway_mps.add(rel(n.stamp_ns()), n.v_mps());
    out.yaw_rate_degps.add(rel(n.stamp_ns()), core::rad2deg(n.r_radps()));
  }

  // RV markers: the align target just before each recovery run.
  const msg::GuidanceReference* last_align = nullptr;
  auto add_rv = [&](const msg::GuidanceReference& ref, int attempt) {
    RvMarker rv;
    rv.attempt = attempt;
    rv.t_s = rel(ref.stamp_ns());
    rv.rv_north_m = ref.target().x_m();
    rv.rv_east_m = ref.target().y_m();
    if (!out.auv_path.empty()) {
      const PathPoint& nose = nearest(out.auv_path, rv.t_s);
      rv.nose_north_m = nose.north_m;
      rv.nose_east_m = nose.east_m;
      rv.has_nose = true;
    }
    out.rv.push_back(rv);
  };
  for (const msg::GuidanceReference& m : log.reference) {
    if (m.phase() == msg::ALIGN || m.phase() == msg::LOWER_STINGER) {
      last_align = &m;
    } else if (m.phase() == msg::RECOVERY_RUN && last_align != nullptr) {
      add_rv(*last_align, attempt_at(out.phase_changes, rel(m.stamp_ns())));
      last_align = nullptr;
    }
  }
  if (out.rv.empty() && last_align != nullptr) {
    add_rv(*last_align, attempt_at(out.phase_changes, rel(last_align->stamp_ns())));
  }

  // Recovery attempts: the Stinger tip relative to the AUV nose during each recovery run.
  const std::string run = mission::phase_name(mission::Phase::kRecoveryRun);
  for (std::size_t i = 0; i < out.phase_changes.size(); ++i) {
    const PhaseChange& c = out.phase_changes[i];
    if (c.to != run) continue;
    AttemptTrack track;
    track.attempt = c.attempt;
    track.start_s = c.t_s;
    const bool has_next = i + 1 < out.phase_changes.size();
    track.end_s = has_next ? out.phase_changes[i + 1].t_s : std::numeric_limits<double>::max();
    track.ended_in = has_next ? out.phase_changes[i + 1].to : "";
    if (!log.truth.empty()) {
      track.from_truth = true;
      for (const msg::SimTruth& s : log.truth) {
        const double t_s = rel(s.stamp_ns());
        if (t_s < track.start_s || t_s >= track.end_s) continue;
        double along = 0.0, across = 0.0;
        along_across(s.stinger_tip().x_m(), s.stinger_tip().y_m(), s.auv_pose(), along, across);
        track.distance_m.push_back(along);
        track.sideways_m.push_back(across);
      }
    } else {
      // Without ground truth: the USV's navigated position against the tracked AUV.
      std::size_t a = 0;
      for (const msg::NavState& n : log.nav) {
        const double t_s = rel(n.stamp_ns());
        if (t_s < track.start_s || t_s >= track.end_s || !n.position_valid()) continue;
        while (a + 1 < log.auv.size() && log.auv[a + 1].stamp_ns() <= n.stamp_ns()) ++a;
        if (a >= log.auv.size() || !log.auv[a].valid()) continue;
        double along = 0.0, across = 0.0;
        along_across(n.x_m(), n.y_m(), log.auv[a].pose(), along, across);
        track.distance_m.push_back(along);
        track.sideways_m.push_back(across);
      }
    }
    if (!has_next) track.end_s = any ? seconds(last) - t0 : track.start_s;
    out.attempts.push_back(std::move(track));
  }

  for (const msg::SimTruth& s : log.truth) {
    for (const msg::ContactEvent& e : s.contacts()) {
      Contact c;
      c.t_s = rel(e.stamp_ns());
      c.attempt = attempt_at(out.phase_changes, c.t_s);
      c.sideways_m = e.lateral_error_m();
      c.closing_speed_mps = e.closing_speed_mps();
      c.captured = e.captured();
      out.summary.captured = out.summary.captured || c.captured;
      out.contacts.push_back(c);
    }
  }

  // Stinger and jets.
  for (const msg::StingerState& s : log.stinger) {
    out.stinger_fraction.add(rel(s.stamp_ns()), s.submerged_fraction());
  }
  for (const msg::StingerCommand& c : log.stinger_command) {
    out.stinger_lower_commanded.add(rel(c.stamp_ns()), c.request() == msg::STINGER_LOWER ? 1 : 0);
  }
  for (const msg::JetStatus& j : log.jet_status) {
    const double t_s = rel(j.stamp_ns());
    out.jet_rpm_port.add(t_s, j.port().rpm());
    out.jet_rpm_starboard.add(t_s, j.starboard().rpm());
    out.jet_nozzle_port_pct.add(t_s, j.port().nozzle_pct());
    out.jet_nozzle_starboard_pct.add(t_s, j.starboard().nozzle_pct());
    out.jet_bucket_port_pct.add(t_s, j.port().bucket_pct());
    out.jet_bucket_starboard_pct.add(t_s, j.starboard().bucket_pct());
    out.jet_armed.add(t_s, j.armed() ? 1 : 0);
    out.jet_tripped.add(t_s, j.tripped() ? 1 : 0);
  }

  // Summary.
  if (!log.mission.empty()) out.summary.outcome = phase_text(log.mission.back().phase());
  for (const msg::MissionState& m : log.mission) {
    out.summary.attempts = std::max(out.summary.attempts, static_cast<int>(m.attempt()));
  }
  const std::string idle = mission::phase_name(mission::Phase::kIdle);
  for (const PhaseChange& c : out.phase_changes) {
    if (out.summary.start_s < 0.0 && c.to != idle) out.summary.start_s = c.t_s;
    if (is_terminal(c.to) && out.summary.start_s >= 0.0) {
      out.summary.mission_time_s = c.t_s - out.summary.start_s;
      break;
    }
  }
  return out;
}

}  // namespace usv::report
