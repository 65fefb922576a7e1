#pragma once
// Default validators of the guarded take (subscriber.hpp). check(sample) says whether a
// sample is acceptable and, if not, which kind of fault it has (counted by kind in health)
// and the name of the first bad field and why; invalid_reason(sample) is that reason alone
// ("" for an acceptable sample). They reject what a well-formed CDR stream can still carry
// but no honest writer sends: non-finite numbers, enum values outside their IDL enumeration,
// sequences longer than their IDL bound (fastddsgen 2.3 does not check bounds when
// deserialising), values outside the range their IDL comment gives (demands and demand
// bounds -100..100 %, fractions 0..1, latitude/longitude) and physically absurd magnitudes
// (the limits below), negative ages. Range checks that depend on configuration (demand
// bounds of a phase, geofences) belong to the services; stamps and sequence numbers are
// checked against the reader's clock and the writer's history by dds::SampleGate.
#include <string>

#include "dds/reader_status.hpp"
#include "usv_idl/types.hpp"

namespace usv::dds::validation {

/// Outside these magnitudes a value is garbage whatever the configuration: a local NED
/// position 10 000 km from its origin, a vessel or AUV speed of 50 m/s (~100 kn; the USV of
/// the thesis makes about 10 m/s), a yaw rate of 10 rad/s, a time warp beyond the
/// simulator's own limit.
inline constexpr double kMaxLocalPositionM = 1.0e7;
inline constexpr double kMaxSpeedMps = 50.0;
inline constexpr double kMaxYawRateRadps = 10.0;
inline constexpr double kMaxDemandPct = 100.0;
inline constexpr double kMaxTimeWarp = 1000.0;

struct Verdict {
  RejectKind kind = RejectKind::kOutOfRange;  ///< meaningful only when !ok()
  std::string reason;                         ///< "" when the sample is acceptable
  bool ok() const { return reason.empty(); }
};

Verdict check(const msg::NavRaw& sample);
Verdict check(const msg::NavState& sample);
Verdict check(const msg::AuvFix& sample);
Verdict check(const msg::AuvState& sample);
Verdict check(const msg::PlannedPath& sample);
Verdict check(const msg::MissionState& sample);
Verdict check(const msg::GuidanceReference& sample);
Verdict check(const msg::ThrustDemand& sample);
Verdict check(const msg::KeepAlive& sample);
Verdict check(const msg::JetStatus& sample);
Verdict check(const msg::StingerCommand& sample);
Verdict check(const msg::StingerState& sample);
Verdict check(const msg::SimTruth& sample);
Verdict check(const msg::SimClock& sample);
Verdict check(const msg::Health& sample);

/// The reason of check(sample): "" for an acceptable sample.
template <class T>
std::string invalid_reason(const T& sample) {
  return check(sample).reason;
}

}  // namespace usv::dds::validation
