#include "dds/validation.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>

namespace usv::dds::validation {

namespace {

/// Collects the first problem found; later checks are skipped once one failed.
class Check {
 public:
  Check& finite(const char* field, double value) {
    if (reason_.empty() && !std::isfinite(value)) reason_ = std::string(field) + " is not finite";
    return *this;
  }
  Check& finite(std::initializer_list<std::pair<const char*, double>> fields) {
    for (const auto& [field, value] : fields) finite(field, value);
    return *this;
  }
  template <class Enum>
  Check& enumerated(const char* field, Enum value, Enum last) {
    if (reason_.empty() && static_cast<std::uint32_t>(value) > static_cast<std::uint32_t>(last)) {
      reason_ = std::string(field) + " = " + std::to_string(static_cast<std::uint32_t>(value)) +
                " is not a value of its enumeration";
    }
    return *this;
  }
  Check& bounded(const char* field, std::size_t size, std::size_t bound) {
    if (reason_.empty() && size > bound) {
      reason_ = std::string(field) + " has " + std::to_string(size) + " elements, more than " +
                std::to_string(bound);
    }
    return *this;
  }
  Check& holds(const char* what, bool condition) {
    if (reason_.empty() && !condition) reason_ = what;
    return *this;
  }
  Check& pose(const char* field, const msg::Pose2D& pose) {
    const std::string name(field);
    if (reason_.empty() && !(std::isfinite(pose.x_m()) && std::isfinite(pose.y_m()) &&
                             std::isfinite(pose.psi_rad()))) {
      reason_ = name + " is not finite";
    }
    return *this;
  }
  Check& point(const char* field, const msg::Point2D& point) {
    if (reason_.empty() && !(std::isfinite(point.x_m()) && std::isfinite(point.y_m()))) {
      reason_ = std::string(field) + " is not finite";
    }
    return *this;
  }
  Check& bounds(const msg::DemandBounds& b) {
    finite({{"bounds.surge_min_pct", b.surge_min_pct()},
            {"bounds.surge_max_pct", b.surge_max_pct()},
            {"bounds.sway_min_pct", b.sway_min_pct()},
            {"bounds.sway_max_pct", b.sway_max_pct()},
            {"bounds.yaw_min_pct", b.yaw_min_pct()},
            {"bounds.yaw_max_pct", b.yaw_max_pct()}});
    holds("bounds: a minimum exceeds its maximum", b.surge_min_pct() <= b.surge_max_pct() &&
                                                       b.sway_min_pct() <= b.sway_max_pct() &&
                                                       b.yaw_min_pct() <= b.yaw_max_pct());
    return *this;
  }
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

void check_jet(Check& check, const char* side, const msg::JetFeedback& jet) {
  const std::string prefix(side);
  if (!std::isfinite(jet.rpm()) || !std::isfinite(jet.nozzle_pct()) ||
      !std::isfinite(jet.bucket_pct())) {
    check.holds((prefix + " jet feedback is not finite").c_str(), false);
  }
}

}  // namespace

std::string invalid_reason(const msg::NavRaw& s) {
  Check check;
  check
      .finite({{"latitude_deg", s.latitude_deg()},
               {"longitude_deg", s.longitude_deg()},
               {"heading_rad", s.heading_rad()},
               {"u_mps", s.u_mps()},
               {"v_mps", s.v_mps()},
               {"r_radps", s.r_radps()},
               {"position_std_m", s.position_std_m()}})
      .enumerated("fix", s.fix(), msg::FIX_RTK)
      .holds("latitude_deg outside [-90, 90]", std::abs(s.latitude_deg()) <= 90.0)
      .holds("longitude_deg outside [-180, 180]", std::abs(s.longitude_deg()) <= 180.0);
  return check.reason();
}

std::string invalid_reason(const msg::NavState& s) {
  Check check;
  check.finite({{"x_m", s.x_m()},
                {"y_m", s.y_m()},
                {"psi_rad", s.psi_rad()},
                {"u_mps", s.u_mps()},
                {"v_mps", s.v_mps()},
                {"r_radps", s.r_radps()},
                {"origin_latitude_deg", s.origin_latitude_deg()},
                {"origin_longitude_deg", s.origin_longitude_deg()}});
  return check.reason();
}

std::string invalid_reason(const msg::AuvFix& s) {
  Check check;
  check
      .finite({{"latitude_deg", s.latitude_deg()},
               {"longitude_deg", s.longitude_deg()},
               {"heading_rad", s.heading_rad()},
               {"position_std_m", s.position_std_m()}})
      .holds("latitude_deg outside [-90, 90]", std::abs(s.latitude_deg()) <= 90.0)
      .holds("longitude_deg outside [-180, 180]", std::abs(s.longitude_deg()) <= 180.0);
  return check.reason();
}

std::string invalid_reason(const msg::AuvState& s) {
  Check check;
  check.pose("pose", s.pose())
      .finite({{"velocity_north_mps", s.velocity_north_mps()},
               {"velocity_east_mps", s.velocity_east_mps()}})
      .holds("fix_age_ns is negative", s.fix_age_ns() >= 0);
  return check.reason();
}

std::string invalid_reason(const msg::PlannedPath& s) {
  Check check;
  check.finite("length_m", s.length_m())
      .bounded("waypoints", s.waypoints().size(), 512)
      .bounded("dense_path", s.dense_path().size(), 2048);
  for (const auto& waypoint : s.waypoints()) {
    check.finite({{"waypoints.x_m", waypoint.x_m()},
                  {"waypoints.y_m", waypoint.y_m()},
                  {"waypoints.heading_rad", waypoint.heading_rad()}});
  }
  for (const auto& waypoint : s.dense_path()) {
    check.finite({{"dense_path.x_m", waypoint.x_m()},
                  {"dense_path.y_m", waypoint.y_m()},
                  {"dense_path.heading_rad", waypoint.heading_rad()}});
  }
  return check.reason();
}

std::string invalid_reason(const msg::MissionState& s) {
  Check check;
  check.enumerated("phase", s.phase(), msg::SAFE_STOP)
      .bounds(s.bounds())
      .holds("plan_request_ns is below -1", s.plan_request_ns() >= -1);
  return check.reason();
}

std::string invalid_reason(const msg::GuidanceReference& s) {
  Check check;
  check.enumerated("phase", s.phase(), msg::SAFE_STOP)
      .finite({{"heading_ref_rad", s.heading_ref_rad()},
               {"surge_speed_ref_mps", s.surge_speed_ref_mps()},
               {"cross_track_error_m", s.cross_track_error_m()}})
      .point("target", s.target())
      .bounds(s.bounds());
  return check.reason();
}

std::string invalid_reason(const msg::ThrustDemand& s) {
  Check check;
  check.finite(
      {{"surge_pct", s.surge_pct()}, {"sway_pct", s.sway_pct()}, {"yaw_pct", s.yaw_pct()}});
  return check.reason();
}

std::string invalid_reason(const msg::KeepAlive&) { return {}; }

std::string invalid_reason(const msg::JetStatus& s) {
  Check check;
  check_jet(check, "port", s.port());
  check_jet(check, "starboard", s.starboard());
  return check.reason();
}

std::string invalid_reason(const msg::StingerCommand& s) {
  Check check;
  check.enumerated("request", s.request(), msg::STINGER_LOWER);
  return check.reason();
}

std::string invalid_reason(const msg::StingerState& s) {
  Check check;
  check.enumerated("position", s.position(), msg::RAISING)
      .finite("submerged_fraction", s.submerged_fraction())
      .holds("submerged_fraction outside [0, 1]",
             s.submerged_fraction() >= 0.0 && s.submerged_fraction() <= 1.0);
  return check.reason();
}

std::string invalid_reason(const msg::SimTruth& s) {
  Check check;
  check.pose("usv_eta", s.usv_eta())
      .finite({{"usv_u_mps", s.usv_u_mps()},
               {"usv_v_mps", s.usv_v_mps()},
               {"usv_r_radps", s.usv_r_radps()},
               {"stinger_submerged_fraction", s.stinger_submerged_fraction()}})
      .pose("auv_pose", s.auv_pose())
      .point("stinger_tip", s.stinger_tip())
      .bounded("contacts", s.contacts().size(), 8);
  for (const auto& contact : s.contacts()) {
    check.finite({{"contacts.lateral_error_m", contact.lateral_error_m()},
                  {"contacts.closing_speed_mps", contact.closing_speed_mps()}});
  }
  return check.reason();
}

std::string invalid_reason(const msg::SimClock& s) {
  Check check;
  check.finite("time_warp", s.time_warp()).holds("time_warp is negative", s.time_warp() >= 0.0);
  return check.reason();
}

std::string invalid_reason(const msg::Health& s) {
  Check check;
  check.enumerated("level", s.level(), msg::HEALTH_STOPPING)
      .bounded("counters", s.counters().size(), 16);
  return check.reason();
}

}  // namespace usv::dds::validation
