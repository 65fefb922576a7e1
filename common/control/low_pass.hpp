#pragma once
// First-order low-pass filter (thesis section 3.3.4: sway and yaw rate are filtered, surge is
// not, because the filter's damping hurt surge more than its noise did).
#include <cmath>
#include <limits>

namespace usv::control {

class LowPassFilter {
 public:
  explicit LowPassFilter(double time_constant_s = 0.3) : time_constant_s_(time_constant_s) {}
  /// Filters one sample taken dt_s after the previous one; the first sample passes through.
  double filter(double sample, double dt_s) {
    if (!initialised_ || time_constant_s_ <= 0.0) {
      value_ = sample;
      initialised_ = true;
      return value_;
    }
    // Exact discretisation of y' = (x - y) / T for a sample held over dt. Samples come at a
    // steady period, so the weight is computed again only when dt changes.
    if (!(dt_s == weight_dt_s_)) {
      weight_dt_s_ = dt_s;
      weight_ = 1.0 - std::exp(-dt_s / time_constant_s_);
    }
    value_ += weight_ * (sample - value_);
    return value_;
  }
  void reset() { initialised_ = false; }
  double value() const { return value_; }

 private:
  double time_constant_s_;
  double value_ = 0.0;
  bool initialised_ = false;
  double weight_dt_s_ = std::numeric_limits<double>::quiet_NaN();  // the dt weight_ is for
  double weight_ = 0.0;
};

}  // namespace usv::control

namespace usv::control {

/// Second-order notch (s^2 + 2 zeta_z w s + w^2) / (s^2 + 2 zeta_p w s + w^2), discretised by
/// the bilinear transform with pre-warping at w for a fixed sample period. A wave filter in
/// the sense of Fossen: it takes the narrow-band first-order wave motion (table 3.2 puts the
/// spectrum at omega_n = 1.4 rad/s) out of the yaw rate the heading D term acts on, so the
/// controller does not spend its small submerged-Stinger yaw authority chasing waves.
class NotchFilter {
 public:
  NotchFilter() = default;
  NotchFilter(double omega_rad_s, double zeta_zero, double zeta_pole, double period_s) {
    const double warped = 2.0 / period_s * std::tan(omega_rad_s * period_s / 2.0);
    const double k = warped / std::tan(omega_rad_s * period_s / 2.0);  // 2 / T pre-warped
    const double w2 = omega_rad_s * omega_rad_s;
    const double a0 = k * k + 2.0 * zeta_pole * omega_rad_s * k + w2;
    b0_ = (k * k + 2.0 * zeta_zero * omega_rad_s * k + w2) / a0;
    b1_ = (2.0 * w2 - 2.0 * k * k) / a0;
    b2_ = (k * k - 2.0 * zeta_zero * omega_rad_s * k + w2) / a0;
    a1_ = (2.0 * w2 - 2.0 * k * k) / a0;
    a2_ = (k * k - 2.0 * zeta_pole * omega_rad_s * k + w2) / a0;
  }
  double filter(double x) {
    if (!initialised_) {
      // Start at steady state on the first sample (DC gain 1).
      x1_ = x2_ = x;
      y1_ = y2_ = x;
      initialised_ = true;
    }
    const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
    x2_ = x1_;
    x1_ = x;
    y2_ = y1_;
    y1_ = y;
    return y;
  }
  void reset() { initialised_ = false; }

 private:
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool initialised_ = false;
};

}  // namespace usv::control
