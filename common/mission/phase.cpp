#include "mission/phase.hpp"

namespace usv::mission {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kIdle:
      return "IDLE";
    case Phase::kTransit:
      return "TRANSIT";
    case Phase::kApproach:
      return "APPROACH";
    case Phase::kAlign:
      return "ALIGN";
    case Phase::kLowerStinger:
      return "LOWER_STINGER";
    case Phase::kRecoveryRun:
      return "RECOVERY_RUN";
    case Phase::kConfirm:
      return "CONFIRM";
    case Phase::kRecovered:
      return "RECOVERED";
    case Phase::kReturn:
      return "RETURN";
    case Phase::kSafeStop:
      return "SAFE_STOP";
  }
  return "UNKNOWN";
}

bool is_terminal(Phase phase) { return phase == Phase::kRecovered || phase == Phase::kSafeStop; }

}  // namespace usv::mission
