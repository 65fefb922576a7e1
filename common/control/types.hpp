#pragma once
// Types shared by the control laws: the vessel state they act on and the demand bounds.
#include "core/pose.hpp"
#include "model/vessel_model.hpp"

namespace usv::control {

using model::Vector3;

/// The USV's state as the controller sees it: eta in local NED, nu = [u, v, r] in BODY.
struct VesselState {
  core::Pose2D eta;
  Vector3 nu = Vector3::Zero();
};

/// Symmetric bounds on the Thrust-mode demands [%] (section 2.5.5: [-60, 60] surge and yaw,
/// [-30, 30] sway near the AUV in the first systems; [-80, 80] for all three in table 5.2).
struct DemandLimits {
  double surge_pct = 80.0;
  double sway_pct = 80.0;
  double yaw_pct = 80.0;
  /// Bound on forward (positive) surge when it differs: forward thrust sends the jet stream
  /// astern, toward an AUV behind the Stinger (section 2.1.2), so near the AUV it can be held
  /// to the idle range while reversing keeps its full bound. Negative: same as surge_pct.
  double surge_forward_pct = -1.0;
  Vector3 upper() const {
    return Vector3(surge_forward_pct >= 0.0 ? surge_forward_pct : surge_pct, sway_pct, yaw_pct);
  }
  Vector3 lower() const { return -Vector3(surge_pct, sway_pct, yaw_pct); }
};

}  // namespace usv::control
