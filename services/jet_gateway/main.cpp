// usv-jet-gateway: the last line before the jets (DESIGN.md section 5). Each
// control/thrust_demand is saturated to the bounds of the phase it was made for (the
// guidance/reference it names, else the newest mission/state) by control::JetGateway and sent
// on as jet/thrust_demand with a jet/keep_alive from the same loop. When demands go stale -
// by their own stamps (gateway.stale_after_s of the stack clock), by the DDS deadline of
// control/thrust_demand (150 ms), or none since startup - it trips: zero demand (jets idle,
// neutral) within 300 ms, said once, and re-arms on the next fresh demand, said once.
// Outputs not made from a fresh demand carry source_seq 0.
#include <algorithm>
#include <map>
#include <mutex>
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "control/gateway.hpp"
#include "core/input_pairing.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("jet_gateway", options);
  const auto& config = service.config();
  control::JetGateway gateway(config.stack.gateway);
  const double stale_after_s = config.stack.gateway.stale_after_s;

  // By the guidance/reference's stamp, which the demand made from it carries: unlike the
  // writer's seq it stays unique when guidance restarts (a new writer counts from 1 again).
  std::map<core::TimeNs, msg::DemandBounds> reference_bounds;
  std::optional<msg::DemandBounds> mission_bounds;
  bool tripped = true;
  bool ever_fresh = false;
  bool stopped = false;  // after the loop: the last output is the zero below
  std::string trip_reason = "no demand since startup";
  std::uint64_t trips = 0, rearms = 0, forwarded = 0, watchdog = 0, no_bounds = 0;
  core::TimeNs newest_stamp = 0, last_publish_stamp = -1;
  auto last_publish_wall = std::chrono::steady_clock::now();
  const auto wall_period = std::chrono::milliseconds(100);
  core::TriggerQueue<msg::ThrustDemand> arrived;                      // demands not yet forwarded
  const dds::Subscriber<msg::ThrustDemand>* demand_reader = nullptr;  // set once it exists
  dds::Publisher<msg::ThrustDemand> jet_writer(service.participant(),
                                               dds::topics::kJetThrustDemand);
  dds::Publisher<msg::KeepAlive> keep_alive_writer(service.participant(),
                                                   dds::topics::kJetKeepAlive);

  // Sends the fresh demands on, or, when a tick went by without one (or the held one has gone
  // stale), the watchdog output. Called under the service's compute lock, as a demand arrives
  // (Service::subscribe) and from the main loop every 10 ms.
  auto forward = [&] {
    if (stopped) return false;
    std::vector<msg::ThrustDemand> fresh;
    for (; !arrived.empty(); arrived.pop()) fresh.push_back(*arrived.front());
    std::uint64_t source_seq = 0;
    for (const msg::ThrustDemand& d : fresh) {
      std::optional<msg::DemandBounds> bounds;
      const auto it = reference_bounds.find(d.stamp_ns());
      if (it != reference_bounds.end()) bounds = it->second;
      if (!bounds) bounds = mission_bounds;
      control::DemandLimits limits{0.0, 0.0, 0.0};  // no known bounds: nothing passes
      if (bounds) {
        limits = adapter::from_msg(*bounds);
      } else if (no_bounds++ == 0) {
        service.log("demand without known phase bounds: held at zero");
      }
      gateway.receive(adapter::from_msg(d), limits, d.stamp_ns());
      newest_stamp = std::max(newest_stamp, d.stamp_ns());
      source_seq = d.seq();
      ever_fresh = true;
    }
    const core::TimeNs now = std::max(service.clock().now_ns(), newest_stamp);
    const bool wall_due = std::chrono::steady_clock::now() - last_publish_wall >= wall_period;
    // A tick went by without a demand, or the held demand has just gone stale: say so now.
    const bool stack_due =
        (last_publish_stamp >= 0 && now - last_publish_stamp >= 2 * core::kControlPeriodNs) ||
        (!tripped && ever_fresh && core::to_seconds(now - newest_stamp) > stale_after_s);
    if (fresh.empty() && !wall_due && !stack_due) return false;
    const control::GatewayOutput out = gateway.output(now);
    const bool deadline_stale = fresh.empty() && demand_reader != nullptr && demand_reader->stale();
    std::string reason;
    if (!ever_fresh) {
      reason = "no demand since startup";
    } else if (deadline_stale) {
      reason = "control/thrust_demand missed its DDS deadline";
    } else if (out.stale) {
      reason = "demand stale by its own stamp (older than " +
               std::to_string(config.stack.gateway.stale_after_s) + " s)";
    }
    if (out.rejected && !fresh.empty()) service.log("non-finite demand rejected");
    const bool trip_now = !reason.empty();
    if (trip_now && !tripped) {
      ++trips;
      service.log("TRIPPED: " + reason + " (zero demand)");
    } else if (!trip_now && tripped) {
      ++rearms;
      service.log("RE-ARMED: fresh demands again");
    }
    tripped = trip_now;
    trip_reason = reason;
    const control::Vector3 demand = tripped ? control::Vector3::Zero() : out.demand_pct;
    msg::ThrustDemand jet = adapter::to_msg(demand, now, fresh.empty() ? 0 : source_seq);
    jet_writer.publish(jet);
    msg::KeepAlive keep_alive;
    keep_alive.stamp_ns(now);
    keep_alive_writer.publish(keep_alive);
    if (fresh.empty())
      ++watchdog;
    else
      ++forwarded;
    last_publish_stamp = now;
    last_publish_wall = std::chrono::steady_clock::now();

    service.set_health(tripped ? msg::HEALTH_DEGRADED : msg::HEALTH_OK,
                       tripped ? "tripped: " + trip_reason : "armed");
    service.set_counter("trips", trips);
    service.set_counter("rearms", rearms);
    service.set_counter("forwarded", forwarded);
    service.set_counter("watchdog_outputs", watchdog);
    service.set_counter("rejected_nonfinite", static_cast<std::uint64_t>(gateway.rejected_count()));
    service.set_counter("demands_dropped", arrived.dropped());
    return false;
  };
  auto reference_options = service.control_reader_options<msg::GuidanceReference>();
  reference_options.startup_timeout = std::chrono::nanoseconds(0);
  const auto references = service.subscribe(
      dds::topics::kGuidanceReference, reference_options,
      [&](const msg::GuidanceReference& r) {
        reference_bounds[r.stamp_ns()] = r.bounds();
        while (reference_bounds.size() > 64) reference_bounds.erase(reference_bounds.begin());
      },
      [] { return false; });
  const auto mission = service.subscribe(
      dds::topics::kMissionState, service.event_reader_options<msg::MissionState>(),
      [&](const msg::MissionState& m) { mission_bounds = m.bounds(); }, [] { return false; });
  const auto demands = service.subscribe(
      dds::topics::kControlThrustDemand, service.control_reader_options<msg::ThrustDemand>(),
      [&](const msg::ThrustDemand& d) { arrived.push(d, std::chrono::steady_clock::now()); },
      forward);
  {
    const auto computing = service.compute_lock();
    demand_reader = demands.get();
  }
  service.log("ready: stale after " + std::to_string(config.stack.gateway.stale_after_s) +
              " s of the stack clock or a missed deadline");
  service.publish_health();
  service.log("TRIPPED: " + trip_reason + " (zero demand)");

  while (!service.stop().requested()) {
    const auto computing = service.next_pass(false, std::chrono::milliseconds(10));
    demands->check_startup_timeout();  // readers that compute on arrival are not polled
    forward();
    service.tick();
  }
  {
    const auto computing = service.compute_lock();
    stopped = true;
  }
  // Leave the jets at zero on a clean stop.
  msg::ThrustDemand zero = adapter::to_msg(control::Vector3::Zero(), service.clock().now_ns(), 0);
  jet_writer.publish(zero);
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args(
      "usv-jet-gateway",
      "control/thrust_demand -> jet/thrust_demand + jet/keep_alive: saturation to "
      "the phase's bounds, zero demand when demands go stale.");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-jet-gateway", [&] { return usv::run(options); });
}
