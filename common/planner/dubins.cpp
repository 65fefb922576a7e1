#include "planner/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace usv::planner {

namespace {

constexpr double kTwoPi = 2.0 * core::kPi;

double mod_two_pi(double angle) {
  const double wrapped = angle - kTwoPi * std::floor(angle / kTwoPi);
  return wrapped < kTwoPi ? wrapped : 0.0;
}

/// Moves a unit-radius pose (x, y, heading) along one segment of normalised length v.
void advance(double& x, double& y, double& heading, DubinsSegment segment, double v) {
  switch (segment) {
    case DubinsSegment::kStraight:
      x += v * std::cos(heading);
      y += v * std::sin(heading);
      break;
    case DubinsSegment::kPort:  // heading decreases: centre of the turn on the port side
      x += std::sin(heading) - std::sin(heading - v);
      y += std::cos(heading - v) - std::cos(heading);
      heading -= v;
      break;
    case DubinsSegment::kStarboard:  // heading increases
      x += std::sin(heading + v) - std::sin(heading);
      y += std::cos(heading) - std::cos(heading + v);
      heading += v;
      break;
  }
}

struct Word {
  std::array<DubinsSegment, 3> segments;
  std::array<double, 3> lengths;  // normalised (radius 1)
};

}  // namespace

DubinsCurve shortest_dubins(const core::Pose2D& from, const core::Pose2D& to, double radius_m) {
  // Normalise: start at the origin, goal at (d, 0) on the x axis, lengths in radii; a and b
  // are the start and goal headings relative to the line between them. psi is a plain angle
  // from the x axis towards the y axis, so the classical solutions apply with their "left"
  // (angle increasing) being our starboard.
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double d = std::hypot(dx, dy) / radius_m;
  const double theta = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double a = mod_two_pi(from.psi_rad - theta);
  const double b = mod_two_pi(to.psi_rad - theta);
  const double sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
  const double cab = std::cos(a - b);
  if (d < 1e-12 && std::abs(core::ssa(a - b)) < 1e-12) {
    DubinsCurve same;  // the same pose: the empty curve
    same.segments = {DubinsSegment::kStraight, DubinsSegment::kStraight, DubinsSegment::kStraight};
    same.radius_m = radius_m;
    same.valid = true;
    return same;
  }
  using S = DubinsSegment;
  std::array<Word, 6> words{};
  std::array<bool, 6> exists{};
  // Starboard-Straight-Starboard (heading increasing on both arcs).
  {
    const double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
    if (tmp >= 0.0) {
      const double phi = std::atan2(cb - ca, d + sa - sb);
      words[0] = {{S::kStarboard, S::kStraight, S::kStarboard},
                  {mod_two_pi(phi - a), std::sqrt(tmp), mod_two_pi(b - phi)}};
      exists[0] = true;
    }
  }
  // Port-Straight-Port.
  {
    const double tmp = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
    if (tmp >= 0.0) {
      const double phi = std::atan2(ca - cb, d - sa + sb);
      words[1] = {{S::kPort, S::kStraight, S::kPort},
                  {mod_two_pi(a - phi), std::sqrt(tmp), mod_two_pi(phi - b)}};
      exists[1] = true;
    }
  }
  // Starboard-Straight-Port.
  {
    const double tmp = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
    if (tmp >= 0.0) {
      const double p = std::sqrt(tmp);
      const double phi = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      words[2] = {{S::kStarboard, S::kStraight, S::kPort},
                  {mod_two_pi(phi - a), p, mod_two_pi(phi - b)}};
      exists[2] = true;
    }
  }
  // Port-Straight-Starboard.
  {
    const double tmp = -2.0 + d * d + 2.0 * cab - 2.0 * d * (sa + sb);
    if (tmp >= 0.0) {
      const double p = std::sqrt(tmp);
      const double phi = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      words[3] = {{S::kPort, S::kStraight, S::kStarboard},
                  {mod_two_pi(a - phi), p, mod_two_pi(b - phi)}};
      exists[3] = true;
    }
  }
  // Port-Starboard-Port.
  {
    const double tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
    if (std::abs(tmp) <= 1.0) {
      const double p = mod_two_pi(kTwoPi - std::acos(tmp));
      const double phi = std::atan2(ca - cb, d - sa + sb);
      const double t = mod_two_pi(a - phi + 0.5 * p);
      words[4] = {{S::kPort, S::kStarboard, S::kPort}, {t, p, mod_two_pi(a - b - t + p)}};
      exists[4] = true;
    }
  }
  // Starboard-Port-Starboard: the mirror image of Port-Starboard-Port.
  {
    const double tmp = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
    if (std::abs(tmp) <= 1.0) {
      const double p = mod_two_pi(kTwoPi - std::acos(tmp));
      const double phi = std::atan2(ca - cb, d + sa - sb);
      const double t = mod_two_pi(-a - phi + 0.5 * p);
      words[5] = {{S::kStarboard, S::kPort, S::kStarboard}, {t, p, mod_two_pi(b - a - t + p)}};
      exists[5] = true;
    }
  }

  // Verify the candidates from the shortest up: integrated from (0, 0, a) a word must end
  // at (d, 0, b); the first that does is the answer (almost always the shortest).
  std::array<std::size_t, 6> order{0, 1, 2, 3, 4, 5};
  std::array<double, 6> totals{};
  for (std::size_t w = 0; w < words.size(); ++w) {
    totals[w] = exists[w] ? words[w].lengths[0] + words[w].lengths[1] + words[w].lengths[2]
                          : std::numeric_limits<double>::infinity();
  }
  std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) {
    return totals[l] < totals[r] || (totals[l] == totals[r] && l < r);
  });
  DubinsCurve best;
  best.radius_m = radius_m;
  const double tolerance = 1e-6 * (1.0 + d);
  for (std::size_t w : order) {
    if (!exists[w]) break;
    double x = 0.0, y = 0.0, heading = a;
    for (int k = 0; k < 3; ++k) advance(x, y, heading, words[w].segments[k], words[w].lengths[k]);
    if (std::hypot(x - d, y) > tolerance || std::abs(core::ssa(heading - b)) > 1e-6) continue;
    best.segments = words[w].segments;
    for (int k = 0; k < 3; ++k) best.lengths_m[k] = words[w].lengths[k] * radius_m;
    best.valid = true;
    break;
  }
  return best;
}

core::Pose2D dubins_pose_at(const core::Pose2D& from, const DubinsCurve& curve, double arc_m) {
  double remaining = std::clamp(arc_m, 0.0, curve.length_m()) / curve.radius_m;
  double x = 0.0, y = 0.0, heading = from.psi_rad;
  for (int k = 0; k < 3 && remaining > 0.0; ++k) {
    const double v = std::min(remaining, curve.lengths_m[k] / curve.radius_m);
    advance(x, y, heading, curve.segments[k], v);
    remaining -= v;
  }
  return {from.x_m + curve.radius_m * x, from.y_m + curve.radius_m * y, core::ssa(heading)};
}

}  // namespace usv::planner
