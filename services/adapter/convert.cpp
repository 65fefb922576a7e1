#include "adapter/convert.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace usv::adapter {

msg::MissionPhase to_msg(mission::Phase phase) {
  // The IDL enumeration lists the phases in the order of mission::Phase.
  return static_cast<msg::MissionPhase>(static_cast<int>(phase));
}

mission::Phase from_msg(msg::MissionPhase phase) {
  return static_cast<mission::Phase>(static_cast<int>(phase));
}

msg::DemandBounds to_msg(const control::DemandLimits& l) {
  msg::DemandBounds b;
  b.surge_min_pct(-l.surge_pct);
  b.surge_max_pct(l.surge_pct);
  b.sway_min_pct(-l.sway_pct);
  b.sway_max_pct(l.sway_pct);
  b.yaw_min_pct(-l.yaw_pct);
  b.yaw_max_pct(l.yaw_pct);
  return b;
}

control::DemandLimits from_msg(const msg::DemandBounds& b) {
  auto symmetric = [](double low, double high) { return std::max(0.0, std::min(-low, high)); };
  return control::DemandLimits{symmetric(b.surge_min_pct(), b.surge_max_pct()),
                               symmetric(b.sway_min_pct(), b.sway_max_pct()),
                               symmetric(b.yaw_min_pct(), b.yaw_max_pct())};
}

namespace {
constexpr control::ControlLaw kLaws[] = {
    control::ControlLaw::kIdle, control::ControlLaw::kTransit, control::ControlLaw::kApproach,
    control::ControlLaw::kAlign, control::ControlLaw::kSpeedHeading};
constexpr const char* kSmcMode = "smc_heading";
constexpr const char* kPidMode = "pid_heading";
}  // namespace

msg::GuidanceReference to_msg(const control::Reference& r, mission::Phase phase,
                              const mission::MissionDiagnostics& diagnostics,
                              std::uint64_t source_seq) {
  msg::GuidanceReference m;
  m.stamp_ns(r.stamp_ns);
  m.source_seq(source_seq);
  m.phase(to_msg(phase));
  m.guidance_law(control::law_name(r.law));
  m.control_mode(r.smc_heading ? kSmcMode : kPidMode);
  m.heading_ref_rad(r.heading_ref_rad);
  m.surge_speed_ref_mps(r.speed_ref_m_s);
  m.cross_track_error_m(diagnostics.tip_cross_m);
  msg::Point2D target;
  target.x_m(r.target.x_m);
  target.y_m(r.target.y_m);
  m.target(target);
  m.bounds(to_msg(r.limits));
  m.target_psi_rad(r.target.psi_rad);
  m.heading_ref_rate_radps(r.heading_ref_rate_rad_s);
  m.submerged_fraction(r.submerged_fraction);
  m.phase_sequence(r.phase_sequence);
  return m;
}

std::string from_msg(const msg::GuidanceReference& m, control::Reference& r) {
  bool known = false;
  for (const control::ControlLaw law : kLaws) {
    if (m.guidance_law() == control::law_name(law)) {
      r.law = law;
      known = true;
    }
  }
  if (!known) return "unknown guidance_law '" + m.guidance_law().to_string() + "'";
  if (m.control_mode() != kSmcMode && m.control_mode() != kPidMode) {
    return "unknown control_mode '" + m.control_mode().to_string() + "'";
  }
  for (const double value :
       {m.target_psi_rad(), m.heading_ref_rate_radps(), m.submerged_fraction()}) {
    if (!std::isfinite(value)) return "non-finite reference field";
  }
  r.stamp_ns = m.stamp_ns();
  r.smc_heading = m.control_mode() == kSmcMode;
  r.target = core::Pose2D{m.target().x_m(), m.target().y_m(), m.target_psi_rad()};
  r.heading_ref_rad = m.heading_ref_rad();
  r.heading_ref_rate_rad_s = m.heading_ref_rate_radps();
  r.speed_ref_m_s = m.surge_speed_ref_mps();
  r.limits = from_msg(m.bounds());
  r.submerged_fraction = m.submerged_fraction();
  r.phase_sequence = m.phase_sequence();
  return "";
}

msg::AuvState to_msg(const mission::AuvEstimate& e, core::TimeNs stamp_ns, bool pose_changed) {
  msg::AuvState m;
  m.stamp_ns(stamp_ns);
  msg::Pose2D pose;
  pose.x_m(e.nose.x_m);
  pose.y_m(e.nose.y_m);
  pose.psi_rad(e.nose.psi_rad);
  m.pose(pose);
  m.velocity_north_mps(e.velocity_north_m_s);
  m.velocity_east_mps(e.velocity_east_m_s);
  m.fix_age_ns(e.last_fix_ns > 0 || e.valid ? stamp_ns - e.last_fix_ns : 0);
  m.valid(e.valid);
  m.pose_changed(pose_changed);
  return m;
}

mission::AuvEstimate from_msg(const msg::AuvState& m) {
  mission::AuvEstimate e;
  e.valid = m.valid();
  e.nose = core::Pose2D{m.pose().x_m(), m.pose().y_m(), m.pose().psi_rad()};
  e.velocity_north_m_s = m.velocity_north_mps();
  e.velocity_east_m_s = m.velocity_east_mps();
  e.age_s = core::to_seconds(m.fix_age_ns());
  e.last_fix_ns = m.stamp_ns() - m.fix_age_ns();
  // The tracker extrapolates the last fix with the drift velocity; undo it for the fix.
  e.last_fix_nose = e.nose;
  e.last_fix_nose.x_m -= e.velocity_north_m_s * e.age_s;
  e.last_fix_nose.y_m -= e.velocity_east_m_s * e.age_s;
  return e;
}

msg::NavState to_msg(const control::VesselState& s, core::TimeNs stamp_ns) {
  msg::NavState m;
  m.stamp_ns(stamp_ns);
  m.x_m(s.eta.x_m);
  m.y_m(s.eta.y_m);
  m.psi_rad(s.eta.psi_rad);
  m.u_mps(s.nu.x());
  m.v_mps(s.nu.y());
  m.r_radps(s.nu.z());
  m.position_valid(true);
  m.heading_valid(true);
  m.velocity_valid(true);
  return m;
}

control::VesselState from_msg(const msg::NavState& m) {
  control::VesselState s;
  s.eta = core::Pose2D{m.x_m(), m.y_m(), m.psi_rad()};
  s.nu = control::Vector3(m.u_mps(), m.v_mps(), m.r_radps());
  return s;
}

msg::ThrustDemand to_msg(const control::Vector3& d, core::TimeNs stamp_ns,
                         std::uint64_t source_seq) {
  msg::ThrustDemand m;
  m.stamp_ns(stamp_ns);
  m.source_seq(source_seq);
  m.surge_pct(d.x());
  m.sway_pct(d.y());
  m.yaw_pct(d.z());
  return m;
}

control::Vector3 from_msg(const msg::ThrustDemand& m) {
  return control::Vector3(m.surge_pct(), m.sway_pct(), m.yaw_pct());
}

msg::StingerRequest to_msg(mission::StingerCommand command) {
  return command == mission::StingerCommand::kLower ? msg::STINGER_LOWER : msg::STINGER_RAISE;
}

sim::StingerCommand to_sim(msg::StingerRequest request) {
  return request == msg::STINGER_LOWER ? sim::StingerCommand::kLower : sim::StingerCommand::kRaise;
}

msg::StingerPosition to_msg(sim::StingerState state) {
  switch (state) {
    case sim::StingerState::kRaised:
      return msg::RAISED;
    case sim::StingerState::kLowering:
      return msg::LOWERING;
    case sim::StingerState::kSubmerged:
      return msg::SUBMERGED;
    case sim::StingerState::kRaising:
      return msg::RAISING;
  }
  return msg::RAISED;
}

bool within(const msg::DemandBounds& b, const msg::ThrustDemand& d, double tol) {
  return d.surge_pct() >= b.surge_min_pct() - tol && d.surge_pct() <= b.surge_max_pct() + tol &&
         d.sway_pct() >= b.sway_min_pct() - tol && d.sway_pct() <= b.sway_max_pct() + tol &&
         d.yaw_pct() >= b.yaw_min_pct() - tol && d.yaw_pct() <= b.yaw_max_pct() + tol;
}

}  // namespace usv::adapter
