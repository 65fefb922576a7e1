#pragma once
// Mission phases (figure 4.1 extended by section 6.3). The names are the ones the
// mission/state topic carries.
#include <cstdint>
#include <string>

#include "core/time.hpp"

namespace usv::mission {

enum class Phase : std::uint8_t {
  kIdle = 0,
  kTransit = 1,       // initial phase, eq. 2.4 along the zone waypoints (figure 4.2)
  kApproach = 2,      // eq. 2.6 to the RV point / RV line
  kAlign = 3,         // eq. 2.7 until the thresholds of table 2.6 hold
  kLowerStinger = 4,  // Stinger commanded down, holding the RV pose until it is submerged
  kRecoveryRun = 5,   // eq. 4.4 (or SMC) reversing along ILOS, pure pursuit near the AUV
  kConfirm = 6,       // drive slowly forward: the distance to the AUV stays constant if latched
  kRecovered = 7,     // Stinger raised, stopped
  kReturn = 8,        // back to the RV point after a failed or aborted attempt
  kSafeStop = 9,      // out of attempts (or time): jets to zero, Stinger raised
};
const char* phase_name(Phase phase);
bool is_terminal(Phase phase);

struct Transition {
  core::TimeNs t_ns = 0;
  Phase from = Phase::kIdle;
  Phase to = Phase::kIdle;
  int attempt = 0;
  std::string reason;
};

}  // namespace usv::mission
