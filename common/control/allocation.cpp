#include "control/allocation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "control/cholesky3.hpp"

namespace usv::control {
namespace {

constexpr int kMaxIterations = 40;

double residual_norm(const model::HydroModel& model, const Vector3& demand, const Vector3& ref,
                     const std::array<bool, 3>& rows) {
  const Vector3 r = ref - model.thrust(demand);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (rows[i]) sum += r[i] * r[i];
  }
  return sum;
}

// The step of eq. 2.5 over the free demands s, matching the rows in use: Newton's step on
// |r|^2 / 2, (J_s^T J_s - sum_i r_i grad^2 f_i) step = J_s^T r, with the switched-off rows and
// columns of J zeroed and a unit diagonal standing in for each held demand (whose step is then
// zero): one fixed-size 3 x 3 Cholesky factorisation on the stack. Each f_i of eq. 2.2/2.3 is
// quadratic in its own demand only, so sum_i r_i grad^2 f_i is the diagonal `curvature`. With
// it the iteration converges quadratically where the residual stays non-zero (a demand
// saturated, the rows trading off through the couplings), where the Gauss-Newton step alone
// (curvature zero) gains about a digit per iteration. Where the Newton matrix is not positive
// definite (a large residual against table 2.2's negative k6) the Gauss-Newton step is taken.
// The Jacobian of f is well conditioned (its diagonal k0, k2, k5 terms dominate), so squaring
// its condition number costs nothing that the iteration does not correct anyway. Should a free
// column be (nearly) dependent on the others (not with tables 2.2/2.3, but a vessel file may
// set a gain to zero), the minimum-norm solution of the complete orthogonal decomposition is
// used instead.
Vector3 least_squares_step(const model::Matrix3& jacobian, const Vector3& residual,
                           const Vector3& curvature, const std::array<bool, 3>& rows,
                           const std::array<bool, 3>& free) {
  const Vector3 row_mask(rows[0] ? 1.0 : 0.0, rows[1] ? 1.0 : 0.0, rows[2] ? 1.0 : 0.0);
  const Vector3 free_mask(free[0] ? 1.0 : 0.0, free[1] ? 1.0 : 0.0, free[2] ? 1.0 : 0.0);
  const model::Matrix3 masked = row_mask.asDiagonal() * jacobian * free_mask.asDiagonal();
  const Vector3 masked_residual = row_mask.cwiseProduct(residual);
  const Vector3 gradient = masked.transpose() * masked_residual;
  model::Matrix3 normal = masked.transpose() * masked;
  normal.diagonal() += Vector3::Ones() - free_mask;
  // A pivot that keeps less than 1e-10 of its column's squared norm: a dependent column.
  auto factorises = [](const Cholesky3& cholesky, const model::Matrix3& matrix) {
    return cholesky.ok &&
           !(cholesky.pivots_squared().array() <= 1e-10 * matrix.diagonal().array().abs()).any();
  };
  if (!curvature.isZero()) {
    model::Matrix3 newton = normal;
    newton.diagonal() -= free_mask.cwiseProduct(curvature);
    const Cholesky3 cholesky(newton);
    if (factorises(cholesky, newton)) return cholesky.solve(gradient);
  }
  const Cholesky3 cholesky(normal);
  if (!factorises(cholesky, normal)) {
    return Eigen::CompleteOrthogonalDecomposition<model::Matrix3>(masked).solve(masked_residual);
  }
  return cholesky.solve(gradient);
}

// The step of the linearised, bound-constrained problem: min |J step - r| over the rows in use
// with each demand that sits on a bound either held there (its step zero) or free to move
// inward only. With at most three demands every choice of the held set is tried, and the one
// with the least linearised cost whose free demands on a bound do not point outward is taken:
// the KKT point of the linearised problem. Holding a demand only because the unconstrained
// step pushes it out (one pass at a time) can hold one that the others' saturation would have
// pulled back in, and the iteration then stops at a corner that is not the minimum of eq. 2.5.
// Sets `free` to the demands that move.
Vector3 bounded_step(const model::Matrix3& jacobian, const Vector3& residual,
                     const Vector3& curvature, const Vector3& demand, const Vector3& lower,
                     const Vector3& upper, const std::array<bool, 3>& rows,
                     const std::array<bool, 3>& usable, std::array<bool, 3>& free) {
  std::array<bool, 3> at_upper{}, at_lower{};
  for (int col = 0; col < 3; ++col) {
    at_upper[col] = usable[col] && demand[col] >= upper[col] - 1e-12;
    at_lower[col] = usable[col] && demand[col] <= lower[col] + 1e-12;
  }
  const Vector3 row_mask(rows[0] ? 1.0 : 0.0, rows[1] ? 1.0 : 0.0, rows[2] ? 1.0 : 0.0);
  Vector3 best_step = Vector3::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  std::array<bool, 3> best_free = usable;
  for (int held = 0; held < 8; ++held) {  // fewest held first: ties keep more demands free
    std::array<bool, 3> trial = usable;
    bool valid = true;
    for (int col = 0; col < 3; ++col) {
      if ((held >> col & 1) == 0) continue;
      if (!at_upper[col] && !at_lower[col]) valid = false;  // only a demand on a bound is held
      trial[col] = false;
    }
    if (!valid) continue;
    const Vector3 step = least_squares_step(jacobian, residual, curvature, rows, trial);
    for (int col = 0; col < 3; ++col) {
      if (trial[col] && ((at_upper[col] && step[col] > 0.0) || (at_lower[col] && step[col] < 0.0)))
        valid = false;
    }
    if (!valid) continue;
    if (held == 0) {
      // Nothing held and nothing pushed outward: the unconstrained least-squares step is
      // feasible, and no held set can do better than it.
      free = trial;
      return step;
    }
    const double cost = row_mask.cwiseProduct(jacobian * step - residual).squaredNorm();
    if (cost < best_cost * (1.0 - 1e-12)) {
      best_cost = cost;
      best_step = step;
      best_free = trial;
    }
  }
  free = best_free;
  return best_step;
}

// The root d of k_lin d + k_quad |d| d = target on the branch through zero, where the function
// rises (k_lin > 0): sgn(t) 2|t| / (k_lin + sqrt(k_lin^2 + 4 k_quad |t|)), the quadratic formula
// in the form without cancellation. A negative k_quad (table 2.2's k6) bends the branch over at
// |d| = k_lin / (2 |k_quad|); a target beyond its top has no root there and gives false.
bool invert_odd_quadratic(double k_lin, double k_quad, double target, double& root) {
  const double t = std::abs(target);
  const double discriminant = k_lin * k_lin + 4.0 * k_quad * t;
  if (!(k_lin > 0.0) || discriminant < 0.0) return false;
  const double d = 2.0 * t / (k_lin + std::sqrt(discriminant));
  root = target < 0.0 ? -d : d;
  return true;
}

// The sway and yaw demands that zero the Y and N residuals of eq. 2.5 with the surge demand
// fixed: g(y) + k4 n = Y_ref and h(n) + k8 y = N_ref - k7 x, g and h eq. 2.2's odd quadratics.
// The map's Jacobian [[g', k4], [k8, h']] has positive principal minors wherever g', h' > 0 and
// k4 k8 < g' h' (tables 2.2/2.3: k4 k8 < 0), so the root is unique (Gale-Nikaido) and Newton's
// method, started from the decoupled inverses, converges to it. False when it does not within
// the iterations allowed, or when a Jacobian loses that property on the way.
bool sway_yaw_root(const model::HydroParams& p, double sway_ref, double yaw_ref, double& y,
                   double& n) {
  if (!invert_odd_quadratic(p.k2, p.k3, sway_ref, y) ||
      !invert_odd_quadratic(p.k5, p.k6, yaw_ref, n)) {
    return false;
  }
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double g_slope = p.k2 + 2.0 * p.k3 * std::abs(y);
    const double h_slope = p.k5 + 2.0 * p.k6 * std::abs(n);
    const double det = g_slope * h_slope - p.k4 * p.k8;
    if (!(g_slope > 0.0 && h_slope > 0.0 && det > 0.0)) return false;
    const double ry = sway_ref - (p.k2 * y + p.k3 * std::abs(y) * y + p.k4 * n);
    const double rn = yaw_ref - (p.k5 * n + p.k6 * std::abs(n) * n + p.k8 * y);
    const double dy = (h_slope * ry - p.k4 * rn) / det;
    const double dn = (g_slope * rn - p.k8 * ry) / det;
    y += dy;
    n += dn;
    // Demands are in percent: 1e-10 % is far below anything the jets resolve.
    if (std::abs(dy) < 1e-10 && std::abs(dn) < 1e-10) return true;
  }
  return false;
}

// The allocation (section 2.1.1) in closed form where it has one. Eq. 2.2/2.3 give
// X = k0 x + k1 |x| x (x = k9 x_d for x_d >= 0, else x_d): X depends on x_d alone, so the x_d
// matching X_ref, clamped to its bounds, minimises the X residual whatever the other demands
// are. In surge-yaw mode (y_d = 0) N = k5 n_d + k6 |n_d| n_d + k7 x then gives n_d in closed
// form; in full mode the sway and yaw demands solve the 2 x 2 system of sway_yaw_root. When
// those demands lie within their bounds, the zero Y and N residuals make the result the
// minimiser of eq. 2.5, the point the Gauss-Newton iteration below converges to. Otherwise
// (a demand saturates and the residuals trade off through the couplings) it returns false
// with those demands clamped into their bounds in `demand`, where the iteration starts: the
// couplings (k7, k4, k8) move the minimiser only a little from there, so it needs a few
// iterations where a start at zero needs many. With gains for which f is not monotone it
// returns false and leaves `demand` as it was.
bool closed_form(const model::HydroParams& p, const Vector3& force_ref, const Vector3& lower,
                 const Vector3& upper, AllocationMode mode, Vector3& demand) {
  if (!(p.k1 >= 0.0 && p.k9 > 0.0)) return false;
  double x_scaled = 0.0;
  if (!invert_odd_quadratic(p.k0, p.k1, force_ref.x(), x_scaled)) return false;
  const double x_d = std::clamp(x_scaled >= 0.0 ? x_scaled / p.k9 : x_scaled, lower.x(), upper.x());
  const double x = x_d >= 0.0 ? p.k9 * x_d : x_d;
  const double k7 = x_d >= 0.0 ? p.k7_pos : p.k7_neg;
  double y_d = 0.0, n_d = 0.0;
  if (mode == AllocationMode::kSurgeYaw) {
    if (!invert_odd_quadratic(p.k5, p.k6, force_ref.z() - k7 * x, n_d)) return false;
  } else if (!sway_yaw_root(p, force_ref.y(), force_ref.z() - k7 * x, y_d, n_d)) {
    return false;
  }
  const bool inside = y_d >= lower.y() && y_d <= upper.y() && n_d >= lower.z() && n_d <= upper.z();
  demand = Vector3(x_d, y_d, n_d).cwiseMax(lower).cwiseMin(upper);
  return inside;
}

void mark_saturated(const Vector3& demand, const Vector3& lower, const Vector3& upper,
                    const std::array<bool, 3>& usable, AllocationResult& result) {
  for (int col = 0; col < 3; ++col) {
    if (usable[col] && (demand[col] >= upper[col] - 1e-9 || demand[col] <= lower[col] + 1e-9)) {
      result.saturated = true;
    }
  }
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
  const Vector3 row_mask(rows[0] ? 1.0 : 0.0, rows[1] ? 1.0 : 0.0, rows[2] ? 1.0 : 0.0);

  AllocationResult result;
  Vector3 demand = Vector3::Zero();
  if (closed_form(model.params(), force_ref, lower, upper, mode, demand)) {
    result.demand_pct = demand;
    result.force = model.thrust(demand);
    mark_saturated(demand, lower, upper, usable, result);
    return result;  // iterations 0: no iteration needed
  }
  double cost = residual_norm(model, demand, force_ref, rows);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    result.iterations = iteration + 1;
    const Vector3 residual = force_ref - model.thrust(demand);
    const model::Matrix3 jacobian = model.thrust_jacobian(demand);
    // sum_i r_i grad^2 f_i over the rows in use (see least_squares_step).
    const Vector3 curvature =
        row_mask.cwiseProduct(residual).cwiseProduct(model.thrust_curvature(demand));
    std::array<bool, 3> free = usable;
    const Vector3 step =
        bounded_step(jacobian, residual, curvature, demand, lower, upper, rows, usable, free);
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
    // A step across x_d = 0 passes eq. 2.2's kink (k9 and k7 switch there), where a minimiser
    // of the piecewise-smooth cost can sit and which halving only creeps towards: the point
    // on the step at the kink is a candidate too.
    if (free[0] && demand.x() * (demand.x() + step.x()) < 0.0) {
      Vector3 kink = demand - (demand.x() / step.x()) * step;
      kink.x() = 0.0;
      for (int col = 1; col < 3; ++col) {
        kink[col] = free[col] ? std::clamp(kink[col], lower[col], upper[col]) : demand[col];
      }
      const double kink_cost = residual_norm(model, kink, force_ref, rows);
      if (kink_cost < std::min(candidate_cost, cost)) {
        candidate = kink;
        candidate_cost = kink_cost;
      }
    }
    const double change = (candidate - demand).cwiseAbs().maxCoeff();
    if (candidate_cost > cost) break;
    demand = candidate;
    cost = candidate_cost;
    if (change < 1e-9) break;
  }
  result.demand_pct = demand;
  result.force = model.thrust(demand);
  mark_saturated(demand, lower, upper, usable, result);
  return result;
}

}  // namespace usv::control
