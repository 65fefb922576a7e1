#include "control/allocation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace usv::control {
namespace {

constexpr int kMaxIterations = 40;

// The least-squares step of eq. 2.5 is solved on 3 x 3 systems whose switched-off rows and
// columns are zero, with fixed sizes: the storage stays on the stack (no allocation per tick)
// and the results are those of the dynamic-size MatrixXd solve, bit for bit.
using SmallMatrix = Eigen::Matrix3d;
using SmallVector = Eigen::Vector3d;
using SmallDecomposition = Eigen::CompleteOrthogonalDecomposition<SmallMatrix>;

double residual_norm(const model::HydroModel& model, const Vector3& demand, const Vector3& ref,
                     const std::array<bool, 3>& rows) {
  const Vector3 r = ref - model.thrust(demand);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (rows[i]) sum += r[i] * r[i];
  }
  return sum;
}

}  // namespace

AllocationResult allocate(const model::HydroModel& model, const Vector3& force_ref,
                          const DemandLimits& limits, AllocationMode mode) {
  const Vector3 upper = limits.upper();
  const Vector3 lower = limits.lower();
  // Rows of eq. 2.5 that are matched and demands that are free.
  const std::array<bool, 3> rows = mode == AllocationMode::kFull
                                       ? std::array<bool, 3>{true, true, true}
                                       : std::array<bool, 3>{true, false, true};
  std::array<bool, 3> usable = rows;

  AllocationResult result;
  Vector3 demand = Vector3::Zero();
  double cost = residual_norm(model, demand, force_ref, rows);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    result.iterations = iteration + 1;
    const Vector3 residual = force_ref - model.thrust(demand);
    const model::Matrix3 jacobian = model.thrust_jacobian(demand);
    // Active set: demands on a bound whose unconstrained step would push them further out.
    std::array<bool, 3> free = usable;
    Vector3 step = Vector3::Zero();
    SmallDecomposition decomposition;
    for (int pass = 0; pass < 3; ++pass) {
      SmallMatrix j;
      j.setZero();
      SmallVector r;
      r.setZero();
      for (int row = 0; row < 3; ++row) {
        if (!rows[row]) continue;
        r[row] = residual[row];
        for (int col = 0; col < 3; ++col) {
          if (free[col]) j(row, col) = jacobian(row, col);
        }
      }
      const SmallVector solved = decomposition.compute(j).solve(r);
      step = Vector3(solved[0], solved[1], solved[2]);
      bool changed = false;
      for (int col = 0; col < 3; ++col) {
        if (!free[col]) continue;
        const bool at_upper = demand[col] >= upper[col] - 1e-12 && step[col] > 0.0;
        const bool at_lower = demand[col] <= lower[col] + 1e-12 && step[col] < 0.0;
        if (at_upper || at_lower) {
          free[col] = false;
          changed = true;
        }
      }
      if (!changed) break;
    }
    // Damped step: halve until the cost does not grow (f has kinks at x_d = 0).
    Vector3 candidate = demand;
    double candidate_cost = cost;
    double scale = 1.0;
    for (int halving = 0; halving < 12; ++halving) {
      candidate = demand + scale * step;
      for (int col = 0; col < 3; ++col) {
        candidate[col] =
            free[col] ? std::clamp(candidate[col], lower[col], upper[col]) : demand[col];
      }
      candidate_cost = residual_norm(model, candidate, force_ref, rows);
      if (candidate_cost <= cost) break;
      scale *= 0.5;
    }
    const double change = (candidate - demand).cwiseAbs().maxCoeff();
    if (candidate_cost > cost) break;
    demand = candidate;
    cost = candidate_cost;
    if (change < 1e-9) break;
  }
  result.demand_pct = demand;
  result.force = model.thrust(demand);
  for (int col = 0; col < 3; ++col) {
    if (usable[col] && (demand[col] >= upper[col] - 1e-9 || demand[col] <= lower[col] + 1e-9)) {
      result.saturated = true;
    }
  }
  return result;
}

}  // namespace usv::control
