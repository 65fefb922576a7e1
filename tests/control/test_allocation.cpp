#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/allocation.hpp"
#include "core/random.hpp"

using namespace usv;
using control::AllocationMode;
using control::Vector3;

namespace {
const control::DemandLimits kBounds{80.0, 80.0, 80.0};
double relative_error(double got, double want) {
  return std::abs(got - want) / std::max(std::abs(want), 1.0);
}
}  // namespace

TEST(Allocation, InvertsTheModelWithinOnePercentInsideTheBounds) {
  // Forces produced by random demands inside the bounds must be reproduced within 1 %.
  core::RandomStream random(7, 1);
  for (const auto& params :
       {model::raised_stinger_table_2_3(), model::submerged_stinger_table_2_2()}) {
    const model::HydroModel model(params);
    for (int i = 0; i < 500; ++i) {
      const Vector3 demand(random.uniform(-79, 79), random.uniform(-79, 79),
                           random.uniform(-79, 79));
      const Vector3 force = model.thrust(demand);
      const auto result = control::allocate(model, force, kBounds, AllocationMode::kFull);
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(relative_error(result.force[k], force[k]), 0.01)
            << "axis " << k << " demand " << demand.transpose();
      }
    }
  }
}

TEST(Allocation, SurgeYawModeKeepsSwayDemandAtZero) {
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  const Vector3 demand(-60.0, 0.0, 35.0);
  const Vector3 force = model.thrust(demand);
  const auto result = control::allocate(model, Vector3(force.x(), 12345.0, force.z()), kBounds,
                                        AllocationMode::kSurgeYaw);
  EXPECT_DOUBLE_EQ(result.demand_pct.y(), 0.0);
  EXPECT_NEAR(result.demand_pct.x(), -60.0, 0.6);
  EXPECT_NEAR(result.demand_pct.z(), 35.0, 0.35);
  EXPECT_FALSE(result.saturated);
}

TEST(Allocation, SaturatesAtTheBoundsOutsideThem) {
  const model::HydroModel model(model::raised_stinger_table_2_3());
  const auto big =
      control::allocate(model, Vector3(1e6, 0.0, -1e6), kBounds, AllocationMode::kSurgeYaw);
  EXPECT_DOUBLE_EQ(big.demand_pct.x(), 80.0);
  EXPECT_DOUBLE_EQ(big.demand_pct.z(), -80.0);
  EXPECT_TRUE(big.saturated);
  const control::DemandLimits near{60.0, 30.0, 60.0};
  const auto sway = control::allocate(model, Vector3(0.0, 1e5, 0.0), near, AllocationMode::kFull);
  EXPECT_LE(std::abs(sway.demand_pct.y()), 30.0);
  EXPECT_LE(std::abs(sway.demand_pct.z()), 60.0);
  EXPECT_DOUBLE_EQ(sway.demand_pct.y(), 30.0);
}

TEST(Allocation, ZeroForceGivesZeroDemand) {
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  const auto r = control::allocate(model, Vector3::Zero(), kBounds, AllocationMode::kFull);
  EXPECT_LT(r.demand_pct.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Allocation, ForwardSurgeCanBeBoundTighterThanReverse) {
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  control::DemandLimits limits{80.0, 80.0, 80.0, 60.0};
  const auto forward =
      control::allocate(model, Vector3(1e5, 0, 0), limits, AllocationMode::kSurgeYaw);
  EXPECT_DOUBLE_EQ(forward.demand_pct.x(), 60.0);
  const auto reverse =
      control::allocate(model, Vector3(-1e5, 0, 0), limits, AllocationMode::kSurgeYaw);
  EXPECT_DOUBLE_EQ(reverse.demand_pct.x(), -80.0);
}

TEST(Allocation, FullModeCancelsTheSwayForceOfAYawDemand) {
  // Submerged: k4 n_d makes a sway force; with Y_ref = 0 the sway demand takes it out.
  const model::HydroModel model(model::submerged_stinger_table_2_2());
  const Vector3 ref(-300.0, 0.0, 60.0);
  const auto surge_yaw = control::allocate(model, ref, kBounds, AllocationMode::kSurgeYaw);
  const auto full = control::allocate(model, ref, kBounds, AllocationMode::kFull);
  EXPECT_GT(std::abs(surge_yaw.force.y()), 20.0);
  EXPECT_LT(std::abs(full.force.y()), 1.0);
  EXPECT_NEAR(full.force.z(), 60.0, 0.6);
  EXPECT_NE(full.demand_pct.y(), 0.0);
}

TEST(Allocation, SurgeYawResultIsTheBoundedLeastSquaresMinimum) {
  // Eq. 2.5 over y_d = 0: the returned demand's cost must not exceed the smallest cost on a
  // fine grid of feasible demands, whether it was solved in closed form (inside the bounds)
  // or by the iteration (yaw demand saturated: surge and yaw residuals trade off).
  core::RandomStream random(11, 1);
  const control::DemandLimits near{60.0, 30.0, 60.0, 10.0};
  int closed_form = 0, iterated = 0;
  for (const auto& params :
       {model::raised_stinger_table_2_3(), model::submerged_stinger_table_2_2()}) {
    const model::HydroModel model(params);
    for (const control::DemandLimits& limits : {kBounds, near}) {
      for (int i = 0; i < 40; ++i) {
        const Vector3 ref(random.uniform(-2500, 2500), 0.0, random.uniform(-1000, 1000));
        const auto result = control::allocate(model, ref, limits, AllocationMode::kSurgeYaw);
        (result.iterations == 0 ? closed_form : iterated) += 1;
        auto cost = [&](const Vector3& demand) {
          const Vector3 r = ref - model.thrust(demand);
          return r.x() * r.x() + r.z() * r.z();
        };
        double grid_min = 1e300;
        const Vector3 lo = limits.lower(), hi = limits.upper();
        for (int a = 0; a <= 200; ++a) {
          for (int b = 0; b <= 200; ++b) {
            const Vector3 d(lo.x() + (hi.x() - lo.x()) * a / 200.0, 0.0,
                            lo.z() + (hi.z() - lo.z()) * b / 200.0);
            grid_min = std::min(grid_min, cost(d));
          }
        }
        EXPECT_LE(cost(result.demand_pct), grid_min * (1.0 + 1e-9) + 1e-12)
            << "ref " << ref.transpose() << " demand " << result.demand_pct.transpose();
        EXPECT_EQ(result.demand_pct.y(), 0.0);
        EXPECT_TRUE((result.demand_pct.array() >= lo.array() - 1e-12).all() &&
                    (result.demand_pct.array() <= hi.array() + 1e-12).all());
      }
    }
  }
  // Both ways of solving were exercised.
  EXPECT_GT(closed_form, 20);
  EXPECT_GT(iterated, 5);
}

namespace {
// The least cost of eq. 2.5 (all three rows) on a grid of feasible demands, refined by a finer
// grid around the best coarse point: an upper bound of the true minimum.
double full_grid_minimum(const model::HydroModel& model, const Vector3& ref,
                         const control::DemandLimits& limits) {
  auto cost = [&](const Vector3& demand) { return (ref - model.thrust(demand)).squaredNorm(); };
  const Vector3 lo = limits.lower(), hi = limits.upper();
  constexpr int kCoarse = 40;
  double best = 1e300;
  Vector3 best_demand = Vector3::Zero();
  for (int a = 0; a <= kCoarse; ++a) {
    for (int b = 0; b <= kCoarse; ++b) {
      for (int c = 0; c <= kCoarse; ++c) {
        const Vector3 d(lo.x() + (hi.x() - lo.x()) * a / kCoarse,
                        lo.y() + (hi.y() - lo.y()) * b / kCoarse,
                        lo.z() + (hi.z() - lo.z()) * c / kCoarse);
        const double value = cost(d);
        if (value < best) {
          best = value;
          best_demand = d;
        }
      }
    }
  }
  const Vector3 cell = (hi - lo) / kCoarse;
  const Vector3 centre = best_demand;
  for (int a = -10; a <= 10; ++a) {
    for (int b = -10; b <= 10; ++b) {
      for (int c = -10; c <= 10; ++c) {
        Vector3 d = centre + Vector3(a * cell.x(), b * cell.y(), c * cell.z()) / 10.0;
        d = d.cwiseMax(lo).cwiseMin(hi);
        best = std::min(best, cost(d));
      }
    }
  }
  return best;
}
}  // namespace

TEST(Allocation, FullModeResultIsNoWorseThanAFineGridEvenWhenSeveralDemandsSaturate) {
  // Eq. 2.5 with all three rows and all three demands bounded: the result's cost must not
  // exceed a grid's. The first case was found stuck at the corner (-69.9, 80, 80) (cost
  // 127 123) while (-70, 67, 80) costs 124 681: a demand held on its bound that the others'
  // saturation pulls back inside.
  core::RandomStream random(23, 1);
  const control::DemandLimits near{60.0, 30.0, 60.0, 10.0};
  struct Case {
    model::HydroParams params;
    control::DemandLimits limits;
    Vector3 ref;
  };
  std::vector<Case> cases{
      {model::submerged_stinger_table_2_2(), kBounds, Vector3(-814.7, -367.0, 791.4)}};
  for (const auto& params :
       {model::raised_stinger_table_2_3(), model::submerged_stinger_table_2_2()}) {
    for (const control::DemandLimits& limits : {kBounds, near}) {
      for (int i = 0; i < 25; ++i) {
        cases.push_back({params, limits,
                         Vector3(random.uniform(-2500, 2500), random.uniform(-800, 800),
                                 random.uniform(-1500, 1500))});
      }
    }
  }
  int saturated_two = 0;
  for (const Case& c : cases) {
    const model::HydroModel model(c.params);
    const auto result = control::allocate(model, c.ref, c.limits, AllocationMode::kFull);
    const double cost = (c.ref - model.thrust(result.demand_pct)).squaredNorm();
    EXPECT_LE(cost, full_grid_minimum(model, c.ref, c.limits) * (1.0 + 1e-6) + 1e-9)
        << "ref " << c.ref.transpose() << " demand " << result.demand_pct.transpose();
    const Vector3 lo = c.limits.lower(), hi = c.limits.upper();
    EXPECT_TRUE((result.demand_pct.array() >= lo.array() - 1e-12).all() &&
                (result.demand_pct.array() <= hi.array() + 1e-12).all());
    int on_bound = 0;
    for (int col = 0; col < 3; ++col) {
      if (result.demand_pct[col] >= hi[col] - 1e-9 || result.demand_pct[col] <= lo[col] + 1e-9)
        ++on_bound;
    }
    if (on_bound >= 2) ++saturated_two;
  }
  EXPECT_GT(saturated_two, 10) << "too few cases with two demands on their bounds";
}
