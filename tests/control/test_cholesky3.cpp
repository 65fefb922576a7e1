#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "control/cholesky3.hpp"
#include "core/random.hpp"

namespace {

using usv::control::Cholesky3;
using usv::model::Matrix3;
using usv::model::Vector3;

// A random symmetric positive definite matrix J^T J + shift I, as the allocation's normal
// matrices are, with some columns of J zeroed and a unit diagonal for them (a held demand).
Matrix3 random_normal_matrix(usv::core::RandomStream& random, int held_mask) {
  Matrix3 jacobian;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) jacobian(i, j) = random.uniform(-50.0, 50.0);
  }
  for (int col = 0; col < 3; ++col) {
    if (held_mask >> col & 1) jacobian.col(col).setZero();
  }
  Matrix3 normal = jacobian.transpose() * jacobian;
  for (int col = 0; col < 3; ++col) {
    if (held_mask >> col & 1) normal(col, col) += 1.0;
  }
  normal.diagonal().array() += random.uniform(0.0, 1e-3);
  return normal;
}

// Bit for bit with the project's flags. A build that lets the compiler fuse multiply-adds
// (-mfma) may fuse them differently in the two, so there they agree to rounding only.
#if defined(__FMA__)
constexpr double kUlps = 64.0;
#else
constexpr double kUlps = 0.0;
#endif
void expect_same(double value, double reference) {
  EXPECT_LE(std::abs(value - reference),
            kUlps * std::numeric_limits<double>::epsilon() * std::abs(reference))
      << value << " against " << reference;
}

TEST(Cholesky3, GivesEigensFactorAndSolutionBitForBit) {
  usv::core::RandomStream random(7, 0);
  for (int trial = 0; trial < 20000; ++trial) {
    const Matrix3 a = random_normal_matrix(random, trial % 8);
    const Vector3 b(random.uniform(-1e3, 1e3), random.uniform(-1e3, 1e3),
                    random.uniform(-1e3, 1e3));
    const Eigen::LLT<Matrix3> reference(a);
    ASSERT_EQ(reference.info(), Eigen::Success) << a;
    const Cholesky3 written_out(a);
    ASSERT_TRUE(written_out.ok) << a;
    const Matrix3 l = reference.matrixL();
    expect_same(written_out.l00, l(0, 0));
    expect_same(written_out.l10, l(1, 0));
    expect_same(written_out.l20, l(2, 0));
    expect_same(written_out.l11, l(1, 1));
    expect_same(written_out.l21, l(2, 1));
    expect_same(written_out.l22, l(2, 2));
    const Vector3 x = written_out.solve(b);
    const Vector3 x_reference = reference.solve(b);
    for (int i = 0; i < 3; ++i) expect_same(x[i], x_reference[i]);
    if (::testing::Test::HasFailure())
      FAIL() << "trial " << trial << "\n" << a << "\nb " << b.transpose();
    EXPECT_LT((a * x - b).norm(), 1e-9 * (a.norm() * x.norm() + b.norm()));
  }
}

TEST(Cholesky3, ReportsAMatrixThatIsNotPositiveDefinite) {
  Matrix3 indefinite;
  indefinite << 4.0, 2.0, 0.0,  //
      2.0, 1.0, 0.0,            // second pivot 1 - 2^2/4 = 0
      0.0, 0.0, 3.0;
  EXPECT_FALSE(Cholesky3(indefinite).ok);
  EXPECT_NE(Eigen::LLT<Matrix3>(indefinite).info(), Eigen::Success);

  Matrix3 negative_last = Matrix3::Identity();
  negative_last(2, 2) = -1.0;
  EXPECT_FALSE(Cholesky3(negative_last).ok);

  Matrix3 not_finite = Matrix3::Identity();
  not_finite(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Cholesky3(not_finite).ok);
}

}  // namespace
