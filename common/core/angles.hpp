#pragma once
// Angle helpers. The one smallest-signed-angle function of the project (DESIGN.md section 6):
// every heading error and every wrapped heading goes through ssa().
#include <cmath>

namespace usv::core {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double deg2rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad2deg(double rad) { return rad * 180.0 / kPi; }

/// Smallest signed angle: maps any angle [rad] to [-pi, pi) (thesis section 2.5.3, "ssa").
inline double ssa(double angle_rad) {
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

}  // namespace usv::core
