// usv-guidance: guidance and the mission state machine (figure 4.1, section 6.3) over DDS.
// On each nav/state sample k it pairs auv/state k, takes the newest stinger/state and plan,
// runs mission::GuidanceMission::step() once (as the second of nav/state k and auv/state k
// arrives, Service::subscribe), and publishes the controller's reference
// (guidance/reference), the Stinger command on a change (stinger/command) and the mission
// state on every phase change, on every plan request and at 1 Hz (mission/state).
// Plans are requested as in the lockstep runner: on entering TRANSIT, and, with the OMPL
// planner, whenever planner::ReplanPolicy says the AUV has moved or turned or the USV is off
// the path; the planner service answers the request of that tick.
#include <optional>
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "core/input_pairing.hpp"
#include "mission/guidance_mission.hpp"
#include "planner/replan.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("guidance", options);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  mission::GuidanceMission mission(sp.mission, config.setup.preset, config.setup.vessel.stinger);

  dds::Publisher<msg::MissionState> mission_writer(service.participant(),
                                                   dds::topics::kMissionState);
  dds::Publisher<msg::StingerCommand> stinger_writer(service.participant(),
                                                     dds::topics::kStingerCommand,
                                                     service.sync() ? "event_writer_sync" : "");
  dds::Publisher<msg::GuidanceReference> reference_writer(service.participant(),
                                                          dds::topics::kGuidanceReference);
  core::StampedHistory<msg::AuvState> auv_history;
  core::TriggerQueue<msg::NavState> pending;
  std::vector<msg::PlannedPath> plan_inbox;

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
  bool stinger_received = false, stinger_known = false, said_waiting = false;
  // Synchronous mode: the plan requested at tick plan_awaited_ns must be in place before the
  // next tick, as in lockstep; the next nav/state waits for it (at most plan_wait_s).
  core::TimeNs plan_awaited_ns = -1;
  std::chrono::steady_clock::time_point plan_awaited_since;

  auto apply_plans = [&] {
    std::vector<msg::PlannedPath> arrived;
    arrived.swap(plan_inbox);
    for (const msg::PlannedPath& p : arrived) {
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

  // One step per nav/state, once auv/state of its stamp is in (or, after the input wait, with
  // the newest one before it). Called under the service's compute lock, as the input that
  // completes a tick arrives (Service::subscribe) and from the main loop (timeouts, sync
  // mode). Returns whether a nav/state is still waiting.
  auto step_pending = [&] {
    apply_plans();
    if (!stinger_known) {
      // The mission's first decision depends on the Stinger (down: an attempt is under way),
      // so no step before its state is known; navigation samples meanwhile are dropped.
      if (!stinger_received) {
        if (!pending.empty() && !said_waiting) {
          service.log("waiting for stinger/state before the first step");
          said_waiting = true;
        }
        pending.clear();
        return false;
      }
      stinger_known = true;
    }
    const auto now = std::chrono::steady_clock::now();
    for (; !pending.empty(); pending.pop()) {
      if (plan_awaited_ns >= 0) {
        if (applied_plan_for_ns != plan_awaited_ns &&
            now - plan_awaited_since < adapter::seconds(config.stack.sync.plan_wait_s)) {
          return true;
        }
        if (applied_plan_for_ns != plan_awaited_ns) {
          service.log("requested plan did not arrive in time: going on without");
        }
        plan_awaited_ns = -1;
      }
      const msg::NavState& n = *pending.front();
      const core::TimeNs t = n.stamp_ns();
      // auv/state k comes from the tracker, which runs on the same nav/state k.
      auto a = auv_history.at(t);
      if (!a) {
        if (pending.waited(now) < service.input_wait()) return true;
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
      if (plan_wanted && service.sync()) {
        plan_awaited_ns = t;
        plan_awaited_since = std::chrono::steady_clock::now();
      }
    }
    return false;
  };
  const auto nav = service.subscribe(
      dds::topics::kNavState, service.control_reader_options<msg::NavState>(),
      [&](const msg::NavState& n) { pending.push(n, std::chrono::steady_clock::now()); },
      step_pending);
  const auto auv = service.subscribe(
      dds::topics::kAuvState, service.control_reader_options<msg::AuvState>(),
      [&](const msg::AuvState& a) { auv_history.add(a); }, step_pending);
  const auto stinger = service.subscribe(
      dds::topics::kStingerState, service.event_reader_options<msg::StingerState>(),
      [&](const msg::StingerState& state) {
        stinger_fraction = state.submerged_fraction();
        stinger_received = true;
      },
      step_pending);
  const auto plans = service.subscribe(
      dds::topics::kPlanPath, service.event_reader_options<msg::PlannedPath>(),
      [&](const msg::PlannedPath& p) { plan_inbox.push_back(p); }, step_pending);
  service.log("ready");
  service.publish_health();

  bool waiting = false;
  while (!service.stop().requested()) {
    const auto computing = service.next_pass(waiting);
    nav->check_startup_timeout();  // readers that compute on arrival are not polled
    auv->check_startup_timeout();
    waiting = step_pending();
    if (!stinger_known) {
      service.tick();
      continue;
    }
    const bool stale = nav->stale();
    service.set_health(stale ? msg::HEALTH_DEGRADED : msg::HEALTH_OK,
                       std::string(mission::phase_name(mission.phase())) +
                           (stale ? ": nav/state stale, no reference out" : ""));
    service.set_counter("ticks", ticks);
    service.set_counter("auv_state_unpaired", unpaired);
    service.set_counter("attempt", static_cast<std::uint64_t>(mission.attempt()));
    service.set_counter("nav_dropped", pending.dropped());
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
