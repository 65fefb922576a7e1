#include "mission/guidance_mission.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace usv::mission {

void declare(config::Schema& s, MissionParams& p) {
  s.number("waypoint_accept_m", p.waypoint_accept_m, 15.0, {1.0, 200.0}, "m",
           "an intermediate initial-phase waypoint is reached within this (table 2.6)");
  s.number("approach_switch_m", p.approach_switch_m, 30.0, {1.0, 500.0}, "m",
           "TRANSIT -> APPROACH (eq. 2.4 -> eq. 2.6) within this distance of the RV point");
  s.number("align_switch_m", p.align_switch_m, 5.0, {0.5, 100.0}, "m",
           "APPROACH -> ALIGN (eq. 2.6 -> eq. 2.7) within this distance");
  s.number("align_exit_m", p.align_exit_m, 15.0, {1.0, 200.0}, "m",
           "ALIGN -> APPROACH when the USV is this far from the RV pose");
  s.number("align_position_m", p.align_position_m, 1.2, {0.05, 50.0}, "m",
           "alignment position threshold (table 2.6, WP 5)");
  s.number("align_heading_deg", p.align_heading_deg, 2.9, {0.1, 45.0}, "deg",
           "alignment heading threshold (table 2.6, WP 5)");
  s.number("align_dwell_s", p.align_dwell_s, 2.0, {0.0, 120.0}, "s",
           "the alignment thresholds must hold this long");
  s.number("rv_line_half_length_m", p.rv_line_half_length_m, 20.0, {0.0, 200.0}, "m",
           "the RV line spans the RV distance +- this");
  s.number("rv_lateral_offset_m", p.rv_lateral_offset_m, 0.0, {-50.0, 50.0}, "m",
           "RV point shifted to starboard of the AUV axis (hard conditions, figure 5.10)");
  s.number("contact_m", p.contact_m, 0.05, {-2.0, 5.0}, "m",
           "the tip within this of the AUV nose plane counts as contact");
  s.number("abort_sideways_m", p.abort_sideways_m, 1.0, {0.05, 20.0}, "m",
           "abort when the predicted sideways error at contact exceeds this (section 6.3)");
  s.number("abort_window_far_m", p.abort_window_far_m, 12.0, {0.0, 200.0}, "m",
           "the abort check runs while the tip is closer to the AUV than this");
  s.number("abort_window_near_m", p.abort_window_near_m, 5.0, {0.0, 100.0}, "m",
           "... and farther than this");
  s.number("abort_rate_time_constant_s", p.abort_rate_time_constant_s, 3.0, {0.0, 60.0}, "s",
           "low-pass on the tip's cross-track rate for the abort prediction (averages waves)");
  s.number("abort_horizon_s", p.abort_horizon_s, 3.0, {0.0, 60.0}, "s",
           "longest extrapolation of the slow cross-track motion for the abort prediction");
  s.number("abort_auv_heading_deg", p.abort_auv_heading_deg, 8.0, {0.1, 180.0}, "deg",
           "abort when the AUV heading changed this much during the attempt (section 6.3)");
  s.number("abort_auv_shift_m", p.abort_auv_shift_m, 3.0, {0.1, 100.0}, "m",
           "abort when the AUV moved this far off its drift during the attempt");
  s.number("attempt_timeout_s", p.attempt_timeout_s, 240.0, {1.0, 3600.0}, "s",
           "a recovery run longer than this aborts");
  s.number("confirm_speed_m_s", p.confirm_speed_m_s, 0.3, {0.0, 2.0}, "m/s",
           "confirmation: slow forward speed (section 6.3)");
  s.number("confirm_settle_s", p.confirm_settle_s, 4.0, {0.0, 60.0}, "s",
           "confirmation: time to stop reversing and start forward before judging");
  s.number("confirm_duration_s", p.confirm_duration_s, 10.0, {0.5, 300.0}, "s",
           "confirmation: the distance to the AUV must stay constant this long");
  s.integer("confirm_min_fixes", p.confirm_min_fixes, 3, {1, 1000}, "-",
            "confirmation: AUV fixes that must agree before declaring the AUV latched");
  s.number("confirm_tolerance_m", p.confirm_tolerance_m, 0.7, {0.01, 20.0}, "m",
           "confirmation: allowed change of the tip-to-nose distance");
  s.integer("max_attempts", p.max_attempts, 3, {1, 100}, "-",
            "recovery attempts before the safe stop (figure 4.1)");
  s.number("mission_timeout_s", p.mission_timeout_s, 2400.0, {10.0, 86400.0}, "s",
           "mission time limit, then the safe stop");
  s.number("idle_radius_m", p.idle_radius_m, 15.0, {0.0, 200.0}, "m",
           "RETURN and CONFIRM inside this distance of the AUV keep the jets at idle (2.1.2)");
  s.number("heading_rate_time_constant_s", p.heading_rate_time_constant_s, 1.0, {0.0, 30.0}, "s",
           "low-pass on psi_ref_dot from differencing psi_ref (eq. 4.4)");
}

namespace {
// Demands that keep the jets at idle RPM (sections 2.1.2 and 3.2.1).
constexpr control::DemandLimits kIdleLimits{60.0, 30.0, 50.0};

double distance(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }
}  // namespace

GuidanceMission::GuidanceMission(const MissionParams& params, const control::ControlPreset& preset,
                                 const model::StingerParams& stinger)
    : params_(params),
      preset_(preset),
      stinger_(stinger),
      ilos_(preset.ilos),
      heading_rate_filter_(params.heading_rate_time_constant_s),
      cross_rate_filter_(params.abort_rate_time_constant_s),
      cross_filter_(params.abort_rate_time_constant_s),
      sideslip_filter_(preset.guidance.sideslip_time_constant_s) {}

void GuidanceMission::set_path(const std::vector<core::Pose2D>& waypoints) {
  path_ = waypoints;
  waypoint_index_ = 0;
}

core::Pose2D GuidanceMission::rv_pose(const core::Pose2D& auv_nose) const {
  core::Pose2D rv = guidance::rendezvous_point(auv_nose, auv_heading_.of(auv_nose.psi_rad),
                                               preset_.rv_distance_m);
  // Starboard of the AUV axis is the heading rotated by +90 deg (NED, clockwise).
  const core::SinCos starboard = auv_starboard_.of(auv_nose.psi_rad + core::kPi / 2.0);
  rv.x_m += params_.rv_lateral_offset_m * starboard.cos;
  rv.y_m += params_.rv_lateral_offset_m * starboard.sin;
  return rv;
}

core::Pose2D GuidanceMission::tip_of(const core::Pose2D& usv) const {
  const core::SinCos heading = usv_heading_.of(usv.psi_rad);
  const double c = heading.cos;
  const double s = heading.sin;
  return core::Pose2D{usv.x_m + c * stinger_.tip_offset_x_m - s * stinger_.tip_offset_y_m,
                      usv.y_m + s * stinger_.tip_offset_x_m + c * stinger_.tip_offset_y_m,
                      usv.psi_rad};
}

core::Pose2D GuidanceMission::align_target(const MissionInput& in) const {
  const core::Pose2D rv = rv_pose(in.auv.nose);
  if (!preset_.guidance.rv_line) return rv;
  // Section 6.3: the RV line through the (offset) RV point along the AUV axis.
  const core::Pose2D rv_on_axis = guidance::rendezvous_point(
      in.auv.nose, auv_heading_.of(in.auv.nose.psi_rad), preset_.rv_distance_m);
  core::Pose2D offset_nose = in.auv.nose;
  offset_nose.x_m += rv.x_m - rv_on_axis.x_m;
  offset_nose.y_m += rv.y_m - rv_on_axis.y_m;
  guidance::RvLine line{offset_nose, preset_.rv_distance_m - params_.rv_line_half_length_m,
                        preset_.rv_distance_m + params_.rv_line_half_length_m};
  return line.closest_point(in.usv.eta.x_m, in.usv.eta.y_m);
}

control::DemandLimits GuidanceMission::limits_for(Phase phase, double distance_to_auv_m) const {
  switch (phase) {
    case Phase::kTransit:
      return preset_.transit_limits;
    case Phase::kReturn:
      return distance_to_auv_m < params_.idle_radius_m ? kIdleLimits : preset_.transit_limits;
    case Phase::kApproach:
    case Phase::kAlign:
    case Phase::kLowerStinger:
      return preset_.near_limits;
    case Phase::kRecoveryRun:
      return preset_.recovery_limits;
    case Phase::kConfirm: {
      const control::DemandLimits& r = preset_.recovery_limits;
      return control::DemandLimits{std::min(r.surge_pct, kIdleLimits.surge_pct),
                                   std::min(r.sway_pct, kIdleLimits.sway_pct),
                                   std::min(r.yaw_pct, kIdleLimits.yaw_pct)};
    }
    default:
      return control::DemandLimits{0.0, 0.0, 0.0};
  }
}

void GuidanceMission::enter(Phase to, const MissionInput& in, const std::string& reason,
                            MissionOutput& out) {
  Transition t{in.t_ns, phase_, to, attempt_, reason};
  if (to == Phase::kRecoveryRun) {
    ++attempt_;
    t.attempt = attempt_;
    attempt_auv_ = in.auv.nose;
    attempt_auv_vn_ = in.auv.velocity_north_m_s;
    attempt_auv_ve_ = in.auv.velocity_east_m_s;
    attempt_start_ns_ = in.t_ns;
    ilos_.reset();
    cross_rate_filter_.reset();
    cross_filter_.reset();
    sideslip_filter_.reset();
  }
  if (to == Phase::kTransit || to == Phase::kReturn) out.plan_requested = true;
  if (to == Phase::kReturn) path_.clear();
  phase_ = to;
  ++phase_sequence_;
  phase_entered_ns_ = in.t_ns;
  align_ok_since_ns_ = -1;
  has_previous_heading_ref_ = false;
  heading_rate_filter_.reset();
  transitions_.push_back(t);
  out.transition = t;
}

double GuidanceMission::recovery_heading(const MissionInput& in, double dt_s,
                                         MissionDiagnostics& diag) {
  const core::Pose2D& nose = in.auv.nose;
  const core::Pose2D tip = tip_of(in.usv.eta);
  // The point that is guided: the USV origin (thesis) or the Stinger tip (section 6.3).
  const core::Pose2D guided = preset_.guidance.steer_tip ? tip : in.usv.eta;
  // Travel direction: from the RV point toward the AUV, opposite the AUV heading.
  const double travel = core::ssa(nose.psi_rad + core::kPi);
  const guidance::PathCoordinates pc =
      guidance::path_coordinates(nose.x_m, nose.y_m, travel, guided.x_m, guided.y_m);
  double course = 0.0;
  if (diag.tip_along_m > preset_.guidance.pp_switch_m) {
    course = ilos_.course(travel, pc.cross_m, dt_s);  // eq. 5.2
  } else {
    // Pure pursuit at the nose when close (section 4.2.1): the stern points at the AUV.
    course = guidance::pure_pursuit_heading(guided.x_m, guided.y_m, nose.x_m, nose.y_m);
    if (preset_.guidance.steer_tip) {
      // Aim the tip's course at the nose: the tip moves along the USV axis when sway is small.
      course = guidance::pure_pursuit_heading(tip.x_m, tip.y_m, nose.x_m, nose.y_m);
    }
  }
  // Reversing: the heading is the course turned by pi (the stern leads).
  double slip_deviation = 0.0;
  if (preset_.guidance.crab_compensation) {
    // Crab-angle compensation: the velocity relative to the AUV (over ground minus the AUV's
    // drift) points off the stern by the sideslip the side force and current cause; steering
    // the heading by course - sideslip makes the course itself follow the guidance.
    const core::SinCos heading = usv_heading_.of(in.usv.eta.psi_rad);
    const double c = heading.cos, s = heading.sin;
    const double u = in.usv.nu.x(), v = in.usv.nu.y();
    const double vn = c * u - s * v - in.auv.velocity_north_m_s;
    const double ve = s * u + c * v - in.auv.velocity_east_m_s;
    if (std::hypot(vn, ve) > 0.3) {
      const double sideslip = core::ssa(std::atan2(ve, vn) - in.usv.eta.psi_rad);
      slip_deviation = std::clamp(core::ssa(sideslip - core::kPi), -0.3, 0.3);
    }
    slip_deviation = sideslip_filter_.filter(slip_deviation, dt_s);
  }
  return core::ssa(course + core::kPi - slip_deviation);
}

MissionOutput GuidanceMission::step(const MissionInput& in) {
  MissionOutput out;
  const double dt = has_previous_ ? core::clamped_dt_s(previous_ns_, in.t_ns) : 0.1;
  has_previous_ = true;
  previous_ns_ = in.t_ns;
  const double in_phase_s = core::to_seconds(in.t_ns - phase_entered_ns_);
  MissionDiagnostics& diag = out.diagnostics;
  const core::Pose2D& usv = in.usv.eta;
  const core::Pose2D tip = tip_of(usv);
  // The tip's recent track, so that an AUV fix can be compared with where the tip was when
  // the fix was taken (fixes are slower than nav samples and arrive late).
  tip_history_.emplace_back(in.t_ns, tip);
  while (tip_history_.size() > 1 && core::to_seconds(in.t_ns - tip_history_.front().first) > 10.0) {
    tip_history_.pop_front();
  }
  if (in.auv.valid) {
    const guidance::PathCoordinates tip_pc = guidance::path_coordinates(
        in.auv.nose.x_m, in.auv.nose.y_m, auv_heading_.of(in.auv.nose.psi_rad), tip.x_m, tip.y_m);
    diag.tip_along_m = tip_pc.along_m;
    diag.tip_cross_m = tip_pc.cross_m;
    diag.distance_to_auv_m = distance(usv.x_m, usv.y_m, in.auv.nose.x_m, in.auv.nose.y_m);
  }

  // Transitions that apply in every active phase.
  if (!is_terminal(phase_) && phase_ != Phase::kIdle &&
      core::to_seconds(in.t_ns) > params_.mission_timeout_s) {
    enter(Phase::kSafeStop, in, "mission time limit reached", out);
  }

  switch (phase_) {
    case Phase::kIdle:
      if (!in.auv.valid) break;
      if (in.stinger_fraction > 0.0) {
        // Starting with the Stinger (partly) down means joining an attempt already under way
        // (guidance restarted mid-recovery, its state lost): abort that attempt to the safe
        // state RETURN - raise the Stinger, back to the RV point, retry - rather than transit
        // with the Stinger in the water.
        enter(Phase::kReturn, in,
              "abort: started with the Stinger down (attempt under way, state lost)", out);
      } else {
        enter(Phase::kTransit, in, "AUV fix received: start", out);
      }
      break;
    case Phase::kTransit:
    case Phase::kReturn: {
      if (!in.auv.valid) break;
      const core::Pose2D rv = rv_pose(in.auv.nose);
      const double to_rv = distance(usv.x_m, usv.y_m, rv.x_m, rv.y_m);
      if (to_rv < params_.approach_switch_m) {
        enter(Phase::kApproach, in, "within approach distance of the RV point", out);
      }
      break;
    }
    case Phase::kApproach: {
      if (!in.auv.valid) break;
      const core::Pose2D target = align_target(in);
      const double d = distance(usv.x_m, usv.y_m, target.x_m, target.y_m);
      if (d < params_.align_switch_m) enter(Phase::kAlign, in, "close to the RV pose: align", out);
      break;
    }
    case Phase::kAlign: {
      if (!in.auv.valid) break;
      const core::Pose2D target = align_target(in);
      const double d = distance(usv.x_m, usv.y_m, target.x_m, target.y_m);
      const double heading_error = std::abs(core::ssa(target.psi_rad - usv.psi_rad));
      if (d > params_.align_exit_m) {
        enter(Phase::kApproach, in, "drifted away from the RV pose during alignment", out);
        break;
      }
      const bool ok =
          d < params_.align_position_m && heading_error < core::deg2rad(params_.align_heading_deg);
      if (!ok) {
        align_ok_since_ns_ = -1;
      } else if (align_ok_since_ns_ < 0) {
        align_ok_since_ns_ = in.t_ns;
      } else if (core::to_seconds(in.t_ns - align_ok_since_ns_) >= params_.align_dwell_s) {
        enter(Phase::kLowerStinger, in, "aligned within table 2.6 thresholds: lower the Stinger",
              out);
      }
      break;
    }
    case Phase::kLowerStinger:
      if (in.stinger_fraction >= 1.0) {
        enter(Phase::kRecoveryRun, in, "Stinger submerged: start the recovery run", out);
      }
      break;
    case Phase::kRecoveryRun: {
      if (!in.auv.valid) {
        enter(Phase::kReturn, in, "abort: AUV track lost", out);
        break;
      }
      const double auv_turn = std::abs(core::ssa(in.auv.nose.psi_rad - attempt_auv_.psi_rad));
      const double since_s = core::to_seconds(in.t_ns - attempt_start_ns_);
      const double shift =
          distance(in.auv.nose.x_m, in.auv.nose.y_m, attempt_auv_.x_m + attempt_auv_vn_ * since_s,
                   attempt_auv_.y_m + attempt_auv_ve_ * since_s);
      // Predicted sideways error at contact: extrapolate the tip's cross-track motion over
      // the time it needs to close the remaining distance (section 6.3's abort scheme).
      const core::SinCos heading = usv_heading_.of(usv.psi_rad);
      const double c = heading.cos;
      const double s = heading.sin;
      const double u = in.usv.nu.x(), v = in.usv.nu.y(), r = in.usv.nu.z();
      const double tip_vx_body = u - r * stinger_.tip_offset_y_m;
      const double tip_vy_body = v + r * stinger_.tip_offset_x_m;
      const double tip_vn = c * tip_vx_body - s * tip_vy_body - in.auv.velocity_north_m_s;
      const double tip_ve = s * tip_vx_body + c * tip_vy_body - in.auv.velocity_east_m_s;
      const core::SinCos auv_heading = auv_heading_.of(in.auv.nose.psi_rad);
      const double ca = auv_heading.cos;
      const double sa = auv_heading.sin;
      const double along_rate = ca * tip_vn + sa * tip_ve;
      const double cross_rate = -sa * tip_vn + ca * tip_ve;
      const double closing = std::max(-along_rate, 0.2);
      // Waves swing the tip by tenths of a metre every few seconds; only the slow part of the
      // motion says where the tip will be, and only over a short horizon.
      const double slow_cross = cross_filter_.filter(diag.tip_cross_m, dt);
      const double slow_cross_rate = cross_rate_filter_.filter(cross_rate, dt);
      const double horizon = std::min(diag.tip_along_m / closing, params_.abort_horizon_s);
      diag.predicted_sideways_m = slow_cross + slow_cross_rate * horizon;
      if (diag.tip_along_m <= params_.contact_m) {
        enter(Phase::kConfirm, in, "contact: the Stinger tip reached the AUV nose", out);
      } else if (auv_turn > core::deg2rad(params_.abort_auv_heading_deg)) {
        enter(Phase::kReturn, in, "abort: the AUV heading changed during the attempt", out);
      } else if (shift > params_.abort_auv_shift_m) {
        enter(Phase::kReturn, in, "abort: the AUV moved off its drift during the attempt", out);
      } else if (diag.tip_along_m < params_.abort_window_far_m &&
                 diag.tip_along_m > params_.abort_window_near_m &&
                 std::abs(diag.predicted_sideways_m) > params_.abort_sideways_m) {
        enter(Phase::kReturn, in, "abort: predicted sideways error at contact too large", out);
      } else if (in_phase_s > params_.attempt_timeout_s) {
        enter(Phase::kReturn, in, "abort: recovery run took too long", out);
      }
      if (phase_ == Phase::kConfirm) {
        confirm_distance_m_ = -1.0;
        confirm_fixes_ = 0;
        confirm_last_fix_ns_ = 0;
        confirm_heading_rad_ = usv.psi_rad;
      }
      break;
    }
    case Phase::kConfirm: {
      // Section 6.3: drive slowly forward; a latched AUV keeps its distance to the tip. Each
      // fresh fix is compared with the tip where it was at the fix's stamp.
      if (!in.auv.valid) {
        enter(Phase::kReturn, in, "not latched: AUV track lost during confirmation", out);
        break;
      }
      if (in_phase_s < params_.confirm_settle_s || in.auv.last_fix_ns == confirm_last_fix_ns_ ||
          in.auv.last_fix_ns < phase_entered_ns_) {
        break;
      }
      confirm_last_fix_ns_ = in.auv.last_fix_ns;
      core::Pose2D tip_then = tip;
      for (const auto& [t_ns, pose] : tip_history_) {
        if (t_ns <= in.auv.last_fix_ns) tip_then = pose;
      }
      const double d =
          distance(tip_then.x_m, tip_then.y_m, in.auv.last_fix_nose.x_m, in.auv.last_fix_nose.y_m);
      if (confirm_distance_m_ < 0.0) {
        confirm_distance_m_ = d;
        confirm_fixes_ = 1;
      } else if (std::abs(d - confirm_distance_m_) > params_.confirm_tolerance_m) {
        enter(Phase::kReturn, in, "not latched: the distance to the AUV changed", out);
      } else if (++confirm_fixes_ >= params_.confirm_min_fixes &&
                 in_phase_s >= params_.confirm_settle_s + params_.confirm_duration_s) {
        enter(Phase::kRecovered, in, "latched: the distance to the AUV stayed constant", out);
      }
      break;
    }
    case Phase::kRecovered:
    case Phase::kSafeStop:
      break;
  }
  if (phase_ == Phase::kReturn && out.transition && out.transition->to == Phase::kReturn &&
      attempt_ >= params_.max_attempts) {
    enter(Phase::kSafeStop, in, "maximum number of attempts reached", out);
  }

  // References of the phase now in effect.
  control::Reference& ref = out.reference;
  ref.stamp_ns = in.t_ns;
  ref.phase_sequence = phase_sequence_;
  ref.submerged_fraction = std::clamp(in.stinger_fraction, 0.0, 1.0);
  ref.limits = limits_for(phase_, diag.distance_to_auv_m);
  if (phase_ == Phase::kRecoveryRun && in.auv.valid &&
      diag.tip_along_m < preset_.final_approach_m) {
    ref.limits = preset_.final_limits;
  }
  switch (phase_) {
    case Phase::kTransit:
    case Phase::kReturn: {
      ref.law = control::ControlLaw::kTransit;
      core::Pose2D target = rv_pose(in.auv.nose);
      // Intermediate waypoints first; the last waypoint is the (moving) RV point itself.
      while (waypoint_index_ + 1 < path_.size()) {
        const core::Pose2D& wp = path_[waypoint_index_];
        if (distance(usv.x_m, usv.y_m, wp.x_m, wp.y_m) < params_.waypoint_accept_m) {
          ++waypoint_index_;
        } else {
          target = wp;
          break;
        }
      }
      ref.target = target;
      diag.distance_to_target_m = distance(usv.x_m, usv.y_m, target.x_m, target.y_m);
      if (phase_ == Phase::kReturn) out.stinger = StingerCommand::kRaise;
      break;
    }
    case Phase::kApproach:
      ref.law = control::ControlLaw::kApproach;
      ref.target = align_target(in);
      diag.distance_to_target_m = distance(usv.x_m, usv.y_m, ref.target.x_m, ref.target.y_m);
      break;
    case Phase::kAlign:
    case Phase::kLowerStinger:
      ref.law = control::ControlLaw::kAlign;
      ref.target = align_target(in);
      diag.distance_to_target_m = distance(usv.x_m, usv.y_m, ref.target.x_m, ref.target.y_m);
      if (phase_ == Phase::kLowerStinger) out.stinger = StingerCommand::kLower;
      break;
    case Phase::kRecoveryRun: {
      ref.law = control::ControlLaw::kSpeedHeading;
      ref.smc_heading = preset_.recovery_heading_law == "smc";
      ref.speed_ref_m_s = preset_.recovery.u_ref_m_s;
      ref.heading_ref_rad = recovery_heading(in, dt, diag);
      if (has_previous_heading_ref_) {
        const double rate = core::ssa(ref.heading_ref_rad - previous_heading_ref_) / dt;
        ref.heading_ref_rate_rad_s = heading_rate_filter_.filter(rate, dt);
      }
      previous_heading_ref_ = ref.heading_ref_rad;
      has_previous_heading_ref_ = true;
      out.stinger = StingerCommand::kLower;
      break;
    }
    case Phase::kConfirm:
      ref.law = control::ControlLaw::kSpeedHeading;
      ref.speed_ref_m_s = params_.confirm_speed_m_s;
      ref.heading_ref_rad = confirm_heading_rad_;
      break;
    case Phase::kRecovered:
    case Phase::kSafeStop:
      ref.law = control::ControlLaw::kIdle;
      out.stinger = StingerCommand::kRaise;
      break;
    case Phase::kIdle:
      ref.law = control::ControlLaw::kIdle;
      break;
  }
  out.phase = phase_;
  out.attempt = attempt_;
  return out;
}

}  // namespace usv::mission
