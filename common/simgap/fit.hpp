#pragma once
// Bounded Levenberg-Marquardt for weighted non-linear least squares (thesis appendix A uses
// NLLS to identify the model; here it also fits the effects' parameters). The residual
// function returns whitened residuals (divided by their standard deviation), so the sum of
// squares is a chi-square and (J^T J)^-1 is the parameter covariance.
#include <functional>
#include <vector>

namespace usv::simgap {

struct FitProblem {
  /// Whitened residuals at the parameters; the size must not change between calls.
  std::function<void(const std::vector<double>& params, std::vector<double>& residuals)> residuals;
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<double> step;  // finite-difference step per parameter
};

struct FitOptions {
  int max_iterations = 30;
  double relative_tolerance = 1e-6;  // stop when chi-square improves less than this, relatively
  double initial_damping = 1e-3;
};

struct FitResult {
  std::vector<double> params;
  double chi2 = 0.0;
  std::size_t residual_count = 0;
  /// Covariance of the parameters, (J^T J)^-1, inflated by chi2/dof when that exceeds 1.
  std::vector<std::vector<double>> covariance;
  int iterations = 0;
  int evaluations = 0;
};

double sum_of_squares(const std::vector<double>& residuals);

FitResult levenberg_marquardt(const FitProblem& problem, std::vector<double> start,
                              const FitOptions& options = {});

}  // namespace usv::simgap
