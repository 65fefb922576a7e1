#pragma once
// Minimum turning radius of the USV in transit, derived from the raised-Stinger model
// (thesis eq. 2.1 and 2.3, table 2.3), not guessed.
//
// In a steady turn nu_dot = 0, so eq. 2.1 reduces to C(nu) nu + D(nu) nu = f(tau_d): with the
// transit surge demand and the largest yaw demand of the transit phase held constant, the
// USV settles at a constant (u, v, r) and sails a circle of radius R = U / |r| with
// U = sqrt(u^2 + v^2). The model is not symmetric (k7 x_d turns the boat to starboard at
// zero yaw demand, and k4 couples yaw demand into sway), so the two sides give different
// radii; a Dubins path turns both ways with one radius, so R_min is the larger of the two.
#include "model/vessel_model.hpp"
#include "planner/params.hpp"

namespace usv::planner {

struct SteadyTurn {
  double surge_ms = 0.0;       // u
  double sway_ms = 0.0;        // v
  double yaw_rate_rads = 0.0;  // r (positive: to starboard)
  double speed_ms = 0.0;       // U = |(u, v)|
  double radius_m = 0.0;       // U / |r|
  double residual = 0.0;       // |nu_dot| at the solution (0 at a true steady state)
};

/// The steady state of eq. 2.1 under constant demands [%], found by integrating the model
/// from rest (RK4) until the acceleration vanishes. Throws std::runtime_error if it does not
/// settle, or if the steady yaw rate is zero (no turn).
SteadyTurn steady_turn(const model::HydroModel& model, double surge_demand_pct,
                       double yaw_demand_pct);

struct TurnRadius {
  SteadyTurn starboard;      // yaw demand +max
  SteadyTurn port;           // yaw demand -max
  double min_radius_m;       // R_min: the larger radius of the two sides
  double planning_radius_m;  // radius_margin * R_min: the Dubins radius of the planner
};

/// R_min of the given (raised-Stinger) model with the transit demands of `params`.
TurnRadius derive_turn_radius(const model::HydroModel& raised, const TurnParams& params);

}  // namespace usv::planner
