#pragma once
// Waves in the residual (thesis eq. 3.5-3.7, table 3.2). The wave force is a random process,
// so a replay cannot reproduce it; what it leaves in the velocity residual is recognisable:
// the force K_w s / (s^2 + 2 lambda omega_n s + omega_n^2) w through the hull's inertia
// (1 / (M s) at wave frequencies) gives a velocity disturbance
//   v_w(s) = G / (s^2 + 2 lambda omega_n s + omega_n^2) w,   G = K_w / m (I_z in yaw),
// a narrow-band peak at omega_n in every state on top of the white noise of table 3.1.
//
// The workflow (1) detects such a peak in the periodogram of the residual, (2) estimates
// omega_n, lambda and G per state from the peak, and (3) then judges the deterministic
// candidates by the innovations of a steady-state Kalman filter for that wave-plus-noise
// model instead of by the raw residual: the innovations are white with known variance, so
// chi-square and BIC keep their meaning with waves present.
#include <array>
#include <vector>

#include "model/vessel_model.hpp"

namespace usv::simgap {

using model::Vector3;

struct WaveDetection {
  bool detected = false;
  double natural_frequency_rad_s = 0.0;
  double damping = 0.0;
  Vector3 velocity_gain =
      Vector3::Zero();  // G per state from the periodogram [m/s^2 / sqrt(s) ...]
  // The maximum-likelihood fit (Identifier): K_w of eq. 3.5 per NED DOF in the simulator's
  // convention (w_1 of intensity 0.1 s) [N, N, N m], and the standard deviations of
  // ln omega_n, ln lambda, ln K_north, ln K_east, ln K_yaw from the likelihood's curvature.
  Vector3 gain = Vector3::Zero();
  std::array<double, 5> log_std{0.0, 0.0, 0.0, 0.0, 0.0};
  double peak_ratio = 0.0;  // peak of the mean whitened periodogram over the white floor (1)
  std::vector<double> frequency_rad_s;  // the periodogram, for the report
  std::vector<double> mean_power;       // mean over u, v, r of the whitened periodogram
};

struct WaveDetectOptions {
  double min_frequency_rad_s = 0.5;
  double max_frequency_rad_s = 4.0;
  double frequency_step_rad_s = 0.01;
  int smoothing_bins = 15;
  double min_peak_ratio = 4.0;     // peak over the white floor
  double min_contrast_low = 2.0;   // peak over the power at half its frequency
  double min_contrast_high = 3.0;  // peak over the power at twice its frequency
};

/// Looks for the wave peak in a residual (physical units) sampled every period_s.
WaveDetection detect_waves(const std::vector<Vector3>& residual, const Vector3& noise_std,
                           double period_s, const WaveDetectOptions& options = {});

/// Kalman filter of one state's residual under the wave model: the wave force of eq. 3.5
/// (2 states, force K_w sqrt(q) z2) through the hull's first-order response
/// (v_w' = F / M - v_w / tau: no wave power at DC), the drift of eq. 3.6 (a random-walk force
/// d through the same response: v_d' = d / M - v_d / tau; d starts at zero, as the
/// simulator's) and the white measurement noise. The hull (M and tau) is that of the Stinger
/// state of each sample (tables 2.2 / 2.3: I_z more than doubles submerged), so one K_w
/// explains the whole log. The gains depend only on the model and the Stinger sequence, so
/// they are computed once; whiten() then turns a residual series into whitened innovations.
struct WaveChannel {
  double natural_frequency_rad_s = 1.4;
  double damping = 0.1;
  double force_gain = 0.0;                  // K_w sqrt(q) [N / sqrt(s)] (N m in yaw)
  double drift_intensity = 0.0;             // of w_2 in eq. 3.6 [N^2/s] (N^2 m^2/s in yaw)
  std::array<double, 2> inertia{1.0, 1.0};  // M of this state, raised / submerged
  std::array<double, 2> time_constant_s{30.0, 30.0};  // hull response tau = M / D, low speed
  double noise_std = 0.01;
};

class WaveInnovationFilter {
 public:
  WaveInnovationFilter() = default;
  /// `submerged[i]` is the Stinger state over the period after residual sample i.
  WaveInnovationFilter(const WaveChannel& channel, double period_s,
                       const std::vector<char>& submerged);
  /// Whitened innovations of `residual` (each divided by its innovation std).
  void whiten(const std::vector<double>& residual, std::vector<double>& out) const;
  /// Sum over the samples of ln(S_k / noise_std^2): the likelihood's log-determinant term
  /// relative to white noise alone.
  double log_det_ratio() const { return log_det_ratio_; }

 private:
  std::array<std::array<std::array<double, 5>, 5>, 2> phi_{};  // per Stinger state
  std::vector<char> mode_;                                     // per residual sample
  std::vector<std::array<double, 5>> gain_;                    // per sample
  std::vector<double> inverse_std_;                            // 1 / sqrt(S_k)
  double log_det_ratio_ = 0.0;
};

/// The intensity of w_1 in the simulator's convention (unit variance at a 0.1 s step).
inline constexpr double kWaveWhiteIntensity_s = 0.1;
/// K_w of eq. 3.5 from the velocity gain G in the simulator's convention:
/// K_w = G * mass / sqrt(0.1).
double wave_force_gain(double velocity_gain, double mass);

}  // namespace usv::simgap
