#pragma once
// A symmetric positive definite 3 x 3 system, factorised and solved with every operation
// written out. The allocation (allocation.cpp) factorises about four such matrices per
// iteration of every tick on which a demand saturates. Eigen's LLT on a fixed 3 x 3 matrix runs
// its general unblocked loop with run-time block sizes; this is the same algorithm in the same
// order of operations, so it gives the same factor and the same solution bit for bit
// (tests/control/test_cholesky3.cpp compares them), without that overhead.
#include <cmath>

#include "model/vessel_model.hpp"

namespace usv::control {

/// The Cholesky factor L of A = L L^T (only A's lower triangle is read). `ok` is false when a
/// pivot is not positive (A not positive definite, or a NaN on the way), where Eigen's LLT
/// reports NumericalIssue; solve() is then not to be used.
struct Cholesky3 {
  explicit Cholesky3(const model::Matrix3& a) {
    const double d0 = a(0, 0);
    ok = d0 > 0.0;
    if (!ok) return;
    l00 = std::sqrt(d0);
    l10 = a(1, 0) / l00;
    l20 = a(2, 0) / l00;
    const double d1 = a(1, 1) - l10 * l10;
    ok = d1 > 0.0;
    if (!ok) return;
    l11 = std::sqrt(d1);
    l21 = (a(2, 1) - l20 * l10) / l11;
    const double d2 = a(2, 2) - (l20 * l20 + l21 * l21);
    ok = d2 > 0.0;
    if (!ok) return;
    l22 = std::sqrt(d2);
  }
  /// The squared pivots L_ii^2: what is left of each diagonal entry after the columns before it.
  model::Vector3 pivots_squared() const { return model::Vector3(l00 * l00, l11 * l11, l22 * l22); }
  /// x with A x = b: L y = b forward, then L^T x = y backward.
  model::Vector3 solve(const model::Vector3& b) const {
    const double y0 = b[0] / l00;
    const double y1 = (b[1] - l10 * y0) / l11;
    const double y2 = (b[2] - (l20 * y0 + l21 * y1)) / l22;
    const double x2 = y2 / l22;
    const double x1 = (y1 - l21 * x2) / l11;
    const double x0 = (y0 - (l10 * x1 + l20 * x2)) / l00;
    return model::Vector3(x0, x1, x2);
  }

  bool ok = false;
  double l00 = 0.0, l10 = 0.0, l20 = 0.0, l11 = 0.0, l21 = 0.0, l22 = 0.0;
};

}  // namespace usv::control
