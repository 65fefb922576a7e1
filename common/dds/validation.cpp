#include "dds/validation.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>

namespace usv::dds::validation {

namespace {

/// Collects the first problem found and its kind; later checks are skipped once one failed.
class Check {
 public:
  Check& finite(const char* field, double value) {
    if (ok() && !std::isfinite(value)) fail(RejectKind::kNonFinite, field, " is not finite");
    return *this;
  }
  Check& finite(std::initializer_list<std::pair<const char*, double>> fields) {
    for (const auto& [field, value] : fields) finite(field, value);
    return *this;
  }
  /// Finite and |value| <= limit.
  Check& magnitude(const char* field, double value, double limit) {
    finite(field, value);
    if (ok() && std::abs(value) > limit) {
      fail(RejectKind::kOutOfRange, field,
           " = " + std::to_string(value) + " exceeds +-" + std::to_string(limit));
    }
    return *this;
  }
  Check& magnitude(std::initializer_list<std::pair<const char*, double>> fields, double limit) {
    for (const auto& [field, value] : fields) magnitude(field, value, limit);
    return *this;
  }
  /// Finite and low <= value <= high.
  Check& within(const char* field, double value, double low, double high) {
    finite(field, value);
    if (ok() && !(value >= low && value <= high)) {
      fail(RejectKind::kOutOfRange, field,
           " = " + std::to_string(value) + " outside [" + std::to_string(low) + ", " +
               std::to_string(high) + "]");
    }
    return *this;
  }
  template <class Enum>
  Check& enumerated(const char* field, Enum value, Enum last) {
    if (ok() && static_cast<std::uint32_t>(value) > static_cast<std::uint32_t>(last)) {
      fail(RejectKind::kOutOfRange, field,
           " = " + std::to_string(static_cast<std::uint32_t>(value)) +
               " is not a value of its enumeration");
    }
    return *this;
  }
  Check& bounded(const char* field, std::size_t size, std::size_t bound) {
    if (ok() && size > bound) {
      fail(RejectKind::kOutOfRange, field,
           " has " + std::to_string(size) + " elements, more than " + std::to_string(bound));
    }
    return *this;
  }
  Check& holds(const std::string& what, bool condition) {
    if (ok() && !condition) fail(RejectKind::kOutOfRange, what.c_str(), "");
    return *this;
  }
  Check& pose(const std::string& field, const msg::Pose2D& pose) {
    if (ok() && !(std::isfinite(pose.x_m()) && std::isfinite(pose.y_m()) &&
                  std::isfinite(pose.psi_rad()))) {
      fail(RejectKind::kNonFinite, field.c_str(), " is not finite");
    }
    return position(field, pose.x_m(), pose.y_m());
  }
  Check& point(const std::string& field, const msg::Point2D& point) {
    if (ok() && !(std::isfinite(point.x_m()) && std::isfinite(point.y_m()))) {
      fail(RejectKind::kNonFinite, field.c_str(), " is not finite");
    }
    return position(field, point.x_m(), point.y_m());
  }
  Check& position(const std::string& field, double x_m, double y_m) {
    if (ok() && (std::abs(x_m) > kMaxLocalPositionM || std::abs(y_m) > kMaxLocalPositionM)) {
      fail(RejectKind::kOutOfRange, field.c_str(), " is farther than 10 000 km from the origin");
    }
    return *this;
  }
  /// The demand box of a phase: each limit in [-100, 100] % (common.idl), min <= max.
  Check& bounds(const msg::DemandBounds& b) {
    magnitude({{"bounds.surge_min_pct", b.surge_min_pct()},
               {"bounds.surge_max_pct", b.surge_max_pct()},
               {"bounds.sway_min_pct", b.sway_min_pct()},
               {"bounds.sway_max_pct", b.sway_max_pct()},
               {"bounds.yaw_min_pct", b.yaw_min_pct()},
               {"bounds.yaw_max_pct", b.yaw_max_pct()}},
              kMaxDemandPct);
    holds("bounds: a minimum exceeds its maximum", b.surge_min_pct() <= b.surge_max_pct() &&
                                                       b.sway_min_pct() <= b.sway_max_pct() &&
                                                       b.yaw_min_pct() <= b.yaw_max_pct());
    return *this;
  }
  Check& geodetic(double latitude_deg, double longitude_deg) {
    finite({{"latitude_deg", latitude_deg}, {"longitude_deg", longitude_deg}});
    holds("latitude_deg outside [-90, 90]", std::abs(latitude_deg) <= 90.0);
    holds("longitude_deg outside [-180, 180]", std::abs(longitude_deg) <= 180.0);
    return *this;
  }
  Verdict verdict() const { return verdict_; }

 private:
  bool ok() const { return verdict_.reason.empty(); }
  void fail(RejectKind kind, const char* field, const std::string& why) {
    verdict_.kind = kind;
    verdict_.reason = std::string(field) + why;
  }
  Verdict verdict_;
};

void check_jet(Check& check, const std::string& side, const msg::JetFeedback& jet) {
  check.finite((side + ".rpm").c_str(), jet.rpm())
      .magnitude((side + ".nozzle_pct").c_str(), jet.nozzle_pct(), kMaxDemandPct)
      .magnitude((side + ".bucket_pct").c_str(), jet.bucket_pct(), kMaxDemandPct);
}

}  // namespace

Verdict check(const msg::NavRaw& s) {
  Check check;
  check.geodetic(s.latitude_deg(), s.longitude_deg())
      .finite({{"heading_rad", s.heading_rad()}, {"position_std_m", s.position_std_m()}})
      .magnitude({{"u_mps", s.u_mps()}, {"v_mps", s.v_mps()}}, kMaxSpeedMps)
      .magnitude("r_radps", s.r_radps(), kMaxYawRateRadps)
      .enumerated("fix", s.fix(), msg::FIX_RTK);
  return check.verdict();
}

Verdict check(const msg::NavState& s) {
  Check check;
  check.finite("psi_rad", s.psi_rad())
      .magnitude({{"x_m", s.x_m()}, {"y_m", s.y_m()}}, kMaxLocalPositionM)
      .magnitude({{"u_mps", s.u_mps()}, {"v_mps", s.v_mps()}}, kMaxSpeedMps)
      .magnitude("r_radps", s.r_radps(), kMaxYawRateRadps)
      .finite({{"origin_latitude_deg", s.origin_latitude_deg()},
               {"origin_longitude_deg", s.origin_longitude_deg()}})
      .holds("origin_latitude_deg outside [-90, 90]", std::abs(s.origin_latitude_deg()) <= 90.0)
      .holds("origin_longitude_deg outside [-180, 180]",
             std::abs(s.origin_longitude_deg()) <= 180.0);
  return check.verdict();
}

Verdict check(const msg::AuvFix& s) {
  Check check;
  check.geodetic(s.latitude_deg(), s.longitude_deg())
      .finite({{"heading_rad", s.heading_rad()}, {"position_std_m", s.position_std_m()}});
  return check.verdict();
}

Verdict check(const msg::AuvState& s) {
  Check check;
  check.pose("pose", s.pose())
      .magnitude({{"velocity_north_mps", s.velocity_north_mps()},
                  {"velocity_east_mps", s.velocity_east_mps()}},
                 kMaxSpeedMps)
      .holds("fix_age_ns is negative", s.fix_age_ns() >= 0);
  return check.verdict();
}

Verdict check(const msg::PlannedPath& s) {
  Check check;
  check.finite("length_m", s.length_m())
      .holds("length_m is negative", s.length_m() >= 0.0)
      .bounded("waypoints", s.waypoints().size(), 512)
      .bounded("dense_path", s.dense_path().size(), 2048);
  for (const auto& waypoint : s.waypoints()) {
    check
        .finite({{"waypoints.x_m", waypoint.x_m()},
                 {"waypoints.y_m", waypoint.y_m()},
                 {"waypoints.heading_rad", waypoint.heading_rad()}})
        .position("waypoints", waypoint.x_m(), waypoint.y_m());
  }
  for (const auto& waypoint : s.dense_path()) {
    check
        .finite({{"dense_path.x_m", waypoint.x_m()},
                 {"dense_path.y_m", waypoint.y_m()},
                 {"dense_path.heading_rad", waypoint.heading_rad()}})
        .position("dense_path", waypoint.x_m(), waypoint.y_m());
  }
  return check.verdict();
}

Verdict check(const msg::MissionState& s) {
  Check check;
  check.enumerated("phase", s.phase(), msg::SAFE_STOP)
      .bounds(s.bounds())
      .holds("phase_since_ns is later than stamp_ns", s.phase_since_ns() <= s.stamp_ns())
      .holds("plan_request_ns is below -1", s.plan_request_ns() >= -1);
  return check.verdict();
}

Verdict check(const msg::GuidanceReference& s) {
  Check check;
  check.enumerated("phase", s.phase(), msg::SAFE_STOP)
      .finite({{"heading_ref_rad", s.heading_ref_rad()},
               {"cross_track_error_m", s.cross_track_error_m()},
               {"target_psi_rad", s.target_psi_rad()}})
      .magnitude("surge_speed_ref_mps", s.surge_speed_ref_mps(), kMaxSpeedMps)
      .magnitude("heading_ref_rate_radps", s.heading_ref_rate_radps(), kMaxYawRateRadps)
      .within("submerged_fraction", s.submerged_fraction(), 0.0, 1.0)
      .point("target", s.target())
      .bounds(s.bounds());
  return check.verdict();
}

Verdict check(const msg::ThrustDemand& s) {
  Check check;
  check.magnitude(
      {{"surge_pct", s.surge_pct()}, {"sway_pct", s.sway_pct()}, {"yaw_pct", s.yaw_pct()}},
      kMaxDemandPct);
  return check.verdict();
}

Verdict check(const msg::KeepAlive&) { return {}; }

Verdict check(const msg::JetStatus& s) {
  Check check;
  check_jet(check, "port", s.port());
  check_jet(check, "starboard", s.starboard());
  return check.verdict();
}

Verdict check(const msg::StingerCommand& s) {
  Check check;
  check.enumerated("request", s.request(), msg::STINGER_LOWER);
  return check.verdict();
}

Verdict check(const msg::StingerState& s) {
  Check check;
  check.enumerated("position", s.position(), msg::RAISING)
      .within("submerged_fraction", s.submerged_fraction(), 0.0, 1.0);
  return check.verdict();
}

Verdict check(const msg::SimTruth& s) {
  Check check;
  check.pose("usv_eta", s.usv_eta())
      .magnitude({{"usv_u_mps", s.usv_u_mps()}, {"usv_v_mps", s.usv_v_mps()}}, kMaxSpeedMps)
      .magnitude("usv_r_radps", s.usv_r_radps(), kMaxYawRateRadps)
      .within("stinger_submerged_fraction", s.stinger_submerged_fraction(), 0.0, 1.0)
      .pose("auv_pose", s.auv_pose())
      .point("stinger_tip", s.stinger_tip())
      .bounded("contacts", s.contacts().size(), 8);
  for (const auto& contact : s.contacts()) {
    check.finite({{"contacts.lateral_error_m", contact.lateral_error_m()},
                  {"contacts.closing_speed_mps", contact.closing_speed_mps()}});
  }
  return check.verdict();
}

Verdict check(const msg::SimClock& s) {
  Check check;
  check.within("time_warp", s.time_warp(), 0.0, kMaxTimeWarp);
  return check.verdict();
}

Verdict check(const msg::Health& s) {
  Check check;
  check.enumerated("level", s.level(), msg::HEALTH_STOPPING)
      .bounded("counters", s.counters().size(), 16);
  return check.verdict();
}

}  // namespace usv::dds::validation
