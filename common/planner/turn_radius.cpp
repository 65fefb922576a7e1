#include "planner/turn_radius.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace usv::planner {

SteadyTurn steady_turn(const model::HydroModel& model, double surge_demand_pct,
                       double yaw_demand_pct) {
  const model::Vector3 force = model.thrust(model::Vector3(surge_demand_pct, 0.0, yaw_demand_pct));
  const auto nu_dot = [&](const model::Vector3& nu) { return model.acceleration(nu, force); };
  // The slowest mode is surge (m / X_u ~ 40 s); 0.1 s RK4 steps are far inside stability and
  // 3000 s of simulated time is ample to settle to machine precision.
  constexpr double kStep_s = 0.1;
  constexpr int kMaxSteps = 30000;
  constexpr double kSettled = 1e-12;
  model::Vector3 nu = model::Vector3::Zero();
  double residual = nu_dot(nu).norm();
  for (int step = 0; step < kMaxSteps && residual > kSettled; ++step) {
    const model::Vector3 k1 = nu_dot(nu);
    const model::Vector3 k2 = nu_dot(nu + 0.5 * kStep_s * k1);
    const model::Vector3 k3 = nu_dot(nu + 0.5 * kStep_s * k2);
    const model::Vector3 k4 = nu_dot(nu + kStep_s * k3);
    nu += kStep_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    residual = nu_dot(nu).norm();
  }
  if (!(residual <= 1e-9)) {
    throw std::runtime_error("steady turn did not settle (residual " + std::to_string(residual) +
                             ")");
  }
  SteadyTurn turn;
  turn.surge_ms = nu.x();
  turn.sway_ms = nu.y();
  turn.yaw_rate_rads = nu.z();
  turn.speed_ms = std::hypot(nu.x(), nu.y());
  turn.residual = residual;
  if (std::abs(turn.yaw_rate_rads) < 1e-9) {
    throw std::runtime_error("steady turn has no yaw rate: the demands do not turn the boat");
  }
  turn.radius_m = turn.speed_ms / std::abs(turn.yaw_rate_rads);
  return turn;
}

TurnRadius derive_turn_radius(const model::HydroModel& raised, const TurnParams& params) {
  TurnRadius result;
  result.starboard =
      steady_turn(raised, params.transit_surge_demand_pct, params.max_yaw_demand_pct);
  result.port = steady_turn(raised, params.transit_surge_demand_pct, -params.max_yaw_demand_pct);
  if (result.starboard.yaw_rate_rads <= 0.0 || result.port.yaw_rate_rads >= 0.0) {
    throw std::runtime_error(
        "the transit demands cannot turn the boat both ways: increase max_yaw_demand_pct");
  }
  result.min_radius_m = std::max(result.starboard.radius_m, result.port.radius_m);
  result.planning_radius_m = params.radius_margin * result.min_radius_m;
  return result;
}

}  // namespace usv::planner
