#pragma once
// What the mission report plots, computed from a recording without any plotting: the series
// behind the thesis's figures 5.11-5.13 and 5.18 (path with phase changes, heading error and
// yaw demand, surge speed and demand, velocities), the sideways error against the distance to
// the AUV in each recovery attempt, the Stinger and jet states, and the summary numbers.
//
// Times are seconds of the stack clock (message stamp_ns) from the first stamp of the
// recording. Positions are local NED: x north, y east [m].
#include <cstdint>
#include <string>
#include <vector>

#include "adapter/recording.hpp"
#include "usv_idl/types.hpp"

namespace usv::report {

/// The typed topics the report reads, each in recording order.
struct MissionLog {
  std::vector<msg::NavState> nav;                    // nav/state
  std::vector<msg::AuvState> auv;                    // auv/state
  std::vector<msg::GuidanceReference> reference;     // guidance/reference
  std::vector<msg::ThrustDemand> control_demand;     // control/thrust_demand
  std::vector<msg::ThrustDemand> jet_demand;         // jet/thrust_demand
  std::vector<msg::JetStatus> jet_status;            // jet/status
  std::vector<msg::MissionState> mission;            // mission/state
  std::vector<msg::StingerState> stinger;            // stinger/state
  std::vector<msg::StingerCommand> stinger_command;  // stinger/command
  std::vector<msg::SimTruth> truth;                  // sim/truth (simulation only)
};

/// Reads the report's topics from a recording (a topic that is absent stays empty).
MissionLog load_mission_log(const adapter::Recording& recording);

/// Values against time; a NaN value is a gap (e.g. no reference in that phase).
struct TimeSeries {
  std::vector<double> t_s;
  std::vector<double> value;
  void add(double t, double v) {
    t_s.push_back(t);
    value.push_back(v);
  }
  bool empty() const { return t_s.empty(); }
};

struct PathPoint {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
};

/// A change of mission phase or attempt, where the USV was at that moment.
struct PhaseChange {
  double t_s = 0.0;
  std::string from;  // "" for the first phase of the recording
  std::string to;
  int attempt = 0;
  std::string reason;
  bool has_position = false;
  double north_m = 0.0;
  double east_m = 0.0;
};

/// The RV pose guidance aligned on before a recovery run, and the line from it to the AUV
/// nose that the run follows (section 2.3; with the RV line of section 6.3 the RV point is
/// where on the line the USV aligned).
struct RvMarker {
  int attempt = 0;
  double t_s = 0.0;
  double rv_north_m = 0.0, rv_east_m = 0.0;
  double nose_north_m = 0.0, nose_east_m = 0.0;
  bool has_nose = false;
};

/// One recovery attempt (a RECOVERY_RUN phase): the Stinger tip relative to the AUV nose.
struct AttemptTrack {
  int attempt = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  std::string ended_in;            // the phase that followed (CONFIRM, RETURN, ...)
  std::vector<double> distance_m;  // tip ahead of the nose along the AUV axis [m]
  std::vector<double> sideways_m;  // tip to starboard of the AUV axis [m]
  bool from_truth = false;         // sim/truth tip and nose; else nav/state and auv/state
};

struct Contact {
  double t_s = 0.0;
  int attempt = 0;
  double sideways_m = 0.0;
  double closing_speed_mps = 0.0;
  bool captured = false;
};

struct MissionSummary {
  std::string outcome;  // the last mission phase, e.g. RECOVERED, SAFE_STOP
  int attempts = 0;
  double duration_s = 0.0;       // first to last stamp of the recording
  double mission_time_s = -1.0;  // leaving IDLE to the terminal phase; -1 if not terminal
  double start_s = -1.0;         // leaving IDLE
  bool captured = false;         // the simulator says the AUV hooked on
};

struct MissionSeries {
  double t0_s = 0.0;  // stack-clock time of t = 0 [s]
  std::vector<std::string> topics_missing;

  std::vector<PathPoint> usv_path;  // from sim/truth when there, else nav/state
  std::string usv_path_source;
  std::vector<PathPoint> auv_path;  // AUV nose
  std::string auv_path_source;
  std::vector<PhaseChange> phase_changes;
  std::vector<RvMarker> rv;

  // Figure 5.12: heading error e_psi = ssa(psi_ref - psi), the reference being the one the
  // phase's control law used (pure pursuit to the target in transit/approach, eq. 2.4/2.6; the
  // target heading in align, eq. 2.7; guidance's heading in the recovery run, eq. 4.4).
  TimeSeries heading_error_deg;
  TimeSeries yaw_demand_pct;  // as sent to the jets (jet/thrust_demand), else control's
  // Figure 5.13.
  TimeSeries surge_mps;
  TimeSeries surge_ref_mps;  // NaN where the phase has no speed reference
  TimeSeries surge_demand_pct;
  // Figure 5.18.
  TimeSeries sway_mps;
  TimeSeries yaw_rate_degps;

  std::vector<AttemptTrack> attempts;
  std::vector<Contact> contacts;

  TimeSeries stinger_fraction;         // stinger/state, 0 raised .. 1 submerged
  TimeSeries stinger_lower_commanded;  // stinger/command: 1 lower, 0 raise
  TimeSeries jet_rpm_port, jet_rpm_starboard;
  TimeSeries jet_nozzle_port_pct, jet_nozzle_starboard_pct;
  TimeSeries jet_bucket_port_pct, jet_bucket_starboard_pct;
  TimeSeries jet_armed, jet_tripped;  // 1 / 0

  MissionSummary summary;
};

/// Computes every series of the report from the typed topics.
MissionSeries compute_series(const MissionLog& log);

/// The phase changes of a mission/state stream: one entry whenever the phase or the attempt
/// differs from the previous sample (the first sample gives the initial phase, from "").
/// Times are relative to t0_s.
std::vector<PhaseChange> phase_changes(const std::vector<msg::MissionState>& mission, double t0_s);

/// Coordinates of a point relative to the AUV nose: along its axis (positive ahead of the
/// nose) and across it (positive to starboard), as the simulator judges contacts.
void along_across(double north_m, double east_m, const msg::Pose2D& nose, double& along_m,
                  double& across_m);

}  // namespace usv::report
