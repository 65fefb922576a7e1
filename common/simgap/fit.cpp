#include "simgap/fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace usv::simgap {

double sum_of_squares(const std::vector<double>& r) {
  double sum = 0.0;
  for (double value : r) sum += value * value;
  return sum;
}

namespace {
void clamp_into(std::vector<double>& p, const FitProblem& problem) {
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = std::clamp(p[i], problem.lower[i], problem.upper[i]);
}
}  // namespace

FitResult levenberg_marquardt(const FitProblem& problem, std::vector<double> p,
                              const FitOptions& options) {
  const std::size_t np = p.size();
  clamp_into(p, problem);
  FitResult result;
  std::vector<double> r;
  problem.residuals(p, r);
  ++result.evaluations;
  double chi2 = sum_of_squares(r);
  const std::size_t nr = r.size();
  Eigen::MatrixXd jacobian(nr, np);
  std::vector<double> r_step;
  double damping = options.initial_damping;
  Eigen::MatrixXd jtj(np, np);

  auto compute_jacobian = [&]() {
    for (std::size_t j = 0; j < np; ++j) {
      std::vector<double> q = p;
      double h = problem.step[j];
      // Step inward at an upper bound so the difference stays inside the box.
      if (q[j] + h > problem.upper[j]) h = -h;
      q[j] += h;
      problem.residuals(q, r_step);
      ++result.evaluations;
      for (std::size_t i = 0; i < nr; ++i) jacobian(i, j) = (r_step[i] - r[i]) / h;
    }
    jtj = jacobian.transpose() * jacobian;
  };

  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    result.iterations = iteration + 1;
    compute_jacobian();
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(nr));
    const Eigen::VectorXd gradient = jacobian.transpose() * rv;
    bool improved = false;
    for (int attempt = 0; attempt < 12; ++attempt) {
      Eigen::MatrixXd a = jtj;
      for (std::size_t j = 0; j < np; ++j) a(j, j) += damping * std::max(jtj(j, j), 1e-12);
      const Eigen::VectorXd delta = a.ldlt().solve(-gradient);
      std::vector<double> q = p;
      for (std::size_t j = 0; j < np; ++j) q[j] += delta(static_cast<Eigen::Index>(j));
      clamp_into(q, problem);
      std::vector<double> rq;
      problem.residuals(q, rq);
      ++result.evaluations;
      const double chi2_q = sum_of_squares(rq);
      if (chi2_q < chi2) {
        const double gain = (chi2 - chi2_q) / std::max(chi2, 1e-300);
        p = q;
        r = rq;
        chi2 = chi2_q;
        damping = std::max(damping * 0.3, 1e-9);
        improved = true;
        if (gain < options.relative_tolerance) iteration = options.max_iterations;  // converged
        break;
      }
      damping *= 10.0;
    }
    if (!improved) break;
  }
  compute_jacobian();
  result.params = p;
  result.chi2 = chi2;
  result.residual_count = nr;
  const double dof = std::max<double>(1.0, static_cast<double>(nr) - static_cast<double>(np));
  const double inflation = std::max(1.0, chi2 / dof);
  Eigen::MatrixXd regularised = jtj;
  for (std::size_t j = 0; j < np; ++j) regularised(j, j) += 1e-12 * std::max(jtj(j, j), 1.0);
  const Eigen::MatrixXd cov = regularised.inverse() * inflation;
  result.covariance.assign(np, std::vector<double>(np, 0.0));
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = 0; j < np; ++j) result.covariance[i][j] = cov(i, j);
  return result;
}

}  // namespace usv::simgap
