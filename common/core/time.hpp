#pragma once
// Time in the stack: int64 nanoseconds from the stack's clock (DESIGN.md section 6).
// Logic classes take time as input; they never read a clock themselves.
#include <algorithm>
#include <cstdint>

namespace usv::core {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
/// The control loop period: 10 Hz, as /hamjet/thrust_demand on the vessel (thesis 2.4).
inline constexpr TimeNs kControlPeriodNs = kNsPerSecond / 10;

inline constexpr double to_seconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }
inline constexpr TimeNs from_seconds(double t_s) {
  return static_cast<TimeNs>(t_s * 1e9 + (t_s >= 0 ? 0.5 : -0.5));
}

/// dt between two message stamps, clamped to [min_s, max_s] so that a stale or repeated
/// stamp cannot produce a zero or huge integration step.
inline double clamped_dt_s(TimeNs previous_ns, TimeNs current_ns, double min_s = 0.01,
                           double max_s = 0.5) {
  return std::clamp(to_seconds(current_ns - previous_ns), min_s, max_s);
}

}  // namespace usv::core
