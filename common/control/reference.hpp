#pragma once
// What guidance hands the controller each tick (the guidance/reference topic): which law of
// which phase runs, its targets, and the demand bounds of the phase. The controller needs
// nothing else from the mission, so the DDS controller service converts one message into this.
#include <cstdint>

#include "control/types.hpp"
#include "core/time.hpp"

namespace usv::control {

enum class ControlLaw : std::uint8_t {
  kIdle = 0,          // zero demands (jets idle, neutral)
  kTransit = 1,       // eq. 2.4 toward `target`
  kApproach = 2,      // eq. 2.6 toward `target`
  kAlign = 3,         // eq. 2.7 on the pose `target`
  kSpeedHeading = 4,  // eq. 4.4 (or SMC heading): speed_ref and heading_ref
};
const char* law_name(ControlLaw law);

struct Reference {
  core::TimeNs stamp_ns = 0;
  ControlLaw law = ControlLaw::kIdle;
  core::Pose2D target;           // waypoint / RV pose [m, m, rad]
  double heading_ref_rad = 0.0;  // for kSpeedHeading
  double heading_ref_rate_rad_s = 0.0;
  double speed_ref_m_s = 0.0;        // surge speed reference for kSpeedHeading
  bool smc_heading = false;          // kSpeedHeading heading by eq. 4.8 instead of eq. 4.4
  DemandLimits limits;               // the phase's demand bounds (also the gateway's)
  double submerged_fraction = 0.0;   // Stinger state: which model is active (0 raised)
  std::uint32_t phase_sequence = 0;  // increments on every phase change: resets integrators
};

}  // namespace usv::control
