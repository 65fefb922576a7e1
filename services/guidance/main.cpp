// usv-guidance: guidance and the mission state machine (figure 4.1, section 6.3) over DDS.
// On each nav/state sample k it pairs auv/state k, takes the newest stinger/state and plan,
// runs mission::GuidanceMission::step() once, and publishes the controller's reference
// (guidance/reference), the Stinger command on a change (stinger/command) and the mission
// state on every phase change, on every plan request and at 1 Hz (mission/state).
// Plans are requested as in the lockstep runner: on entering TRANSIT, and, with the OMPL
// planner, whenever planner::ReplanPolicy says the AUV has moved or turned or the USV is off
// the path; the planner service answers the request of that tick.
#include <optional>
#include <string>

#include "adapter/convert.hpp"
#include "adapter/history.hpp"
#include "adapter/service.hpp"
#include "mission/guidance_mission.hpp"
#include "planner/replan.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("guidance", options);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  mission::GuidanceMission mission(sp.mission, config.setup.preset, config.setup.vessel.stinger);

  dds::Subscriber<msg::NavState> nav(service.participant(), dds::topics::kNavState,
                                     service.control_reader_options<msg::NavState>());
  dds::Subscriber<msg::AuvState> auv(service.participant(), dds::topics::kAuvState,
                                     service.control_reader_options<msg::AuvState>());
  dds::Subscriber<msg::StingerState> stinger(service.participant(), dds::topics::kStingerState,
                                             service.event_reader_options<msg::StingerState>());
  dds::Subscriber<msg::PlannedPath> plans(service.participant(), dds::topics::kPlanPath,
                                          service.event_reader_options<msg::PlannedPath>());
  dds::Publisher<msg::MissionState> mission_writer(service.participant(),
                                                   dds::topics::kMissionState);
  dds::Publisher<msg::StingerCommand> stinger_writer(service.participant(),
                                                     dds::topics::kStingerCommand,
                                                     service.sync() ? "event_writer_sync" : "");
  dds::Publisher<msg::GuidanceReference> reference_writer(service.participant(),
                                                          dds::topics::kGuidanceReference);
  adapter::StampedHistory<msg::AuvState> auv_history;
  service.log("ready");
  service.publish_health();

  double stinger_fraction = 0.0;
  core::TimeNs plan_request_ns = -1;  // the tick a plan is wanted for (TRANSIT entry, replan)
  planner::ReplanPolicy replan(config.setup.planner
                                   ? config.setup.planner->params().replan
                                   : config::default_params<planner::ReplanParams>());
  std::vector<core::Pose2D> followed;  // the planner's dense path, for the replan policy
  std::uint32_t applied_plan_id = 0;
  core::TimeNs applied_plan_for_ns = -1;
  std::optional<mission::StingerCommand> last_stinger;
  core::TimeNs phase_since_ns = 0, last_mission_report_ns = -1;
  std::string last_reason = "start";
  std::uint64_t ticks = 0, unpaired = 0;
  bool stinger_known = false, said_waiting = false;

  auto apply_plans = [&] {
    for (const msg::PlannedPath& p : plans.take_all()) {
      if (p.stamp_ns() != plan_request_ns || p.plan_id() == applied_plan_id) continue;
      if (mission.phase() != mission::Phase::kTransit) continue;
      std::vector<core::Pose2D> path;
      for (const msg::Waypoint& w : p.waypoints()) {
        path.push_back(core::Pose2D{w.x_m(), w.y_m(), w.heading_rad()});
      }
      mission.set_path(path);
      followed.clear();
      for (const msg::Waypoint& w : p.dense_path()) {
        followed.push_back(core::Pose2D{w.x_m(), w.y_m(), w.heading_rad()});
      }
      applied_plan_id = p.plan_id();
      applied_plan_for_ns = p.stamp_ns();
      service.log("plan " + std::to_string(p.plan_id()) + " applied (" +
                  std::to_string(path.size()) + " waypoints)");
    }
  };
  auto publish_mission = [&](core::TimeNs t_ns, const control::DemandLimits& limits) {
    msg::MissionState m;
    m.stamp_ns(t_ns);
    m.phase(adapter::to_msg(mission.phase()));
    m.phase_since_ns(phase_since_ns);
    m.attempt(static_cast<std::uint32_t>(mission.attempt()));
    m.max_attempts(static_cast<std::uint32_t>(sp.mission.max_attempts));
    m.reason(last_reason.substr(0, 128));
    m.bounds(adapter::to_msg(limits));
    m.plan_request_ns(plan_request_ns);
    mission_writer.publish(m);
    last_mission_report_ns = t_ns;
  };

  while (!service.stop().requested()) {
    service.hold_if_trapped();
    service.participant().wait_for_data(std::chrono::milliseconds(50), &service.stop());
    for (const auto& a : auv.take_all()) auv_history.add(a);
    for (const auto& s : stinger.take_all()) stinger_fraction = s.submerged_fraction();
    apply_plans();
    if (!stinger_known) {
      // The mission's first decision depends on the Stinger (down: an attempt is under way),
      // so no step before its state is known; navigation samples meanwhile are dropped.
      if (stinger.ever_received()) {
        stinger_known = true;
      } else {
        if (!nav.take_all().empty() && !said_waiting) {
          service.log("waiting for stinger/state before the first step");
          said_waiting = true;
        }
        service.tick();
        continue;
      }
    }
    for (const msg::NavState& n : nav.take_all()) {
      const core::TimeNs t = n.stamp_ns();
      // auv/state k comes from the tracker, which runs on the same nav/state k.
      adapter::wait_until(
          service,
          [&] {
            for (const auto& a : auv.take_all()) auv_history.add(a);
            return auv_history.at(t).has_value();
          },
          service.input_wait());
      for (const auto& s : stinger.take_all()) stinger_fraction = s.submerged_fraction();
      auto a = auv_history.at(t);
      if (!a) {
        ++unpaired;
        a = auv_history.latest_until(t);
      }
      mission::MissionInput input;
      input.t_ns = t;
      input.usv = adapter::from_msg(n);
      if (a) input.auv = adapter::from_msg(*a);
      input.stinger_fraction = stinger_fraction;
      const mission::MissionOutput out = mission.step(input);
      ++ticks;

      if (out.transition) {
        phase_since_ns = out.transition->t_ns;
        last_reason = out.transition->reason;
        service.log(std::string("phase ") + mission::phase_name(out.transition->from) + " -> " +
                    mission::phase_name(out.transition->to) + " (attempt " +
                    std::to_string(out.attempt) + "): " + out.transition->reason);
      }
      // The same conditions as the lockstep runner (lockstep/runner.cpp): a plan is wanted on
      // entering TRANSIT, and with the OMPL planner again when the replan policy says so.
      const bool in_transit =
          sp.zone_waypoints && input.auv.valid && out.phase == mission::Phase::kTransit;
      bool plan_wanted = false;
      if (in_transit && out.plan_requested) {
        plan_wanted = true;
      } else if (in_transit && config.setup.planner) {
        const planner::ReplanDecision decision =
            replan.decide(t, input.usv.eta, input.auv.nose, followed);
        if (decision.replan) {
          plan_wanted = true;
          service.log("replan requested: " + planner::to_string(decision.reason));
        }
      }
      if (plan_wanted) {
        plan_request_ns = t;
        replan.requested(t, input.auv.nose);
      }
      if (out.transition || plan_wanted || last_mission_report_ns < 0 ||
          t - last_mission_report_ns >= core::kNsPerSecond) {
        publish_mission(t, out.reference.limits);
      }
      if (out.stinger != mission::StingerCommand::kNone && out.stinger != last_stinger) {
        msg::StingerCommand c;
        c.stamp_ns(t);
        c.request(adapter::to_msg(out.stinger));
        c.reason(out.stinger == mission::StingerCommand::kLower ? "lower for recovery" : "raise");
        stinger_writer.publish(c);
        last_stinger = out.stinger;
        if (service.sync()) {
          stinger_writer.native()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
        }
      }
      msg::GuidanceReference reference =
          adapter::to_msg(out.reference, out.phase, out.diagnostics, n.seq());
      reference_writer.publish(reference);
      // Synchronous mode: the plan must be in place before tick k+1, as in lockstep.
      if (plan_wanted && service.sync()) {
        const bool got = adapter::wait_until(
            service,
            [&] {
              apply_plans();
              return applied_plan_for_ns == t;
            },
            adapter::seconds(config.stack.sync.plan_wait_s));
        if (!got) service.log("requested plan did not arrive in time: going on without");
      }
    }
    const bool stale = nav.stale();
    service.set_health(stale ? msg::HEALTH_DEGRADED : msg::HEALTH_OK,
                       std::string(mission::phase_name(mission.phase())) +
                           (stale ? ": nav/state stale, no reference out" : ""));
    service.set_counter("ticks", ticks);
    service.set_counter("auv_state_unpaired", unpaired);
    service.set_counter("attempt", static_cast<std::uint64_t>(mission.attempt()));
    service.tick();
  }
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args("usv-guidance",
                           "Guidance and the mission state machine: nav/state + auv/state + "
                           "stinger/state + plan/path -> guidance/reference, mission/state, "
                           "stinger/command.");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-guidance", [&] { return usv::run(options); });
}
