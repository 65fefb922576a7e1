// usv-nav-ingest: the vessel's navigation (sim/nav_raw: geodetic position, NED heading, BODY
// velocities) to the stack's navigation state (nav/state) in the local NED frame with the
// origin at the AUV nose, position jumps rejected (section 5.1.4), sway and yaw rate
// low-pass filtered (section 3.3.4). One nav/state per sim/nav_raw sample, made as the
// sample arrives (on the DDS listener thread, Service::subscribe): it triggers the control
// chain.
#include <cmath>
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "control/nav_filter.hpp"
#include "core/angles.hpp"
#include "core/input_pairing.hpp"
#include "geodesy/geodesy.hpp"
#include "ingest/position_gate.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("nav_ingest", options);
  const auto& config = service.config();
  const geodesy::LocalNed frame(config.stack.origin);
  ingest::PositionJumpGate gate(config.stack.position_gate);
  control::NavIngestFilter filter(config.setup.scenario.params.nav_filter);

  dds::Publisher<msg::NavState> state_writer(service.participant(), dds::topics::kNavState);

  std::uint64_t samples = 0, rejected_jumps = 0, reinits = 0, no_fix = 0;
  double last_north = 0.0, last_east = 0.0;
  core::TriggerQueue<msg::NavRaw> pending;
  // One nav/state per sample, as it arrives (Service::subscribe), or from the main loop in
  // sync mode. Called under the service's compute lock.
  auto ingest_pending = [&] {
    for (; !pending.empty(); pending.pop()) {
      const msg::NavRaw& r = *pending.front();
      ++samples;
      const model::Vector3 ned = frame.to_ned({r.latitude_deg(), r.longitude_deg(), 0.0});
      const double psi = core::ssa(r.heading_rad());
      const bool has_fix = r.fix() != msg::FIX_NONE;
      double north = ned.x(), east = ned.y();
      if (has_fix) {
        const ingest::GatedPosition gated =
            gate.step(r.stamp_ns(), north, east, psi, r.u_mps(), r.v_mps());
        if (gated.rejected) {
          if (rejected_jumps++ == 0 || rejected_jumps % 10 == 0) {
            service.log("position jump rejected: " + std::to_string(gated.innovation_m) +
                        " m the velocities cannot explain (dead reckoning)");
          }
        }
        if (gated.reinitialised) {
          ++reinits;
          service.log("sustained position jump accepted: re-initialised");
        }
        north = gated.north_m;
        east = gated.east_m;
        last_north = north;
        last_east = east;
      } else {
        ++no_fix;
        north = last_north;
        east = last_east;
      }
      const control::VesselState filtered =
          filter.step(r.stamp_ns(), core::Pose2D{north, east, psi},
                      model::Vector3(r.u_mps(), r.v_mps(), r.r_radps()));
      msg::NavState s = adapter::to_msg(filtered, r.stamp_ns());
      s.source_seq(r.seq());
      s.position_valid(has_fix);
      s.origin_latitude_deg(config.stack.origin.latitude_deg);
      s.origin_longitude_deg(config.stack.origin.longitude_deg);
      state_writer.publish(s);
    }
    return false;
  };
  const auto raw = service.subscribe(
      dds::topics::kNavRaw, service.control_reader_options<msg::NavRaw>(),
      [&](const msg::NavRaw& r) { pending.push(r, std::chrono::steady_clock::now()); },
      ingest_pending);
  service.log("ready: origin " + std::to_string(config.stack.origin.latitude_deg) + ", " +
              std::to_string(config.stack.origin.longitude_deg));
  service.publish_health();

  while (!service.stop().requested()) {
    const auto computing = service.next_pass(false);
    raw->check_startup_timeout();  // readers that compute on arrival are not polled
    ingest_pending();
    const bool stale = raw->stale();
    service.set_health(
        stale ? msg::HEALTH_DEGRADED : (samples ? msg::HEALTH_OK : msg::HEALTH_STARTING),
        stale ? "sim/nav_raw stale: no nav/state out" : "ingesting");
    service.set_counter("nav_samples", samples);
    service.set_counter("jumps_rejected", rejected_jumps);
    service.set_counter("jump_reinits", reinits);
    service.set_counter("no_fix_samples", no_fix);
    service.set_counter("nav_dropped", pending.dropped());
    service.tick();
  }
  service.log("stopped after " + std::to_string(samples) + " samples");
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args("usv-nav-ingest",
                           "sim/nav_raw (geodetic) -> nav/state (local NED, jump-gated, low-pass "
                           "filtered sway and yaw rate), one per sample.");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-nav-ingest", [&] { return usv::run(options); });
}
