#pragma once
// Conversions between the IDL messages (usv::msg) and the logic's types. Every field of a
// message that the logic needs goes through here, in both directions, so that the services
// stay thin and the round trip is tested once.
#include <string>

#include "control/reference.hpp"
#include "control/types.hpp"
#include "mission/auv_tracker.hpp"
#include "mission/guidance_mission.hpp"
#include "mission/phase.hpp"
#include "sim/simulator.hpp"
#include "usv_idl/types.hpp"

namespace usv::adapter {

msg::MissionPhase to_msg(mission::Phase phase);
mission::Phase from_msg(msg::MissionPhase phase);

/// Symmetric limits as a demand box [-l, l] per axis.
msg::DemandBounds to_msg(const control::DemandLimits& limits);
/// The largest symmetric limits inside a demand box (a box that excludes 0 gives 0).
control::DemandLimits from_msg(const msg::DemandBounds& bounds);

/// guidance -> controller. `phase` and the diagnostics travel along for the recording.
msg::GuidanceReference to_msg(const control::Reference& reference, mission::Phase phase,
                              const mission::MissionDiagnostics& diagnostics,
                              std::uint64_t source_seq);
/// controller side; "" on success, else why the message cannot be used.
std::string from_msg(const msg::GuidanceReference& message, control::Reference& reference);

/// The AUV estimate as auv/state (the pose is the nose pose) and back.
msg::AuvState to_msg(const mission::AuvEstimate& estimate, core::TimeNs stamp_ns,
                     bool pose_changed);
mission::AuvEstimate from_msg(const msg::AuvState& message);

msg::NavState to_msg(const control::VesselState& state, core::TimeNs stamp_ns);
control::VesselState from_msg(const msg::NavState& message);

msg::ThrustDemand to_msg(const control::Vector3& demand_pct, core::TimeNs stamp_ns,
                         std::uint64_t source_seq);
control::Vector3 from_msg(const msg::ThrustDemand& message);

/// Stinger: mission command -> request, request -> simulator command, simulator state -> msg.
msg::StingerRequest to_msg(mission::StingerCommand command);
sim::StingerCommand to_sim(msg::StingerRequest request);
msg::StingerPosition to_msg(sim::StingerState state);

/// True when `demand` lies inside `bounds` on every axis (with `tolerance_pct`).
bool within(const msg::DemandBounds& bounds, const msg::ThrustDemand& demand,
            double tolerance_pct = 1e-9);

}  // namespace usv::adapter
