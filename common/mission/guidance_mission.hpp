#pragma once
// Guidance and the mission state machine (figure 4.1 with the additions of section 6.3), one
// call per nav sample. It decides the phase, hands the controller its reference (law, targets,
// demand bounds, active model) and commands the Stinger:
//
//   IDLE -> TRANSIT (eq. 2.4 along the zone waypoints) -> APPROACH (eq. 2.6 to the RV point or
//   RV line) -> ALIGN (eq. 2.7 until table 2.6's 1.2 m / 2.9 deg hold) -> LOWER_STINGER (hold,
//   wait until submerged) -> RECOVERY_RUN (eq. 4.4 reversing, ILOS eq. 5.2, pure pursuit near
//   the AUV) -> CONFIRM (drive slowly forward; the distance to the AUV stays constant) ->
//   RECOVERED (raise, stop).
//   An attempt aborts to RETURN when the predicted sideways error at contact or a change of the
//   AUV's pose passes its threshold, or when confirmation fails; RETURN goes back to the RV
//   point and retries; after max_attempts, SAFE_STOP. Every transition carries its reason.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "config/schema.hpp"
#include "control/low_pass.hpp"
#include "control/preset.hpp"
#include "control/reference.hpp"
#include "guidance/guidance.hpp"
#include "mission/auv_tracker.hpp"
#include "mission/phase.hpp"
#include "model/vessel_model.hpp"

namespace usv::mission {

enum class StingerCommand : std::uint8_t { kNone = 0, kLower = 1, kRaise = 2 };

struct MissionParams {
  double waypoint_accept_m;      // an intermediate waypoint counts as reached within this
  double approach_switch_m;      // TRANSIT -> APPROACH within this distance of the RV point
  double align_switch_m;         // APPROACH -> ALIGN within this distance
  double align_exit_m;           // ALIGN -> APPROACH when the USV drifts this far off
  double align_position_m;       // table 2.6, WP 5: 1.2 m
  double align_heading_deg;      // table 2.6, WP 5: 2.9 deg
  double align_dwell_s;          // the thresholds must hold this long
  bool rv_line;                  // section 6.3: align anywhere on the RV line
  double rv_line_half_length_m;  // the RV line spans rv_distance +- this
  double rv_lateral_offset_m;    // RV point shifted to starboard of the AUV axis (fig. 5.10)
  double contact_m;              // tip within this of the nose plane: contact, CONFIRM
  double abort_sideways_m;       // abort when the predicted sideways error at contact exceeds it
  double abort_window_far_m;     // ... evaluated while the tip is closer than this
  double abort_window_near_m;    // ... and farther than this
  double abort_rate_time_constant_s;
  double abort_horizon_s;  // longest extrapolation of the slow cross-track motion  // low-pass on
                           // the cross-track rate (averages out waves)
  double abort_auv_heading_deg;  // abort when the AUV turned this much since the attempt began
  double abort_auv_shift_m;      // ... or moved this far off its drift since then
  double attempt_timeout_s;      // an attempt (recovery run) longer than this aborts
  double confirm_speed_m_s;      // CONFIRM: slow forward speed reference
  double confirm_settle_s;       // CONFIRM: time to stop and reverse before judging
  double confirm_duration_s;     // CONFIRM: how long the distance must stay constant
  int confirm_min_fixes;         // CONFIRM: AUV fixes needed to judge
  double confirm_tolerance_m;    // CONFIRM: allowed change of the tip-to-nose distance
  int max_attempts;              // then SAFE_STOP
  double mission_timeout_s;      // then SAFE_STOP
  double idle_radius_m;          // RETURN/CONFIRM inside this radius: demands held at idle
  double heading_rate_time_constant_s;  // low-pass on the finite-difference psi_ref_dot
};
void declare(config::Schema& schema, MissionParams& params);

struct MissionInput {
  core::TimeNs t_ns = 0;
  control::VesselState usv;       // from the nav_ingest filter
  AuvEstimate auv;                // from the auv_tracker
  double stinger_fraction = 0.0;  // 0 raised .. 1 submerged (stinger/state)
};

/// Quantities the mission computed, for logs, tests and campaign statistics.
struct MissionDiagnostics {
  double tip_along_m = 0.0;  // tip ahead of the AUV nose along the AUV axis
  double tip_cross_m = 0.0;  // tip to starboard of the AUV axis
  double predicted_sideways_m = 0.0;
  double distance_to_target_m = 0.0;
  double distance_to_auv_m = 0.0;  // USV origin to AUV nose
};

struct MissionOutput {
  Phase phase = Phase::kIdle;
  int attempt = 0;
  control::Reference reference;
  StingerCommand stinger = StingerCommand::kNone;
  std::optional<Transition> transition;  // set on the tick a transition happened
  bool plan_requested = false;           // entering TRANSIT/RETURN: a new path is wanted
  MissionDiagnostics diagnostics;
};

class GuidanceMission {
 public:
  GuidanceMission(const MissionParams& params, const control::ControlPreset& preset,
                  const model::StingerParams& stinger);
  MissionOutput step(const MissionInput& input);
  /// Initial-phase waypoints (figure 4.2 zones / the planner); the last one is the RV point
  /// and is kept up to date with the AUV. Empty: straight at the RV point.
  void set_path(const std::vector<core::Pose2D>& waypoints);
  Phase phase() const { return phase_; }
  int attempt() const { return attempt_; }
  const std::vector<Transition>& transitions() const { return transitions_; }
  /// The RV pose the mission aims for now (RV point, offset applied).
  core::Pose2D rv_pose(const core::Pose2D& auv_nose) const;
  /// The Stinger tip in NED for a USV pose.
  core::Pose2D tip_of(const core::Pose2D& usv) const;

 private:
  void enter(Phase to, const MissionInput& in, const std::string& reason, MissionOutput& out);
  control::DemandLimits limits_for(Phase phase, double distance_to_auv_m) const;
  core::Pose2D align_target(const MissionInput& in) const;
  double recovery_heading(const MissionInput& in, double dt_s, MissionDiagnostics& diag);

  MissionParams params_;
  control::ControlPreset preset_;
  model::StingerParams stinger_;
  guidance::NonlinearIlos ilos_;
  control::LowPassFilter heading_rate_filter_;
  control::LowPassFilter cross_rate_filter_;
  control::LowPassFilter cross_filter_;
  control::LowPassFilter sideslip_filter_;  // deviation of the sideslip from pure reversing

  Phase phase_ = Phase::kIdle;
  int attempt_ = 0;
  std::uint32_t phase_sequence_ = 0;
  core::TimeNs phase_entered_ns_ = 0;
  core::TimeNs previous_ns_ = 0;
  bool has_previous_ = false;
  std::vector<core::Pose2D> path_;
  std::size_t waypoint_index_ = 0;
  core::TimeNs align_ok_since_ns_ = -1;
  core::Pose2D attempt_auv_;  // AUV nose at the start of the attempt
  double attempt_auv_vn_ = 0.0, attempt_auv_ve_ = 0.0;
  core::TimeNs attempt_start_ns_ = 0;
  double confirm_distance_m_ = -1.0;  // at the first fix after settling; -1: not yet
  int confirm_fixes_ = 0;
  core::TimeNs confirm_last_fix_ns_ = 0;
  std::deque<std::pair<core::TimeNs, core::Pose2D>> tip_history_;  // to meet fixes in time
  // The sines and cosines of the USV heading, of the AUV heading and of its starboard normal:
  // a step asks for each several times (the tip, the RV point, the RV line, the abort check).
  // A cache behind const methods: one thread at a time uses a mission, as every caller does.
  mutable core::SinCosMemo usv_heading_;
  mutable core::SinCosMemo auv_heading_;
  mutable core::SinCosMemo auv_starboard_;
  double confirm_heading_rad_ = 0.0;
  bool has_previous_heading_ref_ = false;
  double previous_heading_ref_ = 0.0;
  std::vector<Transition> transitions_;
};

}  // namespace usv::mission
