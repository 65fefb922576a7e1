#pragma once
// Default validators of the guarded take (subscriber.hpp): invalid_reason(sample) is "" for
// an acceptable sample, else the name of the first bad field and why. They reject what a
// well-formed CDR stream can still carry but no honest writer sends: non-finite numbers,
// enum values outside their IDL enumeration, sequences longer than their IDL bound
// (fastddsgen 2.3 does not check bounds when deserialising), negative ages. Range checks
// that depend on configuration (demand bounds, geofences) belong to the services.
#include <string>

#include "usv_idl/types.hpp"

namespace usv::dds::validation {

std::string invalid_reason(const msg::NavRaw& sample);
std::string invalid_reason(const msg::NavState& sample);
std::string invalid_reason(const msg::AuvFix& sample);
std::string invalid_reason(const msg::AuvState& sample);
std::string invalid_reason(const msg::PlannedPath& sample);
std::string invalid_reason(const msg::MissionState& sample);
std::string invalid_reason(const msg::GuidanceReference& sample);
std::string invalid_reason(const msg::ThrustDemand& sample);
std::string invalid_reason(const msg::KeepAlive& sample);
std::string invalid_reason(const msg::JetStatus& sample);
std::string invalid_reason(const msg::StingerCommand& sample);
std::string invalid_reason(const msg::StingerState& sample);
std::string invalid_reason(const msg::SimTruth& sample);
std::string invalid_reason(const msg::SimClock& sample);
std::string invalid_reason(const msg::Health& sample);

}  // namespace usv::dds::validation
