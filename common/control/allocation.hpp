#pragma once
// Thrust allocation (eq. 2.5): the demands tau_d that minimise (tau_ref - f(tau_d))^2 within
// the phase's bounds (section 2.5.5), through the active model's f and its Jacobian.
//
// Two modes. kSurgeYaw treats the USV as under-actuated (section 2.1.1: sway demands give
// little sway force and much yaw moment): y_d = 0 and only X and N are matched. kFull uses
// all three demands (the 3-DOF alignment of eq. 2.7).
#include "control/types.hpp"
#include "model/vessel_model.hpp"

namespace usv::control {

enum class AllocationMode { kSurgeYaw, kFull };

struct AllocationResult {
  Vector3 demand_pct = Vector3::Zero();
  Vector3 force = Vector3::Zero();  // f(demand_pct), what the model says the demand gives
  bool saturated = false;           // a demand sits on its bound
  int iterations = 0;               // Gauss-Newton iterations; 0 when solved in closed form
};

/// Bounded Gauss-Newton with an active set: a demand that hits its bound while the step still
/// pushes outward is held there and the remaining demands are solved for the rest. The
/// minimiser is computed in closed form (surge-yaw) or by a 2 x 2 Newton solve (full) whenever
/// the sway and yaw demands it needs are within their bounds (the same point the iteration
/// converges to, see allocation.cpp).
AllocationResult allocate(const model::HydroModel& model, const Vector3& force_ref,
                          const DemandLimits& limits, AllocationMode mode);

}  // namespace usv::control
