// usv-controller: heading and surge control over DDS. On each guidance/reference sample k it
// pairs nav/state k, runs control::Controller::step() once (predictor eq. 3.1, the law of the
// phase, allocation eq. 2.5 within the phase's bounds) and publishes control/thrust_demand
// stamped with the reference's time.
#include <string>

#include "adapter/convert.hpp"
#include "adapter/history.hpp"
#include "adapter/service.hpp"
#include "control/controller.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("controller", options);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  control::Controller controller(config.setup.preset, config.setup.controller_vessel, sp.predictor);

  dds::Subscriber<msg::GuidanceReference> references(
      service.participant(), dds::topics::kGuidanceReference,
      service.control_reader_options<msg::GuidanceReference>());
  dds::Subscriber<msg::NavState> nav(service.participant(), dds::topics::kNavState,
                                     service.control_reader_options<msg::NavState>());
  dds::Publisher<msg::ThrustDemand> demand_writer(service.participant(),
                                                  dds::topics::kControlThrustDemand);
  adapter::StampedHistory<msg::NavState> nav_history;
  service.log("ready: preset " + (options.preset.empty() ? sp.preset : options.preset));
  service.publish_health();

  std::uint64_t demands = 0, bad_references = 0, unpaired = 0;
  while (!service.stop().requested()) {
    service.hold_if_trapped();
    service.participant().wait_for_data(std::chrono::milliseconds(50), &service.stop());
    for (const auto& n : nav.take_all()) nav_history.add(n);
    for (const msg::GuidanceReference& m : references.take_all()) {
      control::Reference reference;
      const std::string problem = adapter::from_msg(m, reference);
      if (!problem.empty()) {
        ++bad_references;
        service.log("reference rejected: " + problem);
        continue;
      }
      const core::TimeNs t = m.stamp_ns();
      adapter::wait_until(
          service,
          [&] {
            for (const auto& n : nav.take_all()) nav_history.add(n);
            return nav_history.at(t).has_value();
          },
          service.input_wait());
      auto n = nav_history.at(t);
      if (!n) {
        ++unpaired;
        n = nav_history.latest_until(t);
        if (!n) continue;
      }
      const control::ControllerOutput out = controller.step(reference, adapter::from_msg(*n), t);
      msg::ThrustDemand d = adapter::to_msg(out.demand_pct, t, m.seq());
      demand_writer.publish(d);
      ++demands;
    }
    const bool stale = references.stale() || nav.stale();
    service.set_health(
        stale ? msg::HEALTH_DEGRADED : msg::HEALTH_OK,
        stale ? "input stale: no demand out (the gateway goes to zero)" : "controlling");
    service.set_counter("demands", demands);
    service.set_counter("bad_references", bad_references);
    service.set_counter("nav_unpaired", unpaired);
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
