#include "simgap/waves.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace usv::simgap {

namespace {
// Periodogram |sum x_k e^{-i w k T}|^2 / N at one frequency (Goertzel recursion).
double periodogram(const std::vector<double>& x, double omega, double period_s) {
  const double w = omega * period_s;
  const double coefficient = 2.0 * std::cos(w);
  double s1 = 0.0, s2 = 0.0;
  for (double value : x) {
    const double s0 = value + coefficient * s1 - s2;
    s2 = s1;
    s1 = s0;
  }
  const double power = s1 * s1 + s2 * s2 - coefficient * s1 * s2;
  return power / static_cast<double>(x.size());
}
}  // namespace

WaveDetection detect_waves(const std::vector<Vector3>& residual, const Vector3& noise_std,
                           double period_s, const WaveDetectOptions& o) {
  WaveDetection d;
  const std::size_t n = residual.size();
  if (n < 200) return d;
  std::array<std::vector<double>, 3> series;
  for (int j = 0; j < 3; ++j) {
    series[j].resize(n);
    double mean = 0.0;
    for (std::size_t k = 0; k < n; ++k) mean += residual[k][j];
    mean /= static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) series[j][k] = (residual[k][j] - mean) / noise_std[j];
  }
  std::array<std::vector<double>, 3> power;
  for (double w = o.min_frequency_rad_s; w <= o.max_frequency_rad_s + 1e-9;
       w += o.frequency_step_rad_s) {
    d.frequency_rad_s.push_back(w);
    for (int j = 0; j < 3; ++j) power[j].push_back(periodogram(series[j], w, period_s));
  }
  const std::size_t m = d.frequency_rad_s.size();
  auto smooth = [&](const std::vector<double>& p) {
    std::vector<double> out(m, 0.0);
    const int half = o.smoothing_bins / 2;
    for (std::size_t i = 0; i < m; ++i) {
      double s = 0.0;
      int count = 0;
      for (int k = -half; k <= half; ++k) {
        const long index = static_cast<long>(i) + k;
        if (index < 0 || index >= static_cast<long>(m)) continue;
        s += p[static_cast<std::size_t>(index)];
        ++count;
      }
      out[i] = s / count;
    }
    return out;
  };
  std::array<std::vector<double>, 3> smoothed;
  for (int j = 0; j < 3; ++j) smoothed[j] = smooth(power[j]);
  d.mean_power.assign(m, 0.0);
  for (std::size_t i = 0; i < m; ++i)
    d.mean_power[i] = (smoothed[0][i] + smoothed[1][i] + smoothed[2][i]) / 3.0;
  const auto peak_it = std::max_element(d.mean_power.begin(), d.mean_power.end());
  const std::size_t peak = static_cast<std::size_t>(peak_it - d.mean_power.begin());
  const double omega = d.frequency_rad_s[peak];
  auto power_at = [&](double w) {
    if (w <= d.frequency_rad_s.front()) {
      // Below the grid: compute directly (mean of the three states, smoothed by neighbours).
      double s = 0.0;
      for (int j = 0; j < 3; ++j)
        for (int k = -2; k <= 2; ++k)
          s += periodogram(series[j], w + k * o.frequency_step_rad_s, period_s);
      return s / 15.0;
    }
    const auto index = static_cast<std::size_t>(
        std::min<double>(static_cast<double>(m - 1),
                         std::round((w - d.frequency_rad_s.front()) / o.frequency_step_rad_s)));
    return d.mean_power[index];
  };
  d.peak_ratio = *peak_it;
  const double contrast_low = *peak_it / std::max(power_at(0.5 * omega), 1e-12);
  const double contrast_high =
      *peak_it / std::max(power_at(std::min(2.0 * omega, o.max_frequency_rad_s)), 1e-12);
  d.detected = peak > 0 && peak + 1 < m && *peak_it >= o.min_peak_ratio &&
               contrast_low >= o.min_contrast_low && contrast_high >= o.min_contrast_high;
  if (!d.detected) return d;
  d.natural_frequency_rad_s = omega;
  // Damping from the half-power width of the peak (above the white floor of 1).
  const double half = 1.0 + 0.5 * (*peak_it - 1.0);
  std::size_t lo = peak, hi = peak;
  while (lo > 0 && d.mean_power[lo] > half) --lo;
  while (hi + 1 < m && d.mean_power[hi] > half) ++hi;
  // The smoothing widens the peak by about its own width: take it off.
  const double width =
      std::max((hi - lo) * o.frequency_step_rad_s - (o.smoothing_bins - 1) * o.frequency_step_rad_s,
               2.0 * o.frequency_step_rad_s);
  d.damping = std::clamp(width / (2.0 * omega), 0.02, 0.5);
  // Velocity gain per state from the band power: the whitened periodogram over the white
  // floor integrates (over the band) to the wave velocity variance / sigma^2; the process
  // G / (s^2 + 2 lambda w s + w^2) driven by unit white noise has variance G^2 / (4 lambda w^3).
  for (int j = 0; j < 3; ++j) {
    double excess = 0.0;
    for (std::size_t i = 0; i < m; ++i) excess += std::max(0.0, power[j][i] - 1.0);
    // Periodogram ordinates integrate to the variance as sum * d(omega) * T / pi.
    const double variance = excess * o.frequency_step_rad_s * period_s / 3.14159265358979323846 *
                            noise_std[j] * noise_std[j];
    d.velocity_gain[j] =
        std::sqrt(std::max(0.0, variance) * 4.0 * d.damping * omega * omega * omega);
  }
  return d;
}

WaveInnovationFilter::WaveInnovationFilter(const WaveChannel& c, double period_s,
                                           const std::vector<char>& submerged)
    : mode_(submerged) {
  // x = [z1, z2, v_w, v_d, d]: z1'' + 2 lambda w z1' + w^2 z1 = w_1 (eq. 3.5: the force is
  // K z2, h(s) = K s / (...)), through the hull: v_w' = K z2 / M - v_w / tau; the drift force
  // d' = w_2 (eq. 3.6) through the hull: v_d' = d / M - v_d / tau. Measured: v_w + v_d + noise.
  using Matrix5 = Eigen::Matrix<double, 5, 5>;
  using Vector5 = Eigen::Matrix<double, 5, 1>;
  const double w = c.natural_frequency_rad_s;
  std::array<Matrix5, 2> phi;
  std::array<Matrix5, 2> q;
  for (std::size_t m = 0; m < 2; ++m) {
    Matrix5 a = Matrix5::Zero();
    a(0, 1) = 1.0;
    a(1, 0) = -w * w;
    a(1, 1) = -2.0 * c.damping * w;
    a(2, 1) = c.force_gain / c.inertia[m];
    a(2, 2) = -1.0 / c.time_constant_s[m];
    a(3, 3) = -1.0 / c.time_constant_s[m];
    a(3, 4) = 1.0 / c.inertia[m];
    Matrix5 qc = Matrix5::Zero();
    qc(1, 1) = 1.0;
    qc(4, 4) = c.drift_intensity;
    // Discretise on fine steps: Phi = (I + A h)^n, Q accumulated.
    const int sub = 50;
    const double h = period_s / sub;
    const Matrix5 step = Matrix5::Identity() + a * h;
    phi[m].setIdentity();
    q[m].setZero();
    for (int i = 0; i < sub; ++i) {
      phi[m] = step * phi[m];
      q[m] = step * q[m] * step.transpose() + qc * h;
    }
    for (int r = 0; r < 5; ++r)
      for (int col = 0; col < 5; ++col)
        phi_[m][static_cast<std::size_t>(r)][static_cast<std::size_t>(col)] = phi[m](r, col);
  }
  const std::size_t samples = mode_.size();
  const std::size_t first = samples > 0 && mode_[0] ? 1 : 0;
  // Initial covariance: the wave states stationary (discrete Lyapunov by doubling,
  // P = sum_k Phi^k Q Phi^k^T in 2^25 terms) for the first Stinger state, the drift zero (it
  // starts at zero).
  Matrix5 q_wave = q[first];
  q_wave.block<2, 5>(3, 0).setZero();
  q_wave.block<5, 2>(0, 3).setZero();
  Matrix5 p = q_wave;
  Matrix5 power = phi[first];
  for (int i = 0; i < 25; ++i) {
    p += power * p * power.transpose();
    power = power * power;
  }
  const Vector5 hvec = (Vector5() << 0.0, 0.0, 1.0, 1.0, 0.0).finished();
  const double rv = c.noise_std * c.noise_std;
  gain_.resize(samples);
  inverse_std_.resize(samples);
  log_det_ratio_ = 0.0;
  double previous_s = 0.0;
  std::size_t since_switch = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t m = mode_[k] ? 1 : 0;
    if (k > 0 && mode_[k] != mode_[k - 1]) since_switch = 0;
    const double s = hvec.dot(p * hvec) + rv;
    const Vector5 kk = p * hvec / s;
    for (int i = 0; i < 5; ++i) gain_[k][static_cast<std::size_t>(i)] = kk(i);
    inverse_std_[k] = 1.0 / std::sqrt(s);
    log_det_ratio_ += std::log(s / rv);
    ++since_switch;
    // Once the filter has settled in this Stinger state, the gains stay until it changes.
    if (since_switch > 50 && std::abs(s - previous_s) < 1e-12 * s) {
      std::size_t end = k + 1;
      while (end < samples && mode_[end] == mode_[k]) ++end;
      // The period after the last sample of the run leads into the next state: keep the
      // recursion going from there (the prediction below uses this sample's state).
      for (std::size_t rest = k + 1; rest + 1 < end; ++rest) {
        gain_[rest] = gain_[k];
        inverse_std_[rest] = inverse_std_[k];
        log_det_ratio_ += std::log(s / rv);
      }
      if (end - 1 > k) {
        k = end - 2;  // the loop's ++k lands on the run's last sample, computed in full
        previous_s = s;
        continue;
      }
    }
    previous_s = s;
    const Matrix5 posterior = (Matrix5::Identity() - kk * hvec.transpose()) * p;
    p = phi[m] * posterior * phi[m].transpose() + q[m];
  }
}

void WaveInnovationFilter::whiten(const std::vector<double>& residual,
                                  std::vector<double>& out) const {
  out.resize(residual.size());
  double x[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // prior estimate
  const std::size_t n = std::min(residual.size(), gain_.size());
  for (std::size_t k = 0; k < n; ++k) {
    const double innovation = residual[k] - x[2] - x[3];
    out[k] = innovation * inverse_std_[k];
    double post[5];
    for (int i = 0; i < 5; ++i) post[i] = x[i] + gain_[k][static_cast<std::size_t>(i)] * innovation;
    const auto& phi = phi_[mode_[k] ? 1 : 0];
    for (std::size_t r = 0; r < 5; ++r) {
      double sum = 0.0;
      for (std::size_t col = 0; col < 5; ++col) sum += phi[r][col] * post[col];
      x[r] = sum;
    }
  }
}

double wave_force_gain(double velocity_gain, double mass) {
  return velocity_gain * mass / std::sqrt(kWaveWhiteIntensity_s);
}

}  // namespace usv::simgap
