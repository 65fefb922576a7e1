// usv-planner: the initial-phase path (plan/path). When guidance asks for a path (mission/state
// plan_request_ns: on entering TRANSIT, and on a replan that guidance's ReplanPolicy decided)
// it plans from the USV pose and the AUV nose of that tick (lockstep/initial.hpp zone_path, the
// same function the lockstep runner calls: OMPL seeded by the figure 4.2 zones, or the zones)
// and publishes the waypoints, stamped with the request's tick so that guidance can match plan
// and request.
#include <cmath>
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "core/input_pairing.hpp"
#include "lockstep/initial.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("planner", options);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;

  dds::Subscriber<msg::MissionState> mission(service.participant(), dds::topics::kMissionState,
                                             service.event_reader_options<msg::MissionState>());
  dds::Subscriber<msg::NavState> nav(service.participant(), dds::topics::kNavState,
                                     service.control_reader_options<msg::NavState>());
  dds::Subscriber<msg::AuvState> auv(service.participant(), dds::topics::kAuvState,
                                     service.control_reader_options<msg::AuvState>());
  dds::Publisher<msg::PlannedPath> path_writer(service.participant(), dds::topics::kPlanPath);
  core::StampedHistory<msg::NavState> nav_history;
  core::StampedHistory<msg::AuvState> auv_history;
  service.log(!sp.zone_waypoints ? "ready: initial-phase waypoints off in the scenario (no plans)"
              : config.setup.planner ? "ready: OMPL planner, figure 4.2 zones as fallback"
                                     : "ready: figure 4.2 zone waypoints");
  service.publish_health();

  core::TimeNs planned_for_ns = -1;
  std::uint32_t plan_id = 0;
  auto drain = [&] {
    for (const auto& n : nav.take_all()) nav_history.add(n);
    for (const auto& a : auv.take_all()) auv_history.add(a);
  };
  while (!service.stop().requested()) {
    service.hold_if_trapped();
    service.participant().wait_for_data(std::chrono::milliseconds(50), &service.stop());
    drain();
    for (const msg::MissionState& m : mission.take_all()) {
      if (adapter::from_msg(m.phase()) != mission::Phase::kTransit || !sp.zone_waypoints) continue;
      if (m.plan_request_ns() <= planned_for_ns) continue;
      const core::TimeNs t = m.plan_request_ns();
      // The USV pose and AUV nose of the tick the request was made on.
      adapter::wait_until(
          service,
          [&] {
            drain();
            return nav_history.at(t) && auv_history.at(t);
          },
          adapter::seconds(config.stack.sync.input_wait_s));
      auto n = nav_history.at(t);
      auto a = auv_history.at(t);
      if (!n || !a) {
        service.log("inputs of the request's tick missing: planning from the newest ones");
        n = nav_history.latest();
        a = auv_history.latest();
      }
      if (!n || !a || !a->valid()) {
        service.log("no valid USV/AUV state: cannot plan");
        continue;
      }
      planned_for_ns = t;
      const core::Pose2D usv{n->x_m(), n->y_m(), n->psi_rad()};
      const core::Pose2D nose{a->pose().x_m(), a->pose().y_m(), a->pose().psi_rad()};
      std::vector<core::Pose2D> dense;
      const std::vector<core::Pose2D> path = lockstep::zone_path(config.setup, usv, nose, &dense);
      msg::PlannedPath p;
      p.stamp_ns(t);
      p.plan_id(++plan_id);
      p.source(config.setup.planner ? "ompl" : "waypoint_zones");
      double length = 0.0;
      core::Pose2D previous = usv;
      for (const core::Pose2D& wp : path) {
        if (p.waypoints().size() >= 512) break;
        msg::Waypoint w;
        w.x_m(wp.x_m);
        w.y_m(wp.y_m);
        w.heading_rad(wp.psi_rad);
        p.waypoints().push_back(w);
        length += std::hypot(wp.x_m - previous.x_m, wp.y_m - previous.y_m);
        previous = wp;
      }
      p.length_m(length);
      for (const core::Pose2D& point : dense) {
        if (p.dense_path().size() >= 2048) break;
        msg::Waypoint w;
        w.x_m(point.x_m);
        w.y_m(point.y_m);
        w.heading_rad(point.psi_rad);
        p.dense_path().push_back(w);
      }
      path_writer.publish(p);
      service.log("plan " + std::to_string(plan_id) + ": " + std::to_string(path.size()) +
                  " waypoints, " + std::to_string(static_cast<int>(length)) + " m");
    }
    service.set_health(msg::HEALTH_OK, "plans made: " + std::to_string(plan_id));
    service.set_counter("plans", plan_id);
    service.tick();
  }
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args(
      "usv-planner",
      "Plans the initial-phase path (OMPL or the figure 4.2 zones) when guidance "
      "asks (entering TRANSIT, or a replan); publishes plan/path.");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-planner", [&] { return usv::run(options); });
}
