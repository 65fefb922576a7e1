#include "planner/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace usv::planner {

double distance(const Point2D& a, const Point2D& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

AuvFrame::AuvFrame(const core::Pose2D& auv, const GeometryParams& params)
    : auv_(auv),
      params_(params),
      cos_psi_(std::cos(auv.psi_rad)),
      sin_psi_(std::sin(auv.psi_rad)) {}

LocalPoint AuvFrame::to_local(const Point2D& point) const {
  const double dx = point.x_m - auv_.x_m;
  const double dy = point.y_m - auv_.y_m;
  // NED: the heading unit vector is (cos psi, sin psi); starboard is (-sin psi, cos psi).
  return {dx * cos_psi_ + dy * sin_psi_, -dx * sin_psi_ + dy * cos_psi_};
}

Point2D AuvFrame::to_world(const LocalPoint& local) const {
  return {auv_.x_m + local.along_m * cos_psi_ - local.lateral_m * sin_psi_,
          auv_.y_m + local.along_m * sin_psi_ + local.lateral_m * cos_psi_};
}

core::Pose2D AuvFrame::to_world_pose(const LocalPoint& local, double relative_heading_rad) const {
  const Point2D p = to_world(local);
  return {p.x_m, p.y_m, core::ssa(auv_.psi_rad + relative_heading_rad)};
}

core::Pose2D AuvFrame::rv_pose() const {
  return to_world_pose({params_.auv_nose_offset_m + params_.rv_distance_m, 0.0}, 0.0);
}

bool AuvFrame::in_disc(const LocalPoint& local, double margin_m) const {
  const double radius = params_.keep_out_radius_m + margin_m;
  return local.along_m * local.along_m + local.lateral_m * local.lateral_m < radius * radius;
}

bool AuvFrame::in_corridor(const LocalPoint& local, double margin_m) const {
  if (params_.corridor_length_m <= 0.0 || params_.corridor_width_m <= 0.0) return false;
  return local.along_m < margin_m && local.along_m > -params_.corridor_length_m - margin_m &&
         std::abs(local.lateral_m) < 0.5 * params_.corridor_width_m + margin_m;
}

bool AuvFrame::in_keep_out(const Point2D& point, double margin_m) const {
  const LocalPoint local = to_local(point);
  return in_disc(local, margin_m) || in_corridor(local, margin_m);
}

double AuvFrame::clearance_m(const Point2D& point, double margin_m) const {
  const LocalPoint local = to_local(point);
  const double disc =
      std::hypot(local.along_m, local.lateral_m) - (params_.keep_out_radius_m + margin_m);
  if (params_.corridor_length_m <= 0.0 || params_.corridor_width_m <= 0.0) return disc;
  const double lo_along = -params_.corridor_length_m - margin_m;
  const double hi_along = margin_m;
  const double half_width = 0.5 * params_.corridor_width_m + margin_m;
  const double out_along = std::max({lo_along - local.along_m, 0.0, local.along_m - hi_along});
  const double out_lateral = std::max(std::abs(local.lateral_m) - half_width, 0.0);
  const double corridor = (out_along > 0.0 || out_lateral > 0.0)
                              ? std::hypot(out_along, out_lateral)
                              : -std::min({local.along_m - lo_along, hi_along - local.along_m,
                                           half_width - std::abs(local.lateral_m)});
  return std::min(disc, corridor);
}

bool AuvFrame::segment_clear(const Point2D& a, const Point2D& b, double margin_m) const {
  const LocalPoint la = to_local(a);
  const LocalPoint lb = to_local(b);
  const double ds = lb.along_m - la.along_m;
  const double dl = lb.lateral_m - la.lateral_m;
  // Disc: the point of the segment closest to the AUV pose.
  const double length_sq = ds * ds + dl * dl;
  double t = 0.0;
  if (length_sq > 0.0) {
    t = std::clamp(-(la.along_m * ds + la.lateral_m * dl) / length_sq, 0.0, 1.0);
  }
  if (in_disc({la.along_m + t * ds, la.lateral_m + t * dl}, margin_m)) return false;
  // Corridor: Liang-Barsky clipping of the segment against the grown rectangle.
  if (params_.corridor_length_m <= 0.0 || params_.corridor_width_m <= 0.0) return true;
  const double half_width = 0.5 * params_.corridor_width_m + margin_m;
  const double lo_along = -params_.corridor_length_m - margin_m;
  const double hi_along = margin_m;
  double t_enter = 0.0;
  double t_exit = 1.0;
  const auto clip = [&](double p, double q) {
    if (p == 0.0) return q > 0.0;  // parallel: inside this slab or not
    const double r = q / p;
    if (p < 0.0) {
      t_enter = std::max(t_enter, r);
    } else {
      t_exit = std::min(t_exit, r);
    }
    return t_enter < t_exit;
  };
  const bool hits = clip(-ds, la.along_m - lo_along) && clip(ds, hi_along - la.along_m) &&
                    clip(-dl, la.lateral_m + half_width) && clip(dl, half_width - la.lateral_m);
  return !hits;
}

Point2D AuvFrame::nearest_outside(const Point2D& point, double margin_m) const {
  if (!in_keep_out(point, margin_m)) return point;
  const LocalPoint local = to_local(point);
  // A hair beyond the boundary, so that the result tests as outside.
  const double grow = margin_m + 1e-6 * (1.0 + params_.keep_out_radius_m);
  const double radius = params_.keep_out_radius_m + grow;
  std::vector<LocalPoint> candidates;
  // The disc: radially outward (any direction when at the centre: straight ahead).
  const double range = std::hypot(local.along_m, local.lateral_m);
  if (range > 1e-9) {
    candidates.push_back({local.along_m * radius / range, local.lateral_m * radius / range});
  } else {
    candidates.push_back({radius, 0.0});
  }
  if (params_.corridor_length_m > 0.0 && params_.corridor_width_m > 0.0) {
    const double half_width = 0.5 * params_.corridor_width_m + grow;
    const double lo_along = -params_.corridor_length_m - grow;
    const double hi_along = grow;
    // Projections onto the four edges of the grown corridor, clamped to each edge.
    const double along_clamped = std::clamp(local.along_m, lo_along, hi_along);
    const double lateral_clamped = std::clamp(local.lateral_m, -half_width, half_width);
    candidates.push_back({along_clamped, half_width});
    candidates.push_back({along_clamped, -half_width});
    candidates.push_back({lo_along, lateral_clamped});
    candidates.push_back({hi_along, lateral_clamped});
    // Where the corridor's edges leave the disc: the corners of the union's outline.
    if (half_width < radius) {
      const double along_at_side = std::sqrt(radius * radius - half_width * half_width);
      for (double side : {-1.0, 1.0}) {
        candidates.push_back({-along_at_side, side * half_width});
        candidates.push_back({along_at_side, side * half_width});
      }
    }
    for (double along : {lo_along, hi_along}) {
      for (double side : {-1.0, 1.0}) {
        candidates.push_back({along, side * half_width});
        if (std::abs(along) < radius) {
          candidates.push_back({along, side * std::sqrt(radius * radius - along * along)});
        }
      }
    }
  }
  double best_distance = std::numeric_limits<double>::infinity();
  Point2D best = point;
  for (const LocalPoint& candidate : candidates) {
    const Point2D world = to_world(candidate);
    if (in_keep_out(world, margin_m)) continue;
    const double d = distance(world, point);
    if (d < best_distance) {
      best_distance = d;
      best = world;
    }
  }
  if (!std::isfinite(best_distance)) {
    // Cannot happen for a disc and a rectangle, but never return a point inside: step out
    // radially until clear.
    double r = radius;
    const double dir_along = range > 1e-9 ? local.along_m / range : 1.0;
    const double dir_lateral = range > 1e-9 ? local.lateral_m / range : 0.0;
    do {
      best = to_world({dir_along * r, dir_lateral * r});
      r += 1.0;
    } while (in_keep_out(best, margin_m));
  }
  return best;
}

}  // namespace usv::planner
