// Planner benchmarks (issue "planner"): the planning time of one plan, as percentiles over
// the property grid of the tests (72 bearings x 3 distances x 4 headings around an AUV),
// and the cost of one shortest Dubins curve. Target: p99 <= 50 ms.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.hpp"
#include "core/random.hpp"
#include "core/statistics.hpp"
#include "model/vessel_model.hpp"
#include "planner/dubins.hpp"
#include "planner/geometry.hpp"
#include "planner/params.hpp"
#include "planner/planner.hpp"
#include "planner/turn_radius.hpp"

namespace {

using usv::core::deg2rad;
using usv::core::Pose2D;
using namespace usv::planner;

std::vector<Pose2D> grid_starts(const AuvFrame& frame) {
  std::vector<Pose2D> starts;
  for (int bearing = 0; bearing < 360; bearing += 5) {
    for (double range : {100.0, 200.0, 400.0}) {
      for (double heading : {0.0, 90.0, 180.0, 270.0}) {
        const double b = deg2rad(bearing);
        const Point2D p = frame.to_world({range * std::cos(b), range * std::sin(b)});
        starts.push_back({p.x_m, p.y_m, deg2rad(heading)});
      }
    }
  }
  return starts;
}

void report_percentiles(benchmark::State& state, const std::string& prefix,
                        const std::vector<double>& times_ms) {
  state.counters[prefix + "p50_ms"] = usv::core::quantile(times_ms, 0.50);
  state.counters[prefix + "p90_ms"] = usv::core::quantile(times_ms, 0.90);
  state.counters[prefix + "p99_ms"] = usv::core::quantile(times_ms, 0.99);
  state.counters[prefix + "max_ms"] = *std::max_element(times_ms.begin(), times_ms.end());
}

/// CPU time of this thread [ms]: on a shared machine the wall time also counts the time
/// other processes held the core.
double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

/// One pass over the grid: every plan's own measured planning time.
void BM_PlanningTimeOverTheGrid(benchmark::State& state) {
  const PlannerParams params = load_planner_params("");
  const TurnRadius radius = derive_turn_radius(
      usv::model::HydroModel(usv::model::raised_stinger_table_2_3()), params.turn);
  const Planner planner(params, radius.planning_radius_m);
  const Pose2D auv{-35.0, 80.0, deg2rad(-120.0)};
  const std::vector<Pose2D> starts = grid_starts(AuvFrame(auv, params.geometry));
  std::vector<double> wall_ms;
  std::vector<double> cpu_ms;
  int searched = 0;     // plans where the AUV blocks the direct Dubins path
  int time_capped = 0;  // searches stopped by the wall-clock budget before the iteration cap
  double ratio_sum = 0.0;
  int ratio_count = 0;
  for (auto _ : state) {
    for (const Pose2D& start : starts) {
      const double cpu_before = thread_cpu_ms();
      const PlannedPath path = planner.plan(start, auv);
      cpu_ms.push_back(thread_cpu_ms() - cpu_before);
      wall_ms.push_back(1e3 * path.planning_time_s);
      if (path.iterations > 0) ++searched;
      if (path.iterations > 0 && path.iterations < params.search.max_iterations) ++time_capped;
      state.PauseTiming();
      const PlannedPath zones = planner.plan_zones(start, auv);
      if (zones.clear) {
        ratio_sum += path.length_m / zones.length_m;
        ++ratio_count;
      }
      state.ResumeTiming();
    }
  }
  state.counters["plans"] = static_cast<double>(wall_ms.size());
  state.counters["searched"] = searched;
  state.counters["time_capped"] = time_capped;
  report_percentiles(state, "wall_", wall_ms);
  report_percentiles(state, "cpu_", cpu_ms);
  if (ratio_count > 0) state.counters["length_vs_zones"] = ratio_sum / ratio_count;
}
BENCHMARK(BM_PlanningTimeOverTheGrid)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ShortestDubins(benchmark::State& state) {
  usv::core::RandomStream random(1, 2);
  std::vector<Pose2D> poses;
  for (int i = 0; i < 1024; ++i) {
    poses.push_back({random.uniform(-300, 300), random.uniform(-300, 300),
                     random.uniform(-usv::core::kPi, usv::core::kPi)});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const DubinsCurve c = shortest_dubins(poses[i % 1024], poses[(i * 7 + 3) % 1024], 13.9);
    benchmark::DoNotOptimize(c.lengths_m);
    ++i;
  }
}
BENCHMARK(BM_ShortestDubins);

}  // namespace

BENCHMARK_MAIN();
