#include <gtest/gtest.h>

#include <cmath>

#include "control/predictor.hpp"

using namespace usv;
using control::Vector3;

TEST(Predictor, OneStepIsTheEulerStepOfEquation31) {
  const model::HydroModel model(model::raised_stinger_table_2_3());
  control::PredictorParams p;
  p.alpha_thrust = 0.7;
  p.alpha_hydro = 1.4;
  p.delay_s = 0.1;
  control::StatePredictor predictor(p);
  ASSERT_EQ(predictor.horizon_steps(), 1);
  const Vector3 demand(50.0, 0.0, -20.0);
  predictor.record(demand);
  control::VesselState s;
  s.eta = core::Pose2D{1.0, 2.0, 0.3};
  s.nu = Vector3(1.5, 0.1, 0.02);
  const control::VesselState next = predictor.predict(s, model);
  const Vector3 hydro = model.coriolis_matrix(s.nu) * s.nu + model.damping_matrix(s.nu) * s.nu;
  const Vector3 nu = s.nu + 0.1 * model.mass_inverse() * (0.7 * model.thrust(demand) - 1.4 * hydro);
  EXPECT_NEAR(next.nu.x(), nu.x(), 1e-12);
  EXPECT_NEAR(next.nu.z(), nu.z(), 1e-12);
  EXPECT_NEAR(next.eta.x_m, 1.0 + 0.1 * (std::cos(0.3) * 1.5 - std::sin(0.3) * 0.1), 1e-12);
  EXPECT_NEAR(next.eta.y_m, 2.0 + 0.1 * (std::sin(0.3) * 1.5 + std::cos(0.3) * 0.1), 1e-12);
  EXPECT_NEAR(next.eta.psi_rad, 0.3 + 0.1 * 0.02, 1e-12);
}

TEST(Predictor, UsesTheDemandsSentOverTheDelayOldestFirst) {
  const model::HydroModel model(model::raised_stinger_table_2_3());
  control::PredictorParams p;
  p.delay_s = 0.5;
  control::StatePredictor predictor(p);
  ASSERT_EQ(predictor.horizon_steps(), 5);
  // Only the oldest recorded demand pushes: the prediction must match five Euler steps with
  // that demand first and zeros after.
  predictor.record(Vector3(80.0, 0.0, 0.0));
  for (int i = 0; i < 4; ++i) predictor.record(Vector3::Zero());
  control::VesselState s;
  const control::VesselState got = predictor.predict(s, model);
  Vector3 nu = Vector3::Zero();
  nu += 0.1 * model.mass_inverse() * model.thrust(Vector3(80.0, 0.0, 0.0));
  for (int i = 0; i < 4; ++i) {
    const Vector3 hydro = model.coriolis_matrix(nu) * nu + model.damping_matrix(nu) * nu;
    nu += 0.1 * model.mass_inverse() * -hydro;
  }
  EXPECT_NEAR(got.nu.x(), nu.x(), 1e-12);
  EXPECT_GT(got.eta.x_m, 0.0);
}

TEST(Predictor, DisabledReturnsTheMeasurement) {
  control::PredictorParams p;
  p.enabled = false;
  control::StatePredictor predictor(p);
  predictor.record(Vector3(80.0, 80.0, 80.0));
  control::VesselState s;
  s.nu = Vector3(1.0, 0.0, 0.0);
  const auto got = predictor.predict(s, model::HydroModel(model::raised_stinger_table_2_3()));
  EXPECT_DOUBLE_EQ(got.nu.x(), 1.0);
  EXPECT_DOUBLE_EQ(got.eta.x_m, 0.0);
}
