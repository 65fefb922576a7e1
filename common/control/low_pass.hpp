#pragma once
// First-order low-pass filter (thesis section 3.3.4: sway and yaw rate are filtered, surge is
// not, because the filter's damping hurt surge more than its noise did).
#include <cmath>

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
    // Exact discretisation of y' = (x - y) / T for a sample held over dt.
    const double weight = 1.0 - std::exp(-dt_s / time_constant_s_);
    value_ += weight * (sample - value_);
    return value_;
  }
  void reset() { initialised_ = false; }
  double value() const { return value_; }

 private:
  double time_constant_s_;
  double value_ = 0.0;
  bool initialised_ = false;
};

}  // namespace usv::control
