#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/vessel_model.hpp"
#include "planner/params.hpp"
#include "planner/turn_radius.hpp"

namespace {

using namespace usv;

TEST(SteadyTurn, SatisfiesEquation21WithZeroAcceleration) {
  const model::HydroModel raised(model::raised_stinger_table_2_3());
  const planner::SteadyTurn turn = planner::steady_turn(raised, 80.0, 80.0);
  const model::Vector3 nu(turn.surge_ms, turn.sway_ms, turn.yaw_rate_rads);
  const model::Vector3 force = raised.thrust(model::Vector3(80.0, 0.0, 80.0));
  // C(nu) nu + D(nu) nu = f(tau_d) at the steady state.
  const model::Vector3 lhs = raised.coriolis_matrix(nu) * nu + raised.damping_matrix(nu) * nu;
  EXPECT_NEAR((lhs - force).norm(), 0.0, 1e-6 * force.norm());
  EXPECT_GT(turn.surge_ms, 0.0);
  EXPECT_GT(turn.yaw_rate_rads, 0.0);  // positive yaw demand turns to starboard
}

// An independent check of R = U / r: sail the model (eq. 2.1 and the kinematics) with the
// demands held, and measure the circle the USV actually draws once the turn has settled.
double sailed_circle_radius(const model::HydroModel& model, double surge_pct, double yaw_pct) {
  const model::Vector3 force = model.thrust(model::Vector3(surge_pct, 0.0, yaw_pct));
  model::Vector3 eta = model::Vector3::Zero();
  model::Vector3 nu = model::Vector3::Zero();
  const double dt = 0.01;
  std::vector<model::Vector3> track;
  for (int step = 0; step < 60000; ++step) {  // 600 s: settle, then record the last 100 s
    nu += dt * model.acceleration(nu, force);
    eta += dt * model::eta_dot(eta, nu);
    if (step >= 50000) track.push_back(eta);
  }
  // Largest chord over several full circles = the diameter.
  double diameter = 0.0;
  for (std::size_t i = 0; i < track.size(); i += 10) {
    for (std::size_t j = i; j < track.size(); j += 10) {
      diameter =
          std::max(diameter, std::hypot(track[i].x() - track[j].x(), track[i].y() - track[j].y()));
    }
  }
  return 0.5 * diameter;
}

TEST(SteadyTurn, RadiusMatchesTheCircleTheModelSails) {
  const model::HydroModel raised(model::raised_stinger_table_2_3());
  for (double yaw : {80.0, -80.0, 50.0}) {
    const planner::SteadyTurn turn = planner::steady_turn(raised, 80.0, yaw);
    EXPECT_NEAR(sailed_circle_radius(raised, 80.0, yaw), turn.radius_m, 0.01 * turn.radius_m)
        << "yaw demand " << yaw;
  }
}

TEST(TurnRadius, RMinIsTheWiderSideAndShrinksWithMoreYawDemand) {
  const model::HydroModel raised(model::raised_stinger_table_2_3());
  planner::TurnParams params = config::default_params<planner::TurnParams>();
  const planner::TurnRadius radius = planner::derive_turn_radius(raised, params);
  // The raised model turns tighter to starboard (k7 x_d adds a starboard moment), so the
  // port turn binds.
  EXPECT_LT(radius.starboard.radius_m, radius.port.radius_m);
  EXPECT_DOUBLE_EQ(radius.min_radius_m, radius.port.radius_m);
  EXPECT_DOUBLE_EQ(radius.planning_radius_m, params.radius_margin * radius.min_radius_m);
  params.max_yaw_demand_pct = 100.0;
  EXPECT_LT(planner::derive_turn_radius(raised, params).min_radius_m, radius.min_radius_m);
}

}  // namespace
