// Sensor-to-actuator latency of the process chain over DDS (DESIGN.md section 2): from the
// moment a navigation sample (sim/nav_raw) is published to the moment the thrust demand made
// from it (jet/thrust_demand) arrives at the jets' reader, through the real processes
//   nav_ingest -> auv_tracker -> guidance -> controller -> jet_gateway
// (guidance waits for the nav/state and the auv/state of the same sample)
// with the planner running beside them. This program plays the vessel: it runs the simulator
// (sim::Simulator, seeded as the stack's) in-process, is the stack's clock (sim/clock), and
// publishes sim/nav_raw, sim/auv_fix and stinger/state each tick; the jets' answer is applied
// one tick later, as usv-simulator does.
//
// Pacing: --rate nav samples per wall second, each 0.1 s of simulated time later than the last
// (a time warp of rate / 10), so that 36,000 loops take minutes instead of an hour; --rate 10
// is the vessel's real 10 Hz. Each sim/clock sample goes out --clock-lead (default half) a
// period before its nav sample: it wakes every service's main loop, and the vessel, on the wall
// clock, has no such message at the nav sample's instant (0 publishes both together, as
// usv-simulator does; the bench table shows that case too).
//
// How a demand is traced back to its sample: jet/thrust_demand.source_seq is the seq of the
// control/thrust_demand it forwards, whose stamp_ns is the stamp of the nav/state (= the
// sim/nav_raw) it was computed from (controller: stamped with the reference's time; guidance:
// the reference's stamp is its nav/state's). So the probe also reads control/thrust_demand
// and needs no extra field in the messages. Latency = arrival of the first jet/thrust_demand
// of stamp t_k - publication of sim/nav_raw t_k, both on this process's steady clock.
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "adapter/convert.hpp"
#include "adapter/stack_config.hpp"
#include "cli/args.hpp"
#include "core/cpu_latency.hpp"
#include "core/statistics.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"
#include "geodesy/geodesy.hpp"
#include "lockstep/initial.hpp"
#include "sim/simulator.hpp"
#include "support/stall_probe.hpp"

namespace usv {
namespace {

using Clock = std::chrono::steady_clock;

struct ProbeOptions {
  std::string scenario = std::string(USV_SOURCE_DIR) + "/config/scenarios/normal.yaml";
  std::string qos;
  std::string bin;  // folder of the service executables; default: this program's folder
  double rate_hz = 200.0;
  int loops = 36000;
  int warmup = 200;
  int seed = 1;
  int domain = 0;
  int rt_priority = 0;
  int cpu_latency_us = -1;            // >= 0: hold a CPU wake-up latency request for the run
  bool stages = false;                // also time the arrival of each intermediate topic
  double clock_lead = 0.5;            // the sim/clock sample's lead on sim/nav_raw, in periods
  std::string transport = "profile";  // dds::Transport of the probe and the services
};

pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive the probe
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

int run(const ProbeOptions& o) {
  const adapter::StackConfig config = adapter::load_stack_config(o.scenario, "", "");
  const lockstep::ScenarioParams& sp = config.setup.scenario.params;
  const auto seed = static_cast<std::uint64_t>(o.seed);
  const lockstep::InitialConditions initial = lockstep::draw_initial_conditions(sp, seed);
  sim::Simulator simulator(config.setup.vessel, initial.sim_params, seed);
  simulator.reset(initial.usv_eta, model::Vector3::Zero(), initial.auv_nose);
  const geodesy::LocalNed frame(config.stack.origin);
  const std::string qos = o.qos.empty() ? dds::default_qos_file() : o.qos;

  // The chain, as usv-stack starts it (without the recorder and the simulator: we are it).
  const std::filesystem::path bin = o.bin.empty()
                                        ? std::filesystem::canonical("/proc/self/exe").parent_path()
                                        : std::filesystem::path(o.bin);
  const std::vector<std::string> services{"usv-nav-ingest", "usv-auv-tracker", "usv-planner",
                                          "usv-guidance",   "usv-controller",  "usv-jet-gateway"};
  std::vector<pid_t> children;
  for (const std::string& exe : services) {
    std::vector<std::string> argv{(bin / exe).string(),
                                  "--scenario",
                                  o.scenario,
                                  "--domain",
                                  std::to_string(o.domain),
                                  "--qos",
                                  qos,
                                  "--clock",
                                  "sim"};
    argv.insert(argv.end(), {"--transport", o.transport});
    // As the systemd units run them: the 10 Hz chain under SCHED_FIFO, the planner (whose
    // searches take tens of milliseconds of CPU) at normal priority.
    if (o.rt_priority > 0 && exe != "usv-planner")
      argv.insert(argv.end(), {"--rt-priority", std::to_string(o.rt_priority)});
    children.push_back(spawn(argv));
  }
  auto stop_children = [&] {
    for (pid_t pid : children) kill(pid, SIGTERM);
    for (pid_t pid : children) waitpid(pid, nullptr, 0);
  };

  std::unique_ptr<core::CpuLatencyRequest> cpu_latency;
  if (o.cpu_latency_us >= 0) {
    try {
      cpu_latency = std::make_unique<core::CpuLatencyRequest>(o.cpu_latency_us);
    } catch (const std::runtime_error& error) {
      std::cerr << "bench_chain_latency: " << error.what() << "\n";
      return 2;
    }
    std::cerr << "bench_chain_latency: holding CPU wake-up latency <= " << o.cpu_latency_us
              << " us\n";
  }
  if (o.rt_priority > 0) {
    // The probe plays the vessel's nav system and jets: with the chain under SCHED_FIFO, so is
    // it (before its participant exists, so that the DDS threads inherit the policy).
    sched_param param{};
    param.sched_priority = std::min(o.rt_priority, 99);
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
      std::cerr << "bench_chain_latency: warning: cannot use SCHED_FIFO: normal priority\n";
    }
  }
  auto& stop = dds::StopSignal::install();
  std::mutex mutex;
  std::unordered_map<std::uint64_t, core::TimeNs> control_stamp;        // control seq -> nav stamp
  std::unordered_map<core::TimeNs, Clock::time_point> control_arrival;  // nav stamp -> when
  std::vector<std::pair<std::uint64_t, Clock::time_point>> jet_arrivals;  // control seq, when
  std::map<std::string, msg::Health> health;
  int exit_code = 0;
  {
    dds::ParticipantOptions participant_options{o.domain, qos, "usv_participant", "latency_probe"};
    participant_options.transport = dds::parse_transport(o.transport, "--transport");
    dds::Participant participant(participant_options);
    dds::Publisher<msg::NavRaw> nav_writer(participant, dds::topics::kNavRaw);
    dds::Publisher<msg::AuvFix> fix_writer(participant, dds::topics::kAuvFix);
    dds::Publisher<msg::StingerState> stinger_writer(participant, dds::topics::kStingerState);
    dds::Publisher<msg::SimClock> clock_writer(participant, dds::topics::kSimClock);
    dds::Subscriber<msg::ThrustDemand>::Options control_options;
    control_options.on_sample = [&](const msg::ThrustDemand& d) {
      const auto now = Clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      control_stamp[d.seq()] = d.stamp_ns();
      control_arrival[d.stamp_ns()] = now;
    };
    dds::Subscriber<msg::ThrustDemand> control(participant, dds::topics::kControlThrustDemand,
                                               control_options);
    model::Vector3 demand = model::Vector3::Zero();
    dds::Subscriber<msg::ThrustDemand>::Options jet_options;
    jet_options.on_sample = [&](const msg::ThrustDemand& d) {
      const auto now = Clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      if (d.source_seq() != 0) jet_arrivals.emplace_back(d.source_seq(), now);
      demand = adapter::from_msg(d);
    };
    dds::Subscriber<msg::ThrustDemand> jets(participant, dds::topics::kJetThrustDemand,
                                            jet_options);
    // --stages: when each intermediate output of loop k reaches this process (keyed by the
    // nav stamp each carries), to show which hop of the chain the time goes to. Off by
    // default: every extra reader is one more delivery for the services' writers.
    const std::vector<std::string> stage_names{"nav/state", "auv/state", "guidance/reference"};
    std::vector<std::unordered_map<core::TimeNs, Clock::time_point>> stage_arrivals(
        stage_names.size());
    auto stage_recorder = [&](std::size_t stage) {
      return [&, stage](core::TimeNs stamp) {
        const auto now = Clock::now();
        std::lock_guard<std::mutex> lock(mutex);
        stage_arrivals[stage].emplace(stamp, now);
      };
    };
    std::unique_ptr<dds::Subscriber<msg::NavState>> nav_stage;
    std::unique_ptr<dds::Subscriber<msg::AuvState>> auv_stage;
    std::unique_ptr<dds::Subscriber<msg::GuidanceReference>> reference_stage;
    if (o.stages) {
      dds::Subscriber<msg::NavState>::Options nav_options;
      nav_options.on_sample = [record = stage_recorder(0)](const msg::NavState& m) {
        record(m.stamp_ns());
      };
      nav_stage = std::make_unique<dds::Subscriber<msg::NavState>>(
          participant, dds::topics::kNavState, nav_options);
      dds::Subscriber<msg::AuvState>::Options auv_options;
      auv_options.on_sample = [record = stage_recorder(1)](const msg::AuvState& m) {
        record(m.stamp_ns());
      };
      auv_stage = std::make_unique<dds::Subscriber<msg::AuvState>>(
          participant, dds::topics::kAuvState, auv_options);
      dds::Subscriber<msg::GuidanceReference>::Options reference_options;
      reference_options.on_sample = [record = stage_recorder(2)](const msg::GuidanceReference& m) {
        record(m.stamp_ns());
      };
      reference_stage = std::make_unique<dds::Subscriber<msg::GuidanceReference>>(
          participant, dds::topics::kGuidanceReference, reference_options);
    }
    dds::Subscriber<msg::StingerCommand> stinger_commands(participant,
                                                          dds::topics::kStingerCommand);
    dds::Subscriber<msg::Health> health_reader(participant, dds::topics::kHealth);

    // Every service up, then discovery settles.
    std::set<std::string> seen;
    const auto give_up = Clock::now() + std::chrono::seconds(60);
    while (!stop.requested() && seen.size() < services.size() && Clock::now() < give_up) {
      participant.wait_for_data(std::chrono::milliseconds(50), &stop);
      for (const msg::Health& h : health_reader.take_all()) seen.insert(h.service().to_string());
    }
    if (seen.size() < services.size()) {
      std::cerr << "bench_chain_latency: only " << seen.size() << " of " << services.size()
                << " services came up\n";
      stop_children();
      return 3;
    }
    nav_writer.wait_for_readers(2, std::chrono::seconds(30), &stop);
    std::this_thread::sleep_for(std::chrono::seconds(1));

    // Unmeasured loops after the measured ones, so that the health reports (1 Hz of the stack
    // clock) cover every measured loop before the probe stops publishing (after which every
    // reader would rightly miss its deadline).
    const int cooldown = static_cast<int>(std::ceil(2.0 * o.rate_hz)) + 20;
    const int measured_end = o.warmup + o.loops;
    const int total = measured_end + cooldown;
    std::vector<Clock::time_point> sent(static_cast<std::size_t>(total));
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate_hz));
    // Machine stalls (the host stopping this virtual machine) against the stack's own misses:
    // a probe above every process of the chain, late by half a loop period or more.
    const auto loop_period_us = static_cast<long>(1e6 / o.rate_hz);
    test::StallProbe probe(std::min(99, std::max(o.rt_priority, 20) + 10),
                           std::chrono::microseconds(loop_period_us / 2),
                           std::chrono::microseconds(std::min(10'000L, loop_period_us / 2)));
    std::map<std::string, std::uint64_t> misses_seen;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> miss_reports;  // wall ns, rise
    auto wall_ns = [] {
      return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                            std::chrono::system_clock::now().time_since_epoch())
                                            .count());
    };
    // A progress line every five minutes of wall time (the one-hour run at 10 Hz), to stderr.
    const int progress_every = std::max(1, static_cast<int>(std::lround(300.0 * o.rate_hz)));
    // The clock sample wakes the main loop of every service (12 thread wakes in 6 processes).
    // Published at the nav sample's instant, as usv-simulator does, those wakes compete with
    // the chain's first hop for the cores; on the vessel (--clock wall) there is no such
    // message. --clock-lead publishes it that fraction of a period ahead instead.
    const auto clock_lead = std::chrono::duration_cast<Clock::duration>(period * o.clock_lead);
    auto publish_clock = [&](core::TimeNs stamp_ns) {
      msg::SimClock c;
      c.stamp_ns(stamp_ns);
      c.time_warp(o.rate_hz * initial.sim_params.io_period_s);
      c.paused(false);
      clock_writer.publish(c);
    };
    auto next = Clock::now();
    model::Vector3 held_demand = model::Vector3::Zero();
    double last_fraction = -1.0;
    for (int k = 0; k < total && !stop.requested(); ++k) {
      if (k > o.warmup && (k - o.warmup) % progress_every == 0 && k < measured_end) {
        std::uint64_t misses_so_far = 0;
        for (const auto& [service, misses] : misses_seen) misses_so_far += misses;
        std::fprintf(stderr, "bench_chain_latency: %d of %d loops, %llu deadline misses so far\n",
                     k - o.warmup, o.loops, static_cast<unsigned long long>(misses_so_far));
      }
      const core::TimeNs now = simulator.now();
      if (simulator.stinger_fraction() != last_fraction || k % 10 == 0) {
        msg::StingerState s;
        s.stamp_ns(now);
        s.position(adapter::to_msg(simulator.stinger_state()));
        s.submerged_fraction(simulator.stinger_fraction());
        stinger_writer.publish(s);
        last_fraction = simulator.stinger_fraction();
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
      }
      if (k == 0 || clock_lead == Clock::duration::zero()) publish_clock(now);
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
      sent[static_cast<std::size_t>(k)] = Clock::now();
      nav_writer.publish(n);

      next += period;
      std::this_thread::sleep_until(next - clock_lead);
      sim::StingerCommand command = sim::StingerCommand::kNone;
      for (const msg::StingerCommand& s : stinger_commands.take_all()) {
        command = adapter::to_sim(s.request());
      }
      for (const msg::Health& h : health_reader.take_all()) {
        std::uint64_t& seen_misses = misses_seen[h.service().to_string()];
        if (h.deadline_misses() > seen_misses) {
          miss_reports.emplace_back(wall_ns(), h.deadline_misses() - seen_misses);
          seen_misses = h.deadline_misses();
        }
        health[h.service().to_string()] = h;
      }
      // One tick of chain latency, as usv-simulator: the answer to k-1 acts over tick k.
      simulator.step(held_demand, command);
      if (clock_lead != Clock::duration::zero()) {
        publish_clock(simulator.now());
        std::this_thread::sleep_until(next);
      }
      std::lock_guard<std::mutex> lock(mutex);
      held_demand = demand;
    }

    // Trace every jet demand back to its nav sample: the first arrival per stamp counts.
    const core::TimeNs io_ns = core::from_seconds(initial.sim_params.io_period_s);
    std::vector<double> latency_ms;
    std::vector<bool> answered(static_cast<std::size_t>(total), false);
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (const auto& [control_seq, arrival] : jet_arrivals) {
        const auto it = control_stamp.find(control_seq);
        if (it == control_stamp.end()) continue;
        const core::TimeNs stamp = it->second;
        const auto k = static_cast<std::size_t>((stamp + io_ns / 2) / io_ns);
        if (k >= static_cast<std::size_t>(measured_end) || answered[k]) continue;
        answered[k] = true;
        if (static_cast<int>(k) < o.warmup) continue;
        latency_ms.push_back(std::chrono::duration<double, std::milli>(arrival - sent[k]).count());
      }
    }
    std::string stage_line;
    if (o.stages) {
      std::lock_guard<std::mutex> lock(mutex);
      auto add_stage = [&](const std::string& name,
                           const std::unordered_map<core::TimeNs, Clock::time_point>& arrivals) {
        std::vector<double> ms;
        for (const auto& [stamp, arrival] : arrivals) {
          const auto k = static_cast<std::size_t>((stamp + io_ns / 2) / io_ns);
          if (static_cast<int>(k) < o.warmup || k >= static_cast<std::size_t>(measured_end))
            continue;
          ms.push_back(std::chrono::duration<double, std::milli>(arrival - sent[k]).count());
        }
        std::sort(ms.begin(), ms.end());
        char text[160];
        std::snprintf(text, sizeof(text), "  %-22s p50 %.3f  p99 %.3f ms (%zu samples)\n",
                      name.c_str(), core::quantile_of_sorted(ms, 0.50),
                      core::quantile_of_sorted(ms, 0.99), ms.size());
        stage_line += text;
      };
      for (std::size_t i = 0; i < stage_names.size(); ++i)
        add_stage(stage_names[i], stage_arrivals[i]);
      add_stage("control/thrust_demand", control_arrival);
    }
    std::sort(latency_ms.begin(), latency_ms.end());
    int unanswered = 0;
    for (int k = o.warmup; k < measured_end; ++k)
      unanswered += answered[static_cast<std::size_t>(k)] ? 0 : 1;
    std::uint64_t misses = 0, trips = 0;
    std::string per_service;
    for (const auto& [name, h] : health) {
      misses += h.deadline_misses();
      per_service += " " + name + "=" + std::to_string(h.deadline_misses());
      if (name == "jet_gateway") {
        for (const auto& counter : h.counters()) {
          if (counter.name() == "trips") trips = counter.value();
        }
      }
    }
    const double over_period = static_cast<double>(
        std::count_if(latency_ms.begin(), latency_ms.end(), [](double ms) { return ms > 100.0; }));
    std::printf("chain latency over DDS, %d loops at %.0f Hz (time warp %.0f), seed %d\n", o.loops,
                o.rate_hz, o.rate_hz * initial.sim_params.io_period_s, o.seed);
    std::printf(
        "loops_measured=%zu unanswered=%d p50_ms=%.3f p99_ms=%.3f p999_ms=%.3f "
        "max_ms=%.3f over_100ms=%.0f deadline_misses=%llu gateway_trips=%llu\n",
        latency_ms.size(), unanswered, core::quantile_of_sorted(latency_ms, 0.50),
        core::quantile_of_sorted(latency_ms, 0.99), core::quantile_of_sorted(latency_ms, 0.999),
        latency_ms.empty() ? 0.0 : latency_ms.back(), over_period,
        static_cast<unsigned long long>(misses), static_cast<unsigned long long>(trips));
    std::printf("deadline misses by service:%s\n", per_service.c_str());
    if (o.stages) {
      std::printf("arrival at this process after the nav sample's publication, by stage:\n%s",
                  stage_line.c_str());
    }
    // A miss is counted 150 ms of stack time after the last sample and reported at the next
    // health report (1 s of stack time): within 1 s of wall time plus that of a stall.
    const std::vector<test::StallProbe::Stall> stalls = probe.stop();
    const auto window_ns =
        static_cast<std::uint64_t>(1e9 + 1e9 / (o.rate_hz * initial.sim_params.io_period_s));
    std::uint64_t after_stalls = 0;
    for (const auto& [reported_ns, rise] : miss_reports) {
      for (const test::StallProbe::Stall& stall : stalls) {
        if (stall.woke_wall_ns <= reported_ns && stall.woke_wall_ns + window_ns >= reported_ns) {
          after_stalls += rise;
          break;
        }
      }
    }
    double longest_stall_ms = 0.0;
    for (const test::StallProbe::Stall& stall : stalls)
      longest_stall_ms = std::max(longest_stall_ms, stall.late_s * 1e3);
    std::printf(
        "machine_stalls=%zu longest_stall_ms=%.1f misses_after_stalls=%llu probe_realtime=%d "
        "(a SCHED_FIFO probe above the chain, late by over %.1f ms)\n",
        stalls.size(), longest_stall_ms, static_cast<unsigned long long>(after_stalls),
        probe.realtime() ? 1 : 0, loop_period_us / 2e3);
    if (latency_ms.empty()) exit_code = 1;
  }
  stop_children();
  return exit_code;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::ProbeOptions o;
  o.domain = 90 + static_cast<int>(getpid() % 60);
  usv::cli::ArgParser args(
      "bench_chain_latency",
      "Starts nav_ingest, auv_tracker, planner, guidance, controller and jet_gateway, plays "
      "the vessel (simulator and clock) at --rate samples per second, and prints the "
      "latency from each sim/nav_raw publication to its jet/thrust_demand's arrival: "
      "p50/p99/p99.9/max, unanswered samples and the services' deadline misses.");
  args.option("--scenario", o.scenario, "scenario file", "FILE");
  args.option("--rate", o.rate_hz, "nav samples per wall second (10 = real time)", "HZ");
  args.option("--loops", o.loops, "measured loops", "N");
  args.option("--warmup", o.warmup, "loops before measuring", "N");
  args.option("--seed", o.seed, "simulator seed", "S");
  args.option("--domain", o.domain, "DDS domain id (default: one from the process id)", "ID");
  args.option("--qos", o.qos, "Fast DDS XML QoS profiles", "FILE");
  args.option("--bin", o.bin, "folder of the usv-* executables (default: this program's)", "DIR");
  args.option("--rt-priority", o.rt_priority,
              "run the services under SCHED_FIFO at this priority; 0: normal", "N");
  args.option("--cpu-latency-us", o.cpu_latency_us,
              "hold the machine's CPU wake-up latency at most this many microseconds for the run "
              "(/dev/cpu_dma_latency, as cyclictest does; it is system-wide, so it covers every "
              "hop); -1: leave it to the kernel",
              "US");
  args.option("--transport", o.transport,
              "DDS transport of the probe and the services: profile (the QoS file's shared "
              "memory and UDP, as usv-stack) or udp (loopback UDP only, as the systemd units)",
              "NAME");
  args.option("--clock-lead", o.clock_lead,
              "publish each sim/clock sample this fraction of a period before its sim/nav_raw "
              "(0: at the same instant, as usv-simulator); its wakes of every service's main "
              "loop then do not compete with the chain's first hop",
              "F");
  args.flag("--stages", o.stages,
            "also print when each intermediate topic arrives (adds readers to the chain)");
  args.parse_or_exit(argc, argv);
  if (!(o.rate_hz > 0.0) || o.rate_hz > 2000.0 || o.loops < 1 || o.warmup < 0 ||
      !(o.clock_lead >= 0.0 && o.clock_lead < 1.0)) {
    std::cerr << "bench_chain_latency: --rate in (0, 2000], --loops >= 1, --warmup >= 0, "
                 "--clock-lead in [0, 1)\n";
    return 2;
  }
  try {
    return usv::run(o);
  } catch (const std::exception& e) {
    std::cerr << "bench_chain_latency: " << e.what() << "\n";
    return 1;
  }
}
