#include <gtest/gtest.h>

#include <cmath>

#include "model/vessel_model.hpp"

using usv::model::HydroModel;
using usv::model::Vector3;

namespace {
const std::string kVesselFile = std::string(USV_SOURCE_DIR) + "/config/vessel/odin_stinger.yaml";

// Integrates nu_dot = M^-1 (tau - C nu - D nu) with a constant force until steady.
Vector3 steady_velocity(const HydroModel& model, const Vector3& force) {
  Vector3 nu = Vector3::Zero();
  const double dt = 0.01;
  for (int i = 0; i < 200000; ++i) nu += dt * model.acceleration(nu, force);
  return nu;
}
}  // namespace

TEST(VesselModel, VesselFileHoldsTheThesisTablesExactly) {
  const auto vessel = usv::model::load_vessel(kVesselFile);
  const auto raised = usv::model::raised_stinger_table_2_3();
  const auto submerged = usv::model::submerged_stinger_table_2_2();
  EXPECT_EQ(vessel.raised.I_z, raised.I_z);
  EXPECT_EQ(vessel.raised.N_rr, raised.N_rr);
  EXPECT_EQ(vessel.raised.k9, raised.k9);
  EXPECT_EQ(vessel.submerged.I_z, submerged.I_z);
  EXPECT_EQ(vessel.submerged.x_g, submerged.x_g);
  EXPECT_EQ(vessel.submerged.k7_neg, submerged.k7_neg);
  EXPECT_EQ(vessel.submerged.k6, submerged.k6);
}

TEST(VesselModel, RaisedModelSettlesAtTheThesisSpeedsUnder100N) {
  // Thesis section 3.4.2: 100 N along BODY x gives 0.41 m/s surge; along y 0.06 m/s sway.
  const HydroModel raised(usv::model::raised_stinger_table_2_3());
  const Vector3 surge = steady_velocity(raised, Vector3(100.0, 0.0, 0.0));
  EXPECT_NEAR(surge.x(), 0.41, 0.005);
  EXPECT_NEAR(surge.y(), 0.0, 1e-9);
  const Vector3 sway = steady_velocity(raised, Vector3(0.0, 100.0, 0.0));
  EXPECT_NEAR(sway.y(), 0.06, 0.005);
  EXPECT_NEAR(sway.x(), 0.0, 1e-9);
}

TEST(VesselModel, ForwardFactorScalesXdInEveryTerm) {
  const auto p = usv::model::submerged_stinger_table_2_2();
  const HydroModel model(p);
  const Vector3 forward = model.thrust(Vector3(50.0, 0.0, 0.0));
  const double x = p.k9 * 50.0;
  EXPECT_DOUBLE_EQ(forward.x(), p.k0 * x + p.k1 * x * x);
  EXPECT_DOUBLE_EQ(forward.z(), p.k7_pos * x);
  const Vector3 reverse = model.thrust(Vector3(-50.0, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(reverse.x(), -p.k0 * 50.0 - p.k1 * 2500.0);
  EXPECT_DOUBLE_EQ(reverse.z(), p.k7_neg * -50.0);
}

TEST(VesselModel, SwayAndYawTermsFollowEquation22) {
  const auto p = usv::model::raised_stinger_table_2_3();
  const HydroModel model(p);
  const Vector3 tau = model.thrust(Vector3(0.0, 20.0, -30.0));
  EXPECT_DOUBLE_EQ(tau.y(), p.k2 * 20.0 + p.k3 * 400.0 + p.k4 * -30.0);
  EXPECT_DOUBLE_EQ(tau.z(), p.k5 * -30.0 + p.k6 * -900.0 + p.k8 * 20.0);
}

TEST(VesselModel, JacobianMatchesFiniteDifferences) {
  const HydroModel model(usv::model::submerged_stinger_table_2_2());
  const Vector3 demand(-35.0, 12.0, 47.0);
  const auto jacobian = model.thrust_jacobian(demand);
  for (int j = 0; j < 3; ++j) {
    Vector3 step = Vector3::Zero();
    step(j) = 1e-4;
    const Vector3 numeric = (model.thrust(demand + step) - model.thrust(demand - step)) / 2e-4;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(jacobian(i, j), numeric(i), 1e-6);
  }
}

TEST(VesselModel, CurvatureIsTheOnlySecondDerivativeOfTheThrust) {
  // Second central differences of f: on the diagonal d2 f_i / d d_i2 is thrust_curvature()[i],
  // every other second derivative is zero (away from the kink at x_d = 0), for both tables and
  // both signs of every demand.
  for (const auto& params :
       {usv::model::raised_stinger_table_2_3(), usv::model::submerged_stinger_table_2_2()}) {
    const HydroModel model(params);
    for (const Vector3& demand : {Vector3(-35.0, 12.0, 47.0), Vector3(40.0, -20.0, -60.0)}) {
      const Vector3 curvature = model.thrust_curvature(demand);
      const double h = 1e-2;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          Vector3 da = Vector3::Zero(), db = Vector3::Zero();
          da(a) = h;
          db(b) = h;
          const Vector3 second = (model.thrust(demand + da + db) - model.thrust(demand + da - db) -
                                  model.thrust(demand - da + db) + model.thrust(demand - da - db)) /
                                 (4.0 * h * h);
          for (int i = 0; i < 3; ++i) {
            const double want = (a == b && b == i) ? curvature(i) : 0.0;
            EXPECT_NEAR(second(i), want, 1e-6) << "f_" << i << " d" << a << " d" << b;
          }
        }
      }
    }
  }
}

TEST(VesselModel, CoriolisDoesNoWork) {
  // nu^T C(nu) nu = 0 for the skew-symmetric rigid-body Coriolis matrix.
  const HydroModel model(usv::model::submerged_stinger_table_2_2());
  const Vector3 nu(1.2, -0.3, 0.05);
  EXPECT_NEAR(nu.dot(model.coriolis_matrix(nu) * nu), 0.0, 1e-9);
}

TEST(VesselModel, HydrodynamicForceIsTheMatrixProductsWrittenOut) {
  // C(nu) nu + D(nu) nu of eq. 2.1 without the matrices, for both tables and every sign.
  for (const auto& params :
       {usv::model::raised_stinger_table_2_3(), usv::model::submerged_stinger_table_2_2()}) {
    const HydroModel model(params);
    for (const Vector3& nu :
         {Vector3(1.2, -0.3, 0.05), Vector3(-0.4, 0.6, -0.2), Vector3(0.0, 0.0, 0.0)}) {
      const Vector3 want = model.coriolis_matrix(nu) * nu + model.damping_matrix(nu) * nu;
      EXPECT_LT((model.hydrodynamic_force(nu) - want).norm(), 1e-9 * (1.0 + want.norm()));
      const Vector3 force(300.0, -40.0, 25.0);
      EXPECT_LT((model.acceleration(nu, force) - model.mass_inverse() * (force - want)).norm(),
                1e-12);
    }
  }
}

TEST(VesselModel, KinematicsRotateBodyVelocityIntoNed) {
  const Vector3 eta(0.0, 0.0, M_PI / 2.0);
  const Vector3 rate = usv::model::eta_dot(eta, Vector3(1.0, 0.0, 0.1));
  EXPECT_NEAR(rate.x(), 0.0, 1e-12);  // heading east: forward motion goes east
  EXPECT_NEAR(rate.y(), 1.0, 1e-12);
  EXPECT_NEAR(rate.z(), 0.1, 1e-12);
}

TEST(VesselModel, BlendMovesBetweenTheTwoModels) {
  const usv::model::Vessel vessel(usv::model::load_vessel(kVesselFile));
  EXPECT_EQ(vessel.at(0.0).params().I_z, vessel.params().raised.I_z);
  EXPECT_EQ(vessel.at(1.0).params().I_z, vessel.params().submerged.I_z);
  const double half = vessel.at(0.5).params().I_z;
  EXPECT_NEAR(half, 0.5 * (vessel.params().raised.I_z + vessel.params().submerged.I_z), 1e-9);
}
