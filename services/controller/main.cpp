// usv-controller: heading and surge control over DDS. On each guidance/reference sample k it
// pairs nav/state k (computing as the second of the two arrives, Service::subscribe), runs
// control::Controller::step() once (predictor eq. 3.1, the law of the phase, allocation eq. 2.5
// within the phase's bounds) and publishes control/thrust_demand stamped with the reference's time.
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "control/controller.hpp"
#include "core/input_pairing.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("controller", options);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  control::Controller controller(config.setup.preset, config.setup.controller_vessel, sp.predictor);

  dds::Publisher<msg::ThrustDemand> demand_writer(service.participant(),
                                                  dds::topics::kControlThrustDemand);
  core::StampedHistory<msg::NavState> nav_history;
  struct AcceptedReference {
    control::Reference reference;
    core::TimeNs stamp_ns;
    std::uint64_t seq;
  };
  core::TriggerQueue<AcceptedReference> pending;
  std::uint64_t demands = 0, bad_references = 0, unpaired = 0;
  // A reference is computed on once nav/state of its stamp is in, or, after the input wait,
  // with the newest one before it. Called under the service's compute lock, as the input
  // that completes the pair arrives (Service::subscribe) and from the main loop (timeouts,
  // sync mode). Returns whether a reference is still waiting.
  auto control_pending = [&] {
    const auto now = std::chrono::steady_clock::now();
    for (; !pending.empty(); pending.pop()) {
      const AcceptedReference& m = *pending.front();
      const core::TimeNs t = m.stamp_ns;
      auto n = nav_history.at(t);
      if (!n) {
        if (pending.waited(now) < service.input_wait()) return true;
        ++unpaired;
        n = nav_history.latest_until(t);
        if (!n) continue;
      }
      const control::ControllerOutput out = controller.step(m.reference, adapter::from_msg(*n), t);
      msg::ThrustDemand d = adapter::to_msg(out.demand_pct, t, m.seq);
      demand_writer.publish(d);
      ++demands;
    }
    return false;
  };
  const auto references = service.subscribe(
      dds::topics::kGuidanceReference, service.control_reader_options<msg::GuidanceReference>(),
      [&](const msg::GuidanceReference& m) {
        control::Reference reference;
        const std::string problem = adapter::from_msg(m, reference);
        if (!problem.empty()) {
          ++bad_references;
          service.log("reference rejected: " + problem);
          return;
        }
        pending.push({reference, m.stamp_ns(), m.seq()}, std::chrono::steady_clock::now());
      },
      control_pending);
  const auto nav = service.subscribe(
      dds::topics::kNavState, service.control_reader_options<msg::NavState>(),
      [&](const msg::NavState& n) { nav_history.add(n); }, control_pending);
  service.log("ready: preset " + (options.preset.empty() ? sp.preset : options.preset));
  service.publish_health();

  bool waiting = false;
  while (!service.stop().requested()) {
    const auto computing = service.next_pass(waiting);
    references->check_startup_timeout();  // readers that compute on arrival are not polled
    nav->check_startup_timeout();
    waiting = control_pending();
    const bool stale = references->stale() || nav->stale();
    service.set_health(
        stale ? msg::HEALTH_DEGRADED : msg::HEALTH_OK,
        stale ? "input stale: no demand out (the gateway goes to zero)" : "controlling");
    service.set_counter("demands", demands);
    service.set_counter("bad_references", bad_references);
    service.set_counter("nav_unpaired", unpaired);
    service.set_counter("references_dropped", pending.dropped());
    service.tick();
  }
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args(
      "usv-controller",
      "guidance/reference + nav/state -> control/thrust_demand (predictor, law "
      "of the phase, allocation within its bounds).");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-controller", [&] { return usv::run(options); });
}
