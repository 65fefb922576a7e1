// usv-simulator: usv::sim::Simulator as the vessel's systems and the stack's clock. Each tick
// it publishes what the vessel would: the navigation solution (sim/nav_raw: geodetic
// position, NED heading, BODY velocities), AUV fixes when one is taken (sim/auv_fix), the jets'
// feedback (jet/status), the Stinger (stinger/state), and for evaluation sim/truth and the
// clock (sim/clock). It then applies the gateway's newest jet/thrust_demand (zero when the
// keep-alive stops, as the jets do) and the newest stinger/command for one io period.
// Pacing: real time, a time-warp factor, or synchronous (--sync): step as soon as the chain
// answered tick k, i.e. a jet/thrust_demand made from a fresh demand stamped >= t_k arrived.
#include <chrono>
#include <cstdio>
#include <set>
#include <string>
#include <thread>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "geodesy/geodesy.hpp"
#include "lockstep/initial.hpp"
#include "sim/simulator.hpp"

namespace usv {
namespace {

struct SimOptions {
  int seed = 1;
  double time_warp = 1.0;
  int wait_for_services = 0;
  double duration_s = -1.0;
  double settle_s = 1.0;
};

msg::JetFeedback feedback(const sim::JetState& jets, int side) {
  msg::JetFeedback f;
  f.rpm(jets.rpm[side]);
  f.nozzle_pct(jets.nozzle[side]);
  f.bucket_pct(jets.bucket[side]);
  return f;
}

int run(const adapter::ServiceOptions& options, const SimOptions& so) {
  if (!(so.time_warp > 0.0) || so.time_warp > 1000.0) {
    throw config::ConfigError("--time-warp must be in (0, 1000], not " +
                              std::to_string(so.time_warp));
  }
  adapter::ServiceOptions own = options;
  own.clock = "wall";  // the simulator is the clock; its log uses its own time below
  adapter::Service service("simulator", own);
  const auto& config = service.config();
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  const auto seed = static_cast<std::uint64_t>(so.seed);
  const lockstep::InitialConditions initial = lockstep::draw_initial_conditions(sp, seed);
  sim::Simulator simulator(config.setup.vessel, initial.sim_params, seed);
  simulator.reset(initial.usv_eta, model::Vector3::Zero(), initial.auv_nose);
  const geodesy::LocalNed frame(config.stack.origin);
  const double time_limit_s =
      so.duration_s > 0.0 ? so.duration_s : sp.mission.mission_timeout_s + 5.0;

  auto& p = service.participant();
  dds::Publisher<msg::NavRaw> nav_writer(p, dds::topics::kNavRaw);
  const std::string event_profile = options.sync ? "event_writer_sync" : "";
  dds::Publisher<msg::AuvFix> fix_writer(p, dds::topics::kAuvFix, event_profile);
  dds::Publisher<msg::JetStatus> jet_status_writer(p, dds::topics::kJetStatus);
  dds::Publisher<msg::StingerState> stinger_writer(p, dds::topics::kStingerState, event_profile);
  dds::Publisher<msg::SimTruth> truth_writer(p, dds::topics::kSimTruth);
  dds::Publisher<msg::SimClock> clock_writer(p, dds::topics::kSimClock);
  // The simulator's service clock is the wall clock, but it is the stack's clock: its readers
  // check stamps against the simulated time.
  auto simulated_now = [&simulator, warp = options.sync ? 1.0 : so.time_warp] {
    return std::optional<dds::SampleGate::Now>(dds::SampleGate::Now{simulator.now(), warp});
  };
  auto demand_options = service.control_reader_options<msg::ThrustDemand>();
  demand_options.startup_timeout = std::chrono::nanoseconds(0);
  demand_options.now = simulated_now;
  dds::Subscriber<msg::ThrustDemand> demands(p, dds::topics::kJetThrustDemand, demand_options);
  auto keep_alive_options = service.control_reader_options<msg::KeepAlive>();
  keep_alive_options.startup_timeout = std::chrono::nanoseconds(0);
  keep_alive_options.now = simulated_now;
  dds::Subscriber<msg::KeepAlive> keep_alives(p, dds::topics::kJetKeepAlive, keep_alive_options);
  auto stinger_options = service.event_reader_options<msg::StingerCommand>();
  stinger_options.now = simulated_now;
  dds::Subscriber<msg::StingerCommand> stinger_commands(p, dds::topics::kStingerCommand,
                                                        stinger_options);
  auto health_options = service.event_reader_options<msg::Health>();
  health_options.gate = {};  // seq only: services stamp health with clocks of their own
  health_options.now = nullptr;
  dds::Subscriber<msg::Health> health(p, dds::topics::kHealth, health_options);

  auto log = [&](const std::string& text) {
    std::printf("[simulator t=%.1f] %s\n", core::to_seconds(simulator.now()), text.c_str());
    std::fflush(stdout);
  };
  log("seed " + std::to_string(seed) + ", USV " + std::to_string(initial.start_distance_m) +
      " m from the AUV; " +
      (options.sync ? std::string("synchronous") : "time warp " + std::to_string(so.time_warp)));
  service.publish_health();

  // Startup: every service of the stack up (their health reports), then discovery settles.
  if (so.wait_for_services > 0) {
    log("waiting for the health reports of " + std::to_string(so.wait_for_services) +
        " services on health");
    std::set<std::string> seen;
    while (!service.stop().requested() && static_cast<int>(seen.size()) < so.wait_for_services) {
      p.wait_for_data(std::chrono::milliseconds(50), &service.stop());
      for (const msg::Health& h : health.take_all()) {
        if (h.service().to_string() != "simulator") seen.insert(h.service().to_string());
      }
    }
    log("all " + std::to_string(seen.size()) + " services up");
  }
  log("waiting for a reader of sim/nav_raw (nav_ingest)");
  if (!nav_writer.wait_for_readers(1, adapter::seconds(30), &service.stop()) &&
      !service.stop().requested()) {
    log("no reader of sim/nav_raw within 30 s: starting anyway");
  }
  std::this_thread::sleep_for(adapter::seconds(so.settle_s));

  const double dt = initial.sim_params.io_period_s;
  const auto wall_tick = adapter::seconds(dt / so.time_warp);
  const auto chain_timeout = adapter::seconds(config.stack.sync.chain_timeout_s);
  const auto keep_alive_timeout = core::from_seconds(config.stack.keep_alive_timeout_s);
  auto next_wall = std::chrono::steady_clock::now();
  model::Vector3 demand = model::Vector3::Zero();       // newest from the gateway
  model::Vector3 held_demand = model::Vector3::Zero();  // the chain's answer to tick k-1
  sim::StingerCommand held_command = sim::StingerCommand::kNone;
  core::TimeNs last_keep_alive_ns = -1;
  std::size_t contacts_sent = 0;
  double last_fraction = -1.0;
  core::TimeNs last_stinger_report = -1;
  std::uint64_t chain_timeouts = 0, ticks = 0, neutral_ticks = 0;
  bool neutral = false;

  while (!service.stop().requested()) {
    service.hold_if_trapped();  // the world and the clock stop; DDS stays up
    const core::TimeNs now = simulator.now();
    // Tick k's outputs. Events first, acknowledged in sync mode, so that the chain sees the
    // fix and the Stinger of tick k when nav_raw k triggers it (as the lockstep runner does).
    bool events_sent = false;
    if (simulator.stinger_fraction() != last_fraction || last_stinger_report < 0 ||
        now - last_stinger_report >= core::kNsPerSecond) {
      msg::StingerState s;
      s.stamp_ns(now);
      s.position(adapter::to_msg(simulator.stinger_state()));
      s.submerged_fraction(simulator.stinger_fraction());
      stinger_writer.publish(s);
      last_fraction = simulator.stinger_fraction();
      last_stinger_report = now;
      events_sent = true;
    }
    if (const auto fix = simulator.auv_fix()) {
      const geodesy::GeodeticPosition g = frame.to_geodetic(fix->nose.x_m, fix->nose.y_m);
      msg::AuvFix f;
      f.stamp_ns(fix->stamp_ns);
      f.latitude_deg(g.latitude_deg);
      f.longitude_deg(g.longitude_deg);
      f.heading_rad(fix->nose.psi_rad);
      f.heading_valid(true);
      f.position_std_m(0.0);
      fix_writer.publish(f);
      events_sent = true;
    }
    if (events_sent && options.sync) {
      const eprosima::fastrtps::Duration_t ack_timeout(1, 0);
      stinger_writer.native()->wait_for_acknowledgments(ack_timeout);
      fix_writer.native()->wait_for_acknowledgments(ack_timeout);
    }
    {
      msg::SimTruth t;
      t.stamp_ns(now);
      const model::Vector3 eta = simulator.usv_eta();
      const model::Vector3 nu = simulator.usv_nu();
      msg::Pose2D usv_pose;
      usv_pose.x_m(eta.x());
      usv_pose.y_m(eta.y());
      usv_pose.psi_rad(eta.z());
      t.usv_eta(usv_pose);
      t.usv_u_mps(nu.x());
      t.usv_v_mps(nu.y());
      t.usv_r_radps(nu.z());
      msg::Pose2D auv_pose;
      auv_pose.x_m(simulator.auv_nose().x_m);
      auv_pose.y_m(simulator.auv_nose().y_m);
      auv_pose.psi_rad(simulator.auv_nose().psi_rad);
      t.auv_pose(auv_pose);
      msg::Point2D tip;
      tip.x_m(simulator.stinger_tip_ned().x());
      tip.y_m(simulator.stinger_tip_ned().y());
      t.stinger_tip(tip);
      t.stinger_submerged_fraction(simulator.stinger_fraction());
      const auto& contacts = simulator.contacts();
      for (; contacts_sent < contacts.size() && t.contacts().size() < 8; ++contacts_sent) {
        const sim::ContactEvent& e = contacts[contacts_sent];
        msg::ContactEvent c;
        c.stamp_ns(e.t_ns);
        c.lateral_error_m(e.sideways_error_m);
        c.closing_speed_mps(e.closing_speed_ms);
        c.captured(e.outcome == sim::ContactOutcome::kLatched);
        t.contacts().push_back(c);
        log(std::string("contact: ") + (c.captured() ? "latched" : "not latched") +
            ", sideways error " + std::to_string(e.sideways_error_m) + " m");
      }
      truth_writer.publish(t);
    }
    {
      msg::SimClock c;
      c.stamp_ns(now);
      c.time_warp(options.sync ? 0.0 : so.time_warp);
      c.paused(false);
      clock_writer.publish(c);
    }
    {
      const sim::NavMeasurement nav = simulator.navigation();
      const geodesy::GeodeticPosition g = frame.to_geodetic(nav.eta.x(), nav.eta.y());
      msg::NavRaw n;
      n.stamp_ns(nav.stamp_ns);
      n.latitude_deg(g.latitude_deg);
      n.longitude_deg(g.longitude_deg);
      n.heading_rad(nav.eta.z());
      n.u_mps(nav.nu.x());
      n.v_mps(nav.nu.y());
      n.r_radps(nav.nu.z());
      n.fix(msg::FIX_RTK);
      n.position_std_m(0.02);
      nav_writer.publish(n);
    }
    ++ticks;
    if (core::to_seconds(now) >= time_limit_s) {
      log("time limit reached: simulation ends");
      break;
    }

    // Wait for the chain (sync) or the wall clock (real time / time warp).
    bool have_fresh = false;
    if (options.sync) {
      const auto give_up = std::chrono::steady_clock::now() + chain_timeout;
      while (!service.stop().requested() && std::chrono::steady_clock::now() < give_up) {
        p.wait_for_data(std::chrono::milliseconds(5), &service.stop());
        for (const msg::ThrustDemand& d : demands.take_all()) {
          demand = adapter::from_msg(d);
          last_keep_alive_ns = std::max(last_keep_alive_ns, d.stamp_ns());
          if (d.source_seq() != 0 && d.stamp_ns() >= now) have_fresh = true;
        }
        if (have_fresh) break;
      }
      if (!have_fresh && !service.stop().requested()) {
        if (chain_timeouts++ % 10 == 0) log("chain did not answer in time: stepping on");
      }
    } else {
      next_wall += wall_tick;
      // After a stall (the process stopped, the machine busy) go on from now rather than
      // catch up at full speed: a burst of ticks the chain cannot follow is a fault of its own.
      const auto wall_now = std::chrono::steady_clock::now();
      if (wall_now > next_wall + wall_tick) next_wall = wall_now;
      std::this_thread::sleep_until(next_wall);
      for (const msg::ThrustDemand& d : demands.take_all()) {
        demand = adapter::from_msg(d);
        last_keep_alive_ns = std::max(last_keep_alive_ns, d.stamp_ns());
      }
    }
    for (const msg::KeepAlive& k : keep_alives.take_all()) {
      last_keep_alive_ns = std::max(last_keep_alive_ns, k.stamp_ns());
    }
    // The jets fall back to neutral without the keep-alive (as /hamjet/vehicle_keep_alive).
    // Both of the gateway's outputs of a tick prove it alive (they leave the same loop), so one
    // lost datagram of a lossy link does not idle the jets; a dead gateway idles them within
    // keep_alive_timeout_s plus one tick.
    const bool neutral_now =
        last_keep_alive_ns < 0 || now - last_keep_alive_ns > keep_alive_timeout;
    if (neutral_now != neutral) {
      log(neutral_now ? "no keep-alive: jets neutral" : "keep-alive present: jets follow demands");
      neutral = neutral_now;
    }
    if (neutral) ++neutral_ticks;
    {
      // The jets as they are from now on: stamped with the time from which the step applies
      // them, so a dead gateway's trip shows in jet/status when it acts.
      const sim::JetState jets = simulator.jets();
      msg::JetStatus j;
      j.stamp_ns(now);
      j.port(feedback(jets, 0));
      j.starboard(feedback(jets, 1));
      j.armed(!neutral);
      j.tripped(neutral);
      j.reason(neutral ? "no keep-alive: jets neutral" : "");
      jet_status_writer.publish(j);
    }
    sim::StingerCommand command = sim::StingerCommand::kNone;
    for (const msg::StingerCommand& c : stinger_commands.take_all()) {
      command = adapter::to_sim(c.request());
    }
    // One tick of chain latency (DESIGN.md section 2, as the lockstep runner): what the chain
    // made from sample k acts from tick k+1; the actuator delay comes on top, in the core.
    simulator.step(neutral ? model::Vector3::Zero() : held_demand, held_command);
    held_demand = demand;
    held_command = command;
    service.set_health(msg::HEALTH_OK,
                       "t = " + std::to_string(core::to_seconds(simulator.now())) + " s");
    service.set_counter("ticks", ticks);
    service.set_counter("chain_timeouts", chain_timeouts);
    service.set_counter("neutral_ticks", neutral_ticks);
    service.tick();
  }
  log("stopped after " + std::to_string(ticks) + " ticks, " + std::to_string(chain_timeouts) +
      " chain timeouts");
  // Keep answering until told to stop, so the stack can read the end (the launcher stops us).
  while (!service.stop().requested()) {
    service.stop().wait_for(std::chrono::milliseconds(200));
    service.tick();
  }
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  usv::SimOptions so;
  usv::cli::ArgParser args(
      "usv-simulator",
      "The vessel, the AUV and the jets simulated (usv::sim::Simulator), speaking "
      "the vessel's topics; the stack's clock.");
  usv::adapter::add_options(args, options);
  args.option("--seed", so.seed, "run seed (initial conditions and effects, as lockstep)", "S");
  args.option("--time-warp", so.time_warp,
              "simulated seconds per wall second (ignored with --sync)", "F");
  args.option("--wait-for-services", so.wait_for_services,
              "before the first tick, wait for health reports of this many other services", "N");
  args.option("--duration", so.duration_s,
              "simulated time limit [s]; default mission_timeout_s + 5 of the scenario", "SECONDS");
  args.option("--settle", so.settle_s, "wall time for discovery to settle before tick 0 [s]",
              "SECONDS");
  args.epilog(
      "With --sync the simulator steps as soon as the chain answered the tick; otherwise it\n"
      "paces itself at --time-warp times real time.\n"
      "Exit codes: 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 bad arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-simulator", [&] { return usv::run(options, so); });
}
