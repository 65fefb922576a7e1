#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "guidance/guidance.hpp"

using namespace usv;

TEST(PurePursuit, PointsStraightAtTheWaypointInNed) {
  // eq. 2.4: atan2(e_y, e_x) with x north, y east: a waypoint due east is heading +90 deg.
  EXPECT_NEAR(guidance::pure_pursuit_heading(0, 0, 0, 10), core::kPi / 2, 1e-12);
  EXPECT_NEAR(guidance::pure_pursuit_heading(0, 0, -10, 0), core::kPi, 1e-12);
  EXPECT_NEAR(guidance::pure_pursuit_heading(5, 5, 0, 0), -3 * core::kPi / 4, 1e-12);
}

TEST(PathCoordinates, CrossTrackIsPositiveToStarboardOfThePath) {
  // Path heading north through the origin: a point 3 m east is 3 m to starboard.
  const auto pc = guidance::path_coordinates(0, 0, 0.0, 10, 3);
  EXPECT_NEAR(pc.along_m, 10, 1e-12);
  EXPECT_NEAR(pc.cross_m, 3, 1e-12);
  // Path heading east: a point to the north is to port.
  const auto east = guidance::path_coordinates(0, 0, core::kPi / 2, 2, 5);
  EXPECT_NEAR(east.along_m, 5, 1e-12);
  EXPECT_NEAR(east.cross_m, -2, 1e-12);
}

TEST(Los, SteersBackTowardThePathByAtanOfCrossTrackOverLookahead) {
  // eq. 4.3 by hand: pi_p = 0, y_e = 5, Delta = 5 -> course = -atan(1) = -45 deg.
  EXPECT_NEAR(guidance::los_course(0.0, 5.0, 5.0), -core::kPi / 4, 1e-12);
  EXPECT_NEAR(guidance::los_course(1.0, 0.0, 10.0), 1.0, 1e-12);
}

TEST(NonlinearIlos, IntegratorFollowsEquation52) {
  guidance::IlosParams p;
  p.lookahead_m = 10.0;
  p.kappa = 0.05;
  guidance::NonlinearIlos ilos(p);
  // First step from y_int = 0: y_int_dot = Delta y_e / (Delta^2 + y_e^2) = 10*2/(100+4).
  const double course = ilos.course(0.0, 2.0, 0.1);
  const double y_int = 0.1 * 10.0 * 2.0 / 104.0;
  EXPECT_NEAR(ilos.integral_m(), y_int, 1e-12);
  EXPECT_NEAR(course, -std::atan(2.0 / 10.0 + 0.05 / 10.0 * y_int), 1e-12);
}

TEST(NonlinearIlos, WithKappaZeroIsPlainLos) {
  guidance::IlosParams p;
  p.lookahead_m = 5.0;
  p.kappa = 0.0;
  guidance::NonlinearIlos ilos(p);
  for (int i = 0; i < 50; ++i) ilos.course(0.3, 2.0, 0.1);
  EXPECT_NEAR(ilos.course(0.3, 2.0, 0.1), guidance::los_course(0.3, 2.0, 5.0), 1e-12);
}

TEST(NonlinearIlos, IntegralIsSaturatedAndResettable) {
  guidance::IlosParams p;
  p.integral_limit_m = 1.0;
  guidance::NonlinearIlos ilos(p);
  for (int i = 0; i < 10000; ++i) ilos.course(0.0, 5.0, 0.1);
  EXPECT_DOUBLE_EQ(ilos.integral_m(), 1.0);
  ilos.reset();
  EXPECT_DOUBLE_EQ(ilos.integral_m(), 0.0);
}

TEST(Rendezvous, RvPointIsSixtyMetresAlongTheAuvHeading) {
  const core::Pose2D nose{10.0, -5.0, core::kPi / 2};  // AUV heading east
  const core::Pose2D rv = guidance::rendezvous_point(nose, 60.0);
  EXPECT_NEAR(rv.x_m, 10.0, 1e-9);
  EXPECT_NEAR(rv.y_m, 55.0, 1e-9);
  EXPECT_DOUBLE_EQ(rv.psi_rad, nose.psi_rad);
}

TEST(RvLine, ClosestPointLiesOnTheAxisWithinTheSegment) {
  guidance::RvLine line{core::Pose2D{0, 0, 0.0}, 40.0, 80.0};
  const core::Pose2D beside = line.closest_point(55.0, 7.0);
  EXPECT_NEAR(beside.x_m, 55.0, 1e-12);
  EXPECT_NEAR(beside.y_m, 0.0, 1e-12);
  const core::Pose2D far = line.closest_point(200.0, 3.0);
  EXPECT_NEAR(far.x_m, 80.0, 1e-12);
  const core::Pose2D near = line.closest_point(-20.0, 3.0);
  EXPECT_NEAR(near.x_m, 40.0, 1e-12);
}

TEST(NonlinearIlos, ConditionalIntegrationHoldsFarFromThePath) {
  guidance::IlosParams p;
  p.integrate_within_m = 1.0;
  guidance::NonlinearIlos ilos(p);
  for (int i = 0; i < 100; ++i) ilos.course(0.0, 3.0, 0.1);
  EXPECT_DOUBLE_EQ(ilos.integral_m(), 0.0);
  ilos.course(0.0, 0.5, 0.1);
  EXPECT_GT(ilos.integral_m(), 0.0);
}

TEST(PathCoordinates, GivenSineAndCosineMatchTheAngleFormsExactly) {
  // Guidance passes the sine and cosine it holds already; the results must be those of the
  // angle forms bit for bit, so that lockstep missions do not change with it.
  for (double psi : {-3.1, -1.2, 0.0, 0.4, 2.9}) {
    const core::SinCos axis = core::sincos(psi);
    const guidance::PathCoordinates by_angle =
        guidance::path_coordinates(3.0, -4.0, psi, 20.0, 7.5);
    const guidance::PathCoordinates by_axis =
        guidance::path_coordinates(3.0, -4.0, axis, 20.0, 7.5);
    EXPECT_EQ(by_angle.along_m, by_axis.along_m);
    EXPECT_EQ(by_angle.cross_m, by_axis.cross_m);
    const core::Pose2D nose{10.0, -2.0, psi};
    const core::Pose2D rv_by_angle = guidance::rendezvous_point(nose, 60.0);
    const core::Pose2D rv_by_axis = guidance::rendezvous_point(nose, axis, 60.0);
    EXPECT_EQ(rv_by_angle.x_m, rv_by_axis.x_m);
    EXPECT_EQ(rv_by_angle.y_m, rv_by_axis.y_m);
    EXPECT_EQ(rv_by_angle.psi_rad, psi);
    EXPECT_NEAR(rv_by_angle.x_m, 10.0 + 60.0 * std::cos(psi), 1e-12);
    EXPECT_NEAR(rv_by_angle.y_m, -2.0 + 60.0 * std::sin(psi), 1e-12);
  }
}
