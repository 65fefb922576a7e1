#include "sim/jets.hpp"

#include <algorithm>
#include <cmath>

namespace usv::sim {

namespace {
// Sections 2.1.2 and 3.2.1 (figures 3.6-3.8).
const AxisRanges kRanges[3] = {
    {-60.0, 60.0, {false, 0.0, 0.0}, {true, -60.0, 70.0}},    // surge
    {-30.0, 30.0, {true, -30.0, 40.0}, {true, -30.0, 40.0}},  // sway
    {-50.0, 50.0, {true, -50.0, 50.0}, {false, 0.0, 0.0}},    // yaw
};

bool overlaps(const InputRange& range, double lo, double hi) {
  return range.moves && std::max(lo, range.lo) < std::min(hi, range.hi);
}

// Maps a demand inside [lo, hi] (lo < 0 < hi) piecewise linearly to [-100, 100], 0 to 0.
double input_position(double demand_pct, const InputRange& range) {
  if (!range.moves) return 0.0;
  if (demand_pct >= 0.0) return 100.0 * std::min(demand_pct, range.hi) / range.hi;
  return 100.0 * std::max(demand_pct, range.lo) / -range.lo;
}

// Throttle above idle from one axis: 0 inside the idle range, 1 at +-100 %.
double axis_throttle(double demand_pct, const AxisRanges& ranges) {
  if (demand_pct > ranges.rpm_idle_hi) {
    return (std::min(demand_pct, 100.0) - ranges.rpm_idle_hi) / (100.0 - ranges.rpm_idle_hi);
  }
  if (demand_pct < ranges.rpm_idle_lo) {
    return (ranges.rpm_idle_lo - std::max(demand_pct, -100.0)) / (100.0 + ranges.rpm_idle_lo);
  }
  return 0.0;
}
}  // namespace

void declare(config::Schema& s, JetParams& p) {
  s.number("idle_rpm", p.idle_rpm, 700.0, {0.0, 5000.0}, "rev/min", "jet RPM at idle (3.2.2)");
  s.number("max_rpm", p.max_rpm, 1925.0, {1.0, 5000.0}, "rev/min",
           "jet RPM at 100 % surge demand (3.2.2)");
}

const AxisRanges& axis_ranges(int axis) { return kRanges[axis]; }

MovingInputs moving_inputs(int axis, double from_pct, double to_pct) {
  MovingInputs moving;
  if (from_pct == to_pct) return moving;
  const double lo = std::min(from_pct, to_pct);
  const double hi = std::max(from_pct, to_pct);
  const AxisRanges& r = kRanges[axis];
  moving.rpm = hi > r.rpm_idle_hi || lo < r.rpm_idle_lo;
  moving.nozzle = overlaps(r.nozzle, lo, hi);
  moving.bucket = overlaps(r.bucket, lo, hi);
  return moving;
}

JetState jet_state(const model::Vector3& active_pct, const JetParams& params) {
  const double surge = active_pct.x();
  const double sway = active_pct.y();
  const double yaw = active_pct.z();
  const double throttle =
      std::clamp(axis_throttle(surge, kRanges[0]) + axis_throttle(sway, kRanges[1]) +
                     axis_throttle(yaw, kRanges[2]),
                 0.0, 1.0);
  const double rpm = params.idle_rpm + throttle * (params.max_rpm - params.idle_rpm);
  const double bucket_common = input_position(surge, kRanges[0].bucket);
  const double bucket_differential = input_position(sway, kRanges[1].bucket);
  const double nozzle =
      std::clamp(input_position(yaw, kRanges[2].nozzle) + input_position(sway, kRanges[1].nozzle),
                 -100.0, 100.0);
  JetState jets{};
  for (int i = 0; i < 2; ++i) {
    const double sign = i == 0 ? 1.0 : -1.0;  // port +, starboard -
    jets.rpm[i] = rpm;
    jets.nozzle[i] = nozzle;
    jets.bucket[i] = std::clamp(bucket_common + sign * bucket_differential, -100.0, 100.0);
  }
  return jets;
}

double throttle_above_idle(const JetState& jets, const JetParams& params) {
  const double mean_rpm = 0.5 * (jets.rpm[0] + jets.rpm[1]);
  return std::clamp((mean_rpm - params.idle_rpm) / (params.max_rpm - params.idle_rpm), 0.0, 1.0);
}

}  // namespace usv::sim
