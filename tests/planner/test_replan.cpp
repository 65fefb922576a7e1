#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "core/angles.hpp"
#include "core/time.hpp"
#include "model/vessel_model.hpp"
#include "planner/async_planner.hpp"
#include "planner/params.hpp"
#include "planner/planner.hpp"
#include "planner/replan.hpp"
#include "planner/turn_radius.hpp"

namespace {

using usv::core::deg2rad;
using usv::core::from_seconds;
using usv::core::Pose2D;
using namespace usv::planner;

const std::vector<Pose2D> kPath{{0.0, 0.0, 0.0}, {100.0, 0.0, 0.0}, {100.0, 100.0, 0.0}};
const Pose2D kAuv{200.0, 50.0, deg2rad(90.0)};

ReplanParams replan_params() { return load_planner_params("").replan; }

TEST(DistanceToPath, IsTheDistanceToTheNearestSegment) {
  EXPECT_NEAR(distance_to_path_m({50.0, 7.0, 0.0}, kPath), 7.0, 1e-12);
  EXPECT_NEAR(distance_to_path_m({110.0, 60.0, 0.0}, kPath), 10.0, 1e-12);
  EXPECT_NEAR(distance_to_path_m({-3.0, -4.0, 0.0}, kPath), 5.0, 1e-12);
  EXPECT_TRUE(std::isinf(distance_to_path_m({0.0, 0.0, 0.0}, {})));
}

TEST(ReplanPolicy, PlansWhenThereIsNoPath) {
  const ReplanPolicy policy(replan_params());
  const ReplanDecision decision = policy.decide(0, {0, 0, 0}, kAuv, {});
  EXPECT_TRUE(decision.replan);
  EXPECT_EQ(decision.reason, ReplanReason::kNoPath);
}

TEST(ReplanPolicy, KeepsThePathWhileNothingChanged) {
  ReplanPolicy policy(replan_params());
  policy.requested(0, kAuv);
  EXPECT_FALSE(policy.decide(from_seconds(10.0), {50.0, 3.0, 0.0}, kAuv, kPath).replan);
}

TEST(ReplanPolicy, ReplansWhenTheAuvMovesOrTurnsPastTheThresholds) {
  const ReplanParams params = replan_params();  // 5 m, 5 deg
  ReplanPolicy policy(params);
  policy.requested(0, kAuv);
  const usv::core::TimeNs later = from_seconds(params.min_interval_s + 0.1);
  Pose2D drifted = kAuv;
  drifted.x_m += params.auv_moved_m * 0.9;
  EXPECT_FALSE(policy.decide(later, {50.0, 0.0, 0.0}, drifted, kPath).replan);
  drifted.x_m = kAuv.x_m + params.auv_moved_m * 1.1;
  EXPECT_EQ(policy.decide(later, {50.0, 0.0, 0.0}, drifted, kPath).reason, ReplanReason::kAuvMoved);
  Pose2D turned = kAuv;
  turned.psi_rad += deg2rad(params.auv_turned_deg + 1.0);
  EXPECT_EQ(policy.decide(later, {50.0, 0.0, 0.0}, turned, kPath).reason, ReplanReason::kAuvTurned);
}

TEST(ReplanPolicy, ReplansWhenTheUsvIsFarOffThePath) {
  const ReplanParams params = replan_params();
  ReplanPolicy policy(params);
  policy.requested(0, kAuv);
  const usv::core::TimeNs later = from_seconds(params.min_interval_s + 0.1);
  EXPECT_FALSE(policy.decide(later, {50.0, params.off_path_m - 1.0, 0.0}, kAuv, kPath).replan);
  EXPECT_EQ(policy.decide(later, {50.0, params.off_path_m + 1.0, 0.0}, kAuv, kPath).reason,
            ReplanReason::kOffPath);
}

TEST(ReplanPolicy, NeverRequestsMoreOftenThanTheMinimumInterval) {
  const ReplanParams params = replan_params();
  ReplanPolicy policy(params);
  policy.requested(from_seconds(100.0), kAuv);
  const Pose2D far_off{50.0, 500.0, 0.0};
  EXPECT_FALSE(
      policy.decide(from_seconds(100.0 + 0.5 * params.min_interval_s), far_off, kAuv, kPath)
          .replan);
  EXPECT_TRUE(
      policy.decide(from_seconds(100.0 + params.min_interval_s), far_off, kAuv, kPath).replan);
  ReplanPolicy copy = policy;  // explicit, copyable state
  copy.reset();
  EXPECT_EQ(copy.decide(0, far_off, kAuv, {}).reason, ReplanReason::kNoPath);
}

Planner make_planner() {
  PlannerParams params = load_planner_params("");
  params.search.time_budget_s = 10.0;  // the iteration cap binds: reproducible
  const TurnRadius radius = derive_turn_radius(
      usv::model::HydroModel(usv::model::raised_stinger_table_2_3()), params.turn);
  return Planner(params, radius.planning_radius_m);
}

std::optional<AsyncPlanResult> wait_for(AsyncPlanner& planner) {
  for (int i = 0; i < 2000; ++i) {  // up to 20 s on a loaded machine
    if (auto result = planner.poll()) return result;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

TEST(AsyncPlanner, DeliversTheSamePathAsThePlannerOnce) {
  const Planner planner = make_planner();
  const Pose2D usv{-150.0, 60.0, 0.0};  // behind the AUV: the search runs
  const PlannedPath direct = planner.plan(usv, kAuv);
  AsyncPlanner async(planner);
  async.request(7, usv, kAuv);
  const std::optional<AsyncPlanResult> result = wait_for(async);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->request_id, 7u);
  ASSERT_TRUE(result->path.has_value());
  EXPECT_EQ(result->path->length_m, direct.length_m);
  EXPECT_EQ(result->path->waypoints.size(), direct.waypoints.size());
  EXPECT_FALSE(async.poll().has_value());  // delivered once
  EXPECT_FALSE(async.busy());
}

TEST(AsyncPlanner, TheLatestRequestWins) {
  AsyncPlanner async(make_planner());
  for (std::uint64_t id = 1; id <= 5; ++id) {
    async.request(id, {-150.0 - 10.0 * static_cast<double>(id), 60.0, 0.0}, kAuv);
  }
  std::uint64_t last_id = 0;
  while (async.busy() || last_id == 0) {
    if (auto result = wait_for(async)) last_id = result->request_id;
  }
  if (auto result = async.poll()) last_id = result->request_id;
  EXPECT_EQ(last_id, 5u);
}

TEST(AsyncPlanner, ReportsAnImpossibleRequestAsAnError) {
  AsyncPlanner async(make_planner());
  async.request(3, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, kAuv);
  const std::optional<AsyncPlanResult> result = wait_for(async);
  ASSERT_TRUE(result.has_value());
  EXPECT_FALSE(result->path.has_value());
  EXPECT_NE(result->error.find("not finite"), std::string::npos);
}

}  // namespace
