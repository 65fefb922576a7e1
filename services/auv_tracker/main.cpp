// usv-auv-tracker: the AUV's fixes (sim/auv_fix: slower than the nav rate, irregular, may drop
// out) to a tracked AUV state (auv/state) at the nav rate: one per nav/state sample, predicted
// to its stamp, with the age of the newest fix and the pose-change flag of section 6.3, made
// as the nav/state arrives (on the DDS listener thread, Service::subscribe).
#include <string>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "core/input_pairing.hpp"
#include "geodesy/geodesy.hpp"
#include "ingest/pose_change.hpp"
#include "ingest/position_gate.hpp"
#include "mission/auv_tracker.hpp"

namespace usv {
namespace {

int run(const adapter::ServiceOptions& options) {
  adapter::Service service("auv_tracker", options);
  const auto& config = service.config();
  const geodesy::LocalNed frame(config.stack.origin);
  mission::AuvTracker tracker(config.setup.scenario.params.tracker);
  ingest::PoseChangeDetector pose_change(config.stack.auv_pose_change);
  // A fix farther from the last accepted one than the AUV can drift is a jump (a bad
  // acoustic fix): dropped, unless it persists (zero velocity: the gate allows
  // max_innovation_m + speed_margin_m_s x dt).
  ingest::PositionJumpGate fix_gate(config.stack.auv_fix_gate);

  dds::Publisher<msg::AuvState> state_writer(service.participant(), dds::topics::kAuvState);

  std::uint64_t fix_count = 0, published = 0, changes = 0, fix_jumps = 0, fix_reinits = 0;
  double last_heading = 0.0;
  bool was_valid = false;
  // Fixes are gated as they arrive (the simulator sends a tick's fix before its navigation
  // sample) and count from the estimate of the first nav/state at or after their stamp
  // (AuvTracker::fix), so a nav/state that comes late never meets a newer fix. Called under
  // the service's compute lock, as is estimate_pending.
  auto apply_fix = [&](const msg::AuvFix& f) {
    const model::Vector3 ned = frame.to_ned({f.latitude_deg(), f.longitude_deg(), 0.0});
    const ingest::GatedPosition gated =
        fix_gate.step(f.stamp_ns(), ned.x(), ned.y(), 0.0, 0.0, 0.0);
    if (gated.rejected) {
      if (fix_jumps++ % 10 == 0) {
        service.log("AUV fix jump rejected: " + std::to_string(gated.innovation_m) +
                    " m from the last accepted fix");
      }
      return;
    }
    if (gated.reinitialised) {
      ++fix_reinits;
      service.log("sustained AUV fix jump accepted: re-initialised");
    }
    if (f.heading_valid()) last_heading = f.heading_rad();
    tracker.fix(f.stamp_ns(), core::Pose2D{ned.x(), ned.y(), last_heading});
    ++fix_count;
  };
  core::TriggerQueue<msg::NavState> pending;
  // One auv/state per nav/state, as it arrives (Service::subscribe), or from the main loop in
  // sync mode.
  auto estimate_pending = [&] {
    for (; !pending.empty(); pending.pop()) {
      const msg::NavState& n = *pending.front();
      const mission::AuvEstimate estimate = tracker.estimate(n.stamp_ns());
      const bool changed = estimate.valid && pose_change.update(estimate.nose);
      if (changed) ++changes;
      if (estimate.valid != was_valid) {
        service.log(estimate.valid ? "AUV track valid" : "AUV track lost: no fix within timeout");
        was_valid = estimate.valid;
      }
      msg::AuvState s = adapter::to_msg(estimate, n.stamp_ns(), changed);
      state_writer.publish(s);
      ++published;
    }
    return false;
  };
  const auto fixes =
      service.subscribe(dds::topics::kAuvFix, service.event_reader_options<msg::AuvFix>(),
                        apply_fix, estimate_pending);
  const auto nav = service.subscribe(
      dds::topics::kNavState, service.control_reader_options<msg::NavState>(),
      [&](const msg::NavState& n) { pending.push(n, std::chrono::steady_clock::now()); },
      estimate_pending);
  service.log("ready");
  service.publish_health();

  while (!service.stop().requested()) {
    const auto computing = service.next_pass(false);
    nav->check_startup_timeout();  // readers that compute on arrival are not polled
    estimate_pending();
    const bool stale = nav->stale();
    service.set_health(stale || !was_valid
                           ? (published ? msg::HEALTH_DEGRADED : msg::HEALTH_STARTING)
                           : msg::HEALTH_OK,
                       stale ? "nav/state stale: no auv/state out"
                             : (was_valid ? "tracking" : "no valid AUV fix"));
    service.set_counter("fixes", fix_count);
    service.set_counter("states", published);
    service.set_counter("pose_changes", changes);
    service.set_counter("fix_jumps_rejected", fix_jumps);
    service.set_counter("fix_jump_reinits", fix_reinits);
    service.set_counter("nav_dropped", pending.dropped());
    service.tick();
  }
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::cli::ArgParser args(
      "usv-auv-tracker",
      "sim/auv_fix (irregular AUV fixes) -> auv/state, one per nav/state sample, "
      "with fix age and pose-change flag.");
  usv::adapter::add_options(args, options);
  args.epilog("Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-auv-tracker", [&] { return usv::run(options); });
}
