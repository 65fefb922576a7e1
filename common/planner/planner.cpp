#include "planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "core/angles.hpp"
#include "core/random.hpp"
#include "planner/bounded_nearest_neighbors.hpp"
#include "planner/dubins.hpp"
#include "planner/geometry.hpp"
#include "planner/zones.hpp"

namespace usv::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Stream ids of the project's seeded random streams (core/random.hpp) used by the search.
constexpr std::uint64_t kSamplerStream = 0x504c414e;  // "PLAN"
constexpr std::uint64_t kRrtStream = 0x52525453;      // "RRTS"
// Length of the pieces a found path is cut into before shortcutting [m].
constexpr double kShortcutPiece_m = 10.0;
// Turning between two key waypoints of a turn [deg].
constexpr double kKeyArcStep_deg = 45.0;
// Within this distance of the keep-out regions the key waypoints are the dense samples, so
// pure pursuit (which heads for the next waypoint beyond its acceptance radius) follows the
// path there instead of cutting towards the AUV [m].
constexpr double kKeyNearRegions_m = 30.0;

std::uint32_t local_seed(int seed, std::uint64_t stream) {
  return static_cast<std::uint32_t>(core::mix_seed(static_cast<std::uint64_t>(seed), stream));
}

/// What the sampler focuses on: samples that could lie on a path shorter than the best one
/// known (the zone path, then the search's best), i.e. inside the ellipse |start, x| +
/// |x, goal| < best length (informed sampling; a straight line is never longer than a
/// Dubins path). The planner is set once it exists.
struct SamplingFocus {
  Point2D start;
  Point2D goal;
  double incumbent_m = std::numeric_limits<double>::infinity();
  const og::RRTstar* planner = nullptr;
  double bound_m() const {
    double bound = incumbent_m;
    if (planner != nullptr) {
      const double best = planner->bestCost().value();
      if (std::isfinite(best)) bound = std::min(bound, best);
    }
    return bound;
  }
};

/// Uniform samples over the space's bounds from a seeded stream, restricted to the focus,
/// preceded by the zone waypoints (the seed solution): the first samples retrace figure
/// 4.2's path, so the tree holds the zone path from the start and the search improves on it.
class SeededDubinsSampler : public ob::StateSampler {
 public:
  SeededDubinsSampler(const ob::StateSpace* space, int seed, std::vector<core::Pose2D> first,
                      std::shared_ptr<const SamplingFocus> focus)
      : ob::StateSampler(space),
        random_(static_cast<std::uint64_t>(seed), kSamplerStream),
        first_(std::move(first)),
        focus_(std::move(focus)) {}

  void sampleUniform(ob::State* state) override {
    auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    if (next_first_ < first_.size()) {
      const core::Pose2D& pose = first_[next_first_++];
      se2->setXY(pose.x_m, pose.y_m);
      se2->setYaw(pose.psi_rad);
      return;
    }
    const ob::RealVectorBounds& bounds = space_->as<ob::SE2StateSpace>()->getBounds();
    const double bound = focus_->bound_m();
    Point2D p;
    constexpr int kMaxDraws = 200;  // the ellipse is a sizeable part of the box
    for (int draw = 0; draw < kMaxDraws; ++draw) {
      p = {random_.uniform(bounds.low[0], bounds.high[0]),
           random_.uniform(bounds.low[1], bounds.high[1])};
      if (distance(focus_->start, p) + distance(p, focus_->goal) < bound) break;
    }
    se2->setXY(p.x_m, p.y_m);
    se2->setYaw(random_.uniform(-core::kPi, core::kPi));
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance_m) override {
    const auto* centre = near->as<ob::SE2StateSpace::StateType>();
    auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    se2->setXY(centre->getX() + random_.uniform(-distance_m, distance_m),
               centre->getY() + random_.uniform(-distance_m, distance_m));
    se2->setYaw(core::ssa(centre->getYaw() + random_.uniform(-core::kPi, core::kPi)));
    space_->enforceBounds(state);
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const auto* centre = mean->as<ob::SE2StateSpace::StateType>();
    auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    se2->setXY(random_.normal(centre->getX(), std_dev), random_.normal(centre->getY(), std_dev));
    se2->setYaw(core::ssa(random_.normal(centre->getYaw(), std_dev)));
    space_->enforceBounds(state);
  }

 private:
  core::RandomStream random_;
  std::vector<core::Pose2D> first_;
  std::size_t next_first_ = 0;
  std::shared_ptr<const SamplingFocus> focus_;
};

/// RRT* with its own generator (goal bias) seeded per instance: OMPL 1.5 seeds every RNG from
/// one process-wide sequence, so two plans with the same seed would otherwise differ.
class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, int seed) : og::RRTstar(si) {
    rng_.setLocalSeed(local_seed(seed, kRrtStream));
  }
  /// Exact nearest neighbours with the Dubins lower bounds of the given radius.
  void use_bounded_nearest_neighbors(double turn_radius_m, std::size_t candidate_factor) {
    setNearestNeighbors<PlanarBoundNearestNeighbors>();
    if (auto* nn = dynamic_cast<PlanarBoundNearestNeighbors<Motion*>*>(nn_.get())) {
      nn->set_turn_radius(turn_radius_m);
      nn->set_candidate_factor(candidate_factor);
    }
  }
};

void set_pose(ob::State* state, const core::Pose2D& pose) {
  auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  se2->setXY(pose.x_m, pose.y_m);
  se2->setYaw(core::ssa(pose.psi_rad));
}

core::Pose2D get_pose(const ob::State* state) {
  const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), core::ssa(se2->getYaw())};
}

/// SE(2) with shortest Dubins curves as distance and interpolation (dubins.hpp), in place of
/// OMPL's DubinsStateSpace, whose asserts abort on ordinary inputs in the Debian build.
class UsvDubinsSpace : public ob::SE2StateSpace {
 public:
  explicit UsvDubinsSpace(double radius_m) : radius_m_(radius_m) { setName("UsvDubins"); }

  DubinsCurve curve(const ob::State* from, const ob::State* to) const {
    return shortest_dubins(get_pose(from), get_pose(to), radius_m_);
  }
  double distance(const ob::State* from, const ob::State* to) const override {
    const DubinsCurve c = curve(from, to);
    return c.valid ? c.length_m() : std::numeric_limits<double>::infinity();
  }
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    if (t >= 1.0) {
      copyState(state, to);
      return;
    }
    const DubinsCurve c = curve(from, to);
    if (t <= 0.0 || !c.valid) {
      copyState(state, from);
      return;
    }
    set_pose(state, dubins_pose_at(get_pose(from), c, t * c.length_m()));
  }
  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return false; }
  bool hasSymmetricInterpolate() const override { return false; }
  void sanityChecks() const override {
    const double zero = std::numeric_limits<double>::epsilon();
    const double eps = std::numeric_limits<float>::epsilon();
    const unsigned int flags = ~(STATESPACE_INTERPOLATION | STATESPACE_TRIANGLE_INEQUALITY |
                                 STATESPACE_DISTANCE_BOUND | STATESPACE_DISTANCE_SYMMETRIC);
    ob::StateSpace::sanityChecks(zero, eps, flags);
  }

 private:
  double radius_m_;
};

/// Checks a motion along its Dubins curve, computing the curve once. The probes advance by
/// the clearance to the keep-out regions (a curve parametrised by arc length cannot reach a
/// region closer than that), and by at least `resolution_m` near them: exact far from the
/// AUV, and as fine as the resolution close to it, where the clearance margin covers it.
class DubinsMotionChecker : public ob::MotionValidator {
 public:
  DubinsMotionChecker(const ob::SpaceInformationPtr& si, const UsvDubinsSpace& space,
                      const AuvFrame& frame, double margin_m, double resolution_m)
      : ob::MotionValidator(si),
        space_(space),
        frame_(frame),
        margin_m_(margin_m),
        resolution_m_(resolution_m) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> last_valid{nullptr, 0.0};
    return checkMotion(s1, s2, last_valid);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const DubinsCurve c = space_.curve(s1, s2);
    const core::Pose2D from = get_pose(s1);
    const double length = c.length_m();
    bool ok = c.valid;
    double arc = 0.0;
    double last_clear_arc = 0.0;
    ob::State* probe = si_->allocState();
    while (ok) {
      const core::Pose2D pose = dubins_pose_at(from, c, arc);
      set_pose(probe, pose);
      const double clearance = frame_.clearance_m(position(pose), margin_m_);
      ok = clearance > 0.0 && si_->satisfiesBounds(probe);
      if (!ok || arc >= length) break;
      last_clear_arc = arc;
      arc = std::min(length, arc + std::max(clearance, resolution_m_));
    }
    if (!ok) {
      last_valid.second = length > 0.0 ? last_clear_arc / length : 0.0;
      if (last_valid.first != nullptr) {
        set_pose(last_valid.first, dubins_pose_at(from, c, last_clear_arc));
      }
    }
    si_->freeState(probe);
    if (ok) {
      ++valid_;
    } else {
      ++invalid_;
    }
    return ok;
  }

 private:
  const UsvDubinsSpace& space_;
  AuvFrame frame_;
  double margin_m_;
  double resolution_m_;
};

bool finite(const core::Pose2D& pose) {
  return std::isfinite(pose.x_m) && std::isfinite(pose.y_m) && std::isfinite(pose.psi_rad);
}

std::string describe(const core::Pose2D& pose) {
  std::ostringstream out;
  out << "(" << pose.x_m << ", " << pose.y_m << ", " << core::rad2deg(pose.psi_rad) << " deg)";
  return out.str();
}

double path_length(const ob::SpaceInformation& si, const og::PathGeometric& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    length += si.distance(path.getState(i - 1), path.getState(i));
  }
  return length;
}

bool path_valid(const ob::SpaceInformation& si, const og::PathGeometric& path) {
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    if (!si.isValid(path.getState(i))) return false;
  }
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    if (!si.checkMotion(path.getState(i - 1), path.getState(i))) return false;
  }
  return true;
}

/// Inserts states along each Dubins curve so that no piece is longer than `piece_m`; the
/// vertex shortcuts below can then cut between any points of the path, not only its
/// vertices.
void subdivide(const UsvDubinsSpace& space, og::PathGeometric& path, double piece_m) {
  std::vector<ob::State*>& states = path.getStates();
  std::vector<ob::State*> out;
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (i > 0) {
      const core::Pose2D from = get_pose(states[i - 1]);
      const DubinsCurve c = space.curve(states[i - 1], states[i]);
      const double length = c.length_m();
      const int pieces = static_cast<int>(std::ceil(length / piece_m));
      for (int k = 1; k < pieces; ++k) {
        ob::State* extra = si->allocState();
        set_pose(extra, dubins_pose_at(from, c, length * k / pieces));
        out.push_back(extra);
      }
    }
    out.push_back(states[i]);
  }
  states.swap(out);
}

/// Deterministic, cost-aware shortcutting: from each vertex, jump to the furthest later
/// vertex whose direct Dubins connection is valid and shorter than the path between them.
void shortcut_vertices(const ob::SpaceInformation& si, og::PathGeometric& path) {
  std::vector<ob::State*>& states = path.getStates();
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i + 2 < states.size(); ++i) {
      std::vector<double> along(states.size(), 0.0);  // path length from vertex i
      for (std::size_t k = i + 1; k < states.size(); ++k) {
        along[k] = along[k - 1] + si.distance(states[k - 1], states[k]);
      }
      for (std::size_t j = states.size() - 1; j > i + 1; --j) {
        if (si.distance(states[i], states[j]) < along[j] - 1e-6 &&
            si.checkMotion(states[i], states[j])) {
          for (std::size_t k = i + 1; k < j; ++k) si.freeState(states[k]);
          states.erase(states.begin() + static_cast<std::ptrdiff_t>(i + 1),
                       states.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
          break;
        }
      }
    }
  }
}

/// Samples the Dubins curves between consecutive states every `spacing_m` of arc.
std::vector<core::Pose2D> sample_along(const UsvDubinsSpace& space, const og::PathGeometric& path,
                                       double spacing_m) {
  std::vector<core::Pose2D> out;
  if (path.getStateCount() == 0) return out;
  out.push_back(get_pose(path.getState(0)));
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const core::Pose2D from = get_pose(path.getState(i - 1));
    const DubinsCurve c = space.curve(path.getState(i - 1), path.getState(i));
    const double length = c.length_m();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing_m - 1e-9)));
    for (int k = 1; k < steps; ++k) out.push_back(dubins_pose_at(from, c, length * k / steps));
    out.push_back(get_pose(path.getState(i)));
  }
  return out;
}

/// The path's corners for pure-pursuit guidance: where a straight stretch ends, where a turn
/// changes side, and every `arc_step_rad` of turning. Consecutive pieces of the same kind
/// (a straight cut into pieces by the shortcutting, say) merge, so along a straight the next
/// key waypoint is its far end.
using ArcPose = std::pair<double, core::Pose2D>;  // arc length along the path, pose there

std::vector<ArcPose> key_poses(const UsvDubinsSpace& space, const og::PathGeometric& path,
                               double radius_m, double arc_step_rad) {
  std::vector<ArcPose> keys;
  double path_arc = 0.0;  // arc length at the start of the current curve
  bool open = false;
  DubinsSegment open_kind = DubinsSegment::kStraight;
  double open_turn_rad = 0.0;
  core::Pose2D open_end{};
  double open_end_arc = 0.0;
  const auto close = [&] {
    if (open) keys.push_back({open_end_arc, open_end});
    open = false;
  };
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const core::Pose2D from = get_pose(path.getState(i - 1));
    const DubinsCurve c = space.curve(path.getState(i - 1), path.getState(i));
    double arc = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double piece = c.lengths_m[k];
      if (piece <= 1e-9) continue;
      if (open && c.segments[k] != open_kind) close();
      if (!open) {
        open = true;
        open_kind = c.segments[k];
        open_turn_rad = 0.0;
      }
      if (open_kind == DubinsSegment::kStraight) {
        arc += piece;
        open_end = dubins_pose_at(from, c, arc);
        open_end_arc = path_arc + arc;
        continue;
      }
      // A turn: a key pose every arc_step_rad of it.
      double left = piece;
      while (left > 1e-9) {
        const double step = std::min(left, (arc_step_rad - open_turn_rad) * radius_m);
        arc += step;
        left -= step;
        open_turn_rad += step / radius_m;
        open_end = dubins_pose_at(from, c, arc);
        open_end_arc = path_arc + arc;
        if (open_turn_rad >= arc_step_rad - 1e-9) {
          keys.push_back({open_end_arc, open_end});
          open_turn_rad = 0.0;
          open = left > 1e-9;
        }
      }
    }
    path_arc += c.length_m();
  }
  close();
  return keys;
}

/// The samples every `spacing_m` of arc that lie within `near_m` of the keep-out regions:
/// there pure pursuit must follow the path closely, not cut from corner to corner.
std::vector<ArcPose> near_samples(const UsvDubinsSpace& space, const og::PathGeometric& path,
                                  double spacing_m, const AuvFrame& frame, double near_m) {
  std::vector<ArcPose> out;
  double path_arc = 0.0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const core::Pose2D from = get_pose(path.getState(i - 1));
    const DubinsCurve c = space.curve(path.getState(i - 1), path.getState(i));
    const double length = c.length_m();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing_m - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const core::Pose2D pose = dubins_pose_at(from, c, length * k / steps);
      if (frame.clearance_m(position(pose)) < near_m) {
        out.push_back({path_arc + length * k / steps, pose});
      }
    }
    path_arc += length;
  }
  return out;
}

/// Heading at an intermediate zone waypoint: the bisector of the legs in and out, so the
/// Dubins curves turn through it smoothly.
std::vector<core::Pose2D> zone_chain(const core::Pose2D& start, const ZonePlan& plan,
                                     const core::Pose2D& goal) {
  std::vector<core::Pose2D> chain;
  chain.push_back(start);
  for (const core::Pose2D& p : plan.waypoints) chain.push_back(p);
  chain.back() = goal;
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    const double in = std::atan2(chain[i].y_m - chain[i - 1].y_m, chain[i].x_m - chain[i - 1].x_m);
    const double out = std::atan2(chain[i + 1].y_m - chain[i].y_m, chain[i + 1].x_m - chain[i].x_m);
    chain[i].psi_rad = core::ssa(in + 0.5 * core::ssa(out - in));
  }
  return chain;
}

/// Every output waypoint and the straight step between neighbours outside the regions.
bool output_clear(const AuvFrame& frame, const std::vector<core::Pose2D>& waypoints,
                  std::size_t first) {
  for (std::size_t i = first; i < waypoints.size(); ++i) {
    if (frame.in_keep_out(position(waypoints[i]))) return false;
    if (i > first && !frame.segment_clear(position(waypoints[i - 1]), position(waypoints[i]))) {
      return false;
    }
  }
  return true;
}

}  // namespace

Planner::Planner(const PlannerParams& params, double turn_radius_m)
    : params_(params), turn_radius_m_(turn_radius_m) {
  if (!(turn_radius_m > 0.0) || !std::isfinite(turn_radius_m)) {
    throw PlanError("planner: turn radius must be a positive number, got " +
                    std::to_string(turn_radius_m));
  }
  // OMPL logs every solve at info level; a 10 Hz service must not.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
}

PlannedPath Planner::plan(const core::Pose2D& usv, const core::Pose2D& auv) const {
  return plan(usv, auv, params_.search.seed);
}

PlannedPath Planner::plan(const core::Pose2D& usv, const core::Pose2D& auv, int seed) const {
  return plan_with_room(usv, auv, seed, true);
}

PlannedPath Planner::plan_zones(const core::Pose2D& usv, const core::Pose2D& auv) const {
  return plan_with_room(usv, auv, params_.search.seed, false);
}

PlannedPath Planner::plan_with_room(const core::Pose2D& usv, const core::Pose2D& auv, int seed,
                                    bool search) const {
  const auto started = std::chrono::steady_clock::now();
  PlannedPath first = plan_impl(usv, auv, seed, search);
  if (first.clear) return first;
  // No clear path: the USV is outside the regions but too close to them to turn away at
  // transit speed (e.g. heading at the disc from just outside it). Leave by the shortest
  // way to where a full Dubins turn fits (the regions grown by two turn radii), then plan.
  const AuvFrame frame(auv, params_.geometry);
  const double room_m = params_.geometry.clearance_margin_m + 2.0 * turn_radius_m_;
  const Point2D here = position(usv);
  const Point2D out = frame.nearest_outside(here, room_m);
  const double leg_m = distance(here, out);
  if (leg_m < 1e-6) return first;
  const core::Pose2D escape{out.x_m, out.y_m, std::atan2(out.y_m - here.y_m, out.x_m - here.x_m)};
  PlannedPath rest = plan_impl(escape, auv, seed, search);
  if (!rest.clear) return first;
  PlannedPath result;
  const int steps =
      std::max(1, static_cast<int>(std::ceil(leg_m / params_.search.waypoint_spacing_m)));
  result.waypoints.push_back(usv);
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    result.waypoints.push_back(
        {usv.x_m + t * (out.x_m - usv.x_m), usv.y_m + t * (out.y_m - usv.y_m), escape.psi_rad});
  }
  result.escape_waypoints = result.waypoints.size();
  result.waypoints.insert(result.waypoints.end(), rest.waypoints.begin(), rest.waypoints.end());
  result.key_waypoints.push_back(escape);
  result.key_waypoints.insert(result.key_waypoints.end(), rest.key_waypoints.begin(),
                              rest.key_waypoints.end());
  result.length_m = leg_m + rest.length_m;
  result.source = "escape";
  result.continued_by = rest.source == "escape" ? rest.continued_by : rest.source;
  result.clear = true;
  result.iterations = first.iterations + rest.iterations;
  result.planning_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

PlannedPath Planner::plan_impl(const core::Pose2D& usv, const core::Pose2D& auv, int seed,
                               bool search) const {
  const auto started = std::chrono::steady_clock::now();
  if (!finite(usv)) throw PlanError("planner: USV pose is not finite: " + describe(usv));
  if (!finite(auv)) throw PlanError("planner: AUV pose is not finite: " + describe(auv));
  const AuvFrame frame(auv, params_.geometry);
  const double margin = params_.geometry.clearance_margin_m;
  core::Pose2D rv = frame.rv_pose();
  if (frame.in_keep_out(position(rv), margin)) {
    throw PlanError("planner: the RV pose " + describe(rv) +
                    " lies inside the keep-out regions around the AUV (rv_distance_m " +
                    std::to_string(params_.geometry.rv_distance_m) + ", keep_out_radius_m " +
                    std::to_string(params_.geometry.keep_out_radius_m) + ")");
  }

  // 1. Escape leg: the zones compute the nearest safe point; the leg is sampled straight.
  const ZonePlan zones = plan_zone_waypoints(usv, frame, params_.zones);
  PlannedPath result;
  core::Pose2D start = usv;
  if (!zones.escape.empty()) {
    start = zones.escape.front();
    result.waypoints.push_back(usv);
    const double length = distance(position(usv), position(start));
    const int steps =
        std::max(1, static_cast<int>(std::ceil(length / params_.search.waypoint_spacing_m)));
    for (int k = 1; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      result.waypoints.push_back({usv.x_m + t * (start.x_m - usv.x_m),
                                  usv.y_m + t * (start.y_m - usv.y_m), start.psi_rad});
    }
    result.length_m = length;
    result.escape_waypoints = result.waypoints.size();  // the escape point itself follows
  }

  if (params_.geometry.rv_heading == "arrival") {
    // Arrive along the zone path's last leg (from the start, or from WP 2).
    const core::Pose2D& from =
        zones.waypoints.size() >= 2 ? zones.waypoints[zones.waypoints.size() - 2] : start;
    if (distance(position(from), position(rv)) > 1e-6) {
      rv.psi_rad = std::atan2(rv.y_m - from.y_m, rv.x_m - from.x_m);
    }
  }

  // 2. The Dubins space around the AUV, the start and the RV pose.
  auto space = std::make_shared<UsvDubinsSpace>(turn_radius_m_);
  const GeometryParams& g = params_.geometry;
  const double pad = params_.zones.side_lane_offset_m + g.corridor_length_m + g.keep_out_radius_m +
                     4.0 * turn_radius_m_ + 20.0;
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, std::min({start.x_m, rv.x_m, auv.x_m}) - pad);
  bounds.setHigh(0, std::max({start.x_m, rv.x_m, auv.x_m}) + pad);
  bounds.setLow(1, std::min({start.y_m, rv.y_m, auv.y_m}) - pad);
  bounds.setHigh(1, std::max({start.y_m, rv.y_m, auv.y_m}) + pad);
  space->setBounds(bounds);
  std::vector<core::Pose2D> seed_samples = zone_chain(start, zones, rv);
  seed_samples.erase(seed_samples.begin());  // the start is the tree's root already
  auto focus = std::make_shared<SamplingFocus>();
  focus->start = position(start);
  focus->goal = position(rv);
  space->setStateSamplerAllocator([seed, seed_samples, focus](const ob::StateSpace* s) {
    return std::make_shared<SeededDubinsSampler>(s, seed, seed_samples, focus);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([frame, margin, si_raw = si.get()](const ob::State* state) {
    const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    return si_raw->satisfiesBounds(state) && !frame.in_keep_out({se2->getX(), se2->getY()}, margin);
  });
  si->setMotionValidator(std::make_shared<DubinsMotionChecker>(si, *space, frame, margin,
                                                               params_.search.check_resolution_m));
  si->setup();

  ob::ScopedState<> start_state(space);
  ob::ScopedState<> goal_state(space);
  set_pose(start_state.get(), start);
  set_pose(goal_state.get(), rv);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start_state, goal_state, 1e-3);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // The obstacle-free Dubins distance is a lower bound of any path's length: reaching it
  // means the path is optimal, and the search stops.
  const double lower_bound = si->distance(start_state.get(), goal_state.get());
  objective->setCostThreshold(ob::Cost(lower_bound * (1.0 + 1e-9) + 1e-6));
  pdef->setOptimizationObjective(objective);

  // The zones' path as Dubins curves: the incumbent, and the fallback.
  og::PathGeometric zone_path(si);
  for (const core::Pose2D& pose : zone_chain(start, zones, rv)) {
    ob::State* state = si->allocState();
    set_pose(state, pose);
    zone_path.append(state);
    si->freeState(state);
  }
  const bool zone_valid = path_valid(*si, zone_path);
  const double zone_length = path_length(*si, zone_path);
  if (zone_valid) focus->incumbent_m = zone_length;

  og::PathGeometric best = zone_path;
  std::string best_source = "zones";
  double best_length = zone_length;
  bool best_valid = zone_valid;

  // 3. The search.
  if (search && !(zone_valid && zone_length <= lower_bound * (1.0 + 1e-9) + 1e-6)) {
    SeededRrtStar rrt(si, seed);
    rrt.setProblemDefinition(pdef);
    rrt.setGoalBias(params_.search.goal_bias);
    rrt.setRange(space->getMaximumExtent());
    // k-nearest rewiring with k = rewire_factor * 2^(d+1) e (1 + 1/d) log n (OMPL 1.5's
    // constant is ~58 for SE(2), i.e. ~350 Dubins neighbours per sample at n = 500: far over
    // a 10 Hz budget). A small factor keeps k ~ 3 log n: the search then no longer carries
    // RRT*'s guarantee of asymptotic optimality in the limit, but improves on the zone path
    // within budget; the radius variant was tried and rewired too rarely with Dubins
    // distances to improve at all.
    rrt.setKNearest(true);
    rrt.setRewireFactor(params_.search.rewire_factor);
    rrt.use_bounded_nearest_neighbors(
        turn_radius_m_, static_cast<std::size_t>(params_.search.neighbour_candidate_factor));
    rrt.setup();
    focus->planner = &rrt;
    int evaluations = 0;
    const int max_iterations = params_.search.max_iterations;
    const ob::PlannerTerminationCondition iteration_cap(
        [&evaluations, max_iterations] { return ++evaluations > max_iterations; });
    const ob::PlannerTerminationCondition budget = ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(params_.search.time_budget_s), iteration_cap);
    rrt.solve(budget);
    result.iterations = std::min(evaluations, max_iterations);
    if (pdef->hasExactSolution()) {
      og::PathGeometric found = *pdef->getSolutionPath()->as<og::PathGeometric>();
      // 4. Simplification: cost-aware shortcuts between points along the path. (OMPL 1.5's
      // PathSimplifier::shortcutPath can lengthen a Dubins path, so it is not used.)
      shortcut_vertices(*si, found);
      subdivide(*space, found, kShortcutPiece_m);
      shortcut_vertices(*si, found);
      const double found_length = path_length(*si, found);
      if (path_valid(*si, found) && (!best_valid || found_length < best_length)) {
        best = found;
        best_source = "ompl";
        best_length = found_length;
        best_valid = true;
      }
    }
  }

  std::vector<core::Pose2D> sampled = sample_along(*space, best, params_.search.waypoint_spacing_m);
  if (!sampled.empty()) sampled.back() = rv;  // exactly the RV pose
  result.waypoints.insert(result.waypoints.end(), sampled.begin(), sampled.end());
  if (!zones.escape.empty()) result.key_waypoints.push_back(start);
  {
    // Corners everywhere, and the dense samples near the regions, in path order.
    std::vector<ArcPose> keys =
        key_poses(*space, best, turn_radius_m_, core::deg2rad(kKeyArcStep_deg));
    const std::vector<ArcPose> near =
        near_samples(*space, best, params_.search.waypoint_spacing_m, frame, kKeyNearRegions_m);
    // A corner within 0.5 m of a dense sample gives way to it, so that near the regions the
    // key waypoints stay as dense as the path (the sample is on the corner's arc anyway).
    auto near_a_dense_sample = [&near](const ArcPose& corner) {
      return std::any_of(near.begin(), near.end(), [&corner](const ArcPose& sample) {
        return std::abs(sample.first - corner.first) < 0.5;
      });
    };
    keys.erase(std::remove_if(keys.begin(), keys.end(), near_a_dense_sample), keys.end());
    keys.insert(keys.end(), near.begin(), near.end());
    std::stable_sort(keys.begin(), keys.end(),
                     [](const ArcPose& a, const ArcPose& b) { return a.first < b.first; });
    double last_arc = -1.0;
    for (const ArcPose& key : keys) {
      if (key.first - last_arc < 0.5) continue;  // a corner on a dense sample
      result.key_waypoints.push_back(key.second);
      last_arc = key.first;
    }
  }
  if (result.key_waypoints.empty()) result.key_waypoints.push_back(rv);
  result.key_waypoints.back() = rv;
  result.length_m += best_length;
  result.source = zones.escape.empty() ? best_source : "escape";
  result.continued_by = zones.escape.empty() ? "" : best_source;
  result.clear = best_valid && output_clear(frame, result.waypoints, result.escape_waypoints);
  result.planning_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace usv::planner
