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
  Vector3 velocity_gain = Vector3::Zero();  // G per state [m/s^2 / sqrt(s) ...]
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
/// (2 states) through the hull's first-order response (1 state: no wave power at DC), the
/// drift of eq. 3.6 (a random-walk force d through the hull's first-order
/// response: v_d' = -v_d / tau + d / M; d starts at zero, as the simulator's) and the white
/// measurement noise. The gains depend only on the model, so they are computed once for the
/// log's length; whiten() then turns a residual series into whitened innovations.
struct WaveChannel {
  double natural_frequency_rad_s = 1.4;
  double damping = 0.1;
  double velocity_gain = 0.0;     // G
  double drift_intensity = 0.0;   // of w_2 in eq. 3.6 [N^2/s] (N^2 m^2/s in yaw)
  double inertia = 1.0;           // M of this state (m, or I_z in yaw)
  double time_constant_s = 30.0;  // hull response tau = M / D at low speed
  double noise_std = 0.01;
};

class WaveInnovationFilter {
 public:
  WaveInnovationFilter() = default;
  WaveInnovationFilter(const WaveChannel& channel, double period_s, std::size_t samples);
  /// Whitened innovations of `residual` (each divided by its innovation std).
  void whiten(const std::vector<double>& residual, std::vector<double>& out) const;
  /// Sum over the samples of ln(S_k / noise_std^2): the likelihood's log-determinant term
  /// relative to white noise alone.
  double log_det_ratio() const { return log_det_ratio_; }

 private:
  double phi_[5][5] = {};
  std::vector<std::array<double, 5>> gain_;  // per sample
  std::vector<double> inverse_std_;          // 1 / sqrt(S_k)
  double log_det_ratio_ = 0.0;
};

/// K_w of eq. 3.5 from the velocity gain G, in the simulator's convention (w_1 of unit
/// variance at a 0.1 s step, i.e. intensity 0.1 s): K_w = G * mass / sqrt(0.1).
double wave_force_gain(double velocity_gain, double mass);

}  // namespace usv::simgap
