#pragma once
// Angle helpers. The one smallest-signed-angle function of the project (DESIGN.md section 6):
// every heading error and every wrapped heading goes through ssa().
#include <cmath>
#include <limits>

namespace usv::core {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double deg2rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad2deg(double rad) { return rad * 180.0 / kPi; }

/// Smallest signed angle: maps any angle [rad] to [-pi, pi) (thesis section 2.5.3, "ssa").
inline double ssa(double angle_rad) {
  // Most angles are wrapped already (a heading after one step's turn): no fmod, no rounding.
  if (angle_rad >= -kPi && angle_rad < kPi) return angle_rad;
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

/// The sine and cosine of one angle.
struct SinCos {
  double sin;
  double cos;
};
inline SinCos sincos(double angle_rad) { return {std::sin(angle_rad), std::cos(angle_rad)}; }

/// sin and cos of (angle + delta) from those of the angle, by the angle-sum rule. For the
/// small turns of one integration step (|delta| <= 0.05 rad) sin(delta) and cos(delta) come
/// from their Taylor series, whose remainder (< 1e-17) is below the rounding of a double: the
/// result agrees with std::sin / std::cos of (angle + delta) to a few ulp, at a fraction of
/// their cost. Larger deltas use std::sin / std::cos.
inline SinCos sincos_add(const SinCos& angle, double delta_rad) {
  double sin_delta = 0.0, cos_delta = 1.0;
  if (std::abs(delta_rad) <= 0.05) {
    const double d2 = delta_rad * delta_rad;
    sin_delta = delta_rad * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040))));
    cos_delta = 1.0 + d2 * (-1.0 / 2 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320))));
  } else {
    sin_delta = std::sin(delta_rad);
    cos_delta = std::cos(delta_rad);
  }
  return {angle.sin * cos_delta + angle.cos * sin_delta,
          angle.cos * cos_delta - angle.sin * sin_delta};
}

/// The sine and cosine of the last angle asked for, computed again only for another angle: for
/// a state read several times per step (the simulator's heading serves the Stinger tip, the
/// contact check and the next physics step). Bit for bit the values of sincos().
class SinCosMemo {
 public:
  SinCos of(double angle_rad) {
    if (!(angle_rad == angle_rad_)) {  // also true before the first call (NaN)
      angle_rad_ = angle_rad;
      value_ = sincos(angle_rad);
    }
    return value_;
  }

 private:
  double angle_rad_ = std::numeric_limits<double>::quiet_NaN();
  SinCos value_{0.0, 1.0};
};

}  // namespace usv::core
