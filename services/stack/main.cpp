// usv-stack: the simulation stack (DESIGN.md section 4, way 2). Starts the eight services as
// separate processes (fork/exec, the same command lines as the systemd units and the compose
// file), prints each phase change and the outcome, stops everything cleanly on SIGINT/SIGTERM
// and exits non-zero when the mission fails or a process dies unexpectedly (or, with
// --restart, brings a dead service back, up to three times each).
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "adapter/convert.hpp"
#include "adapter/service.hpp"
#include "adapter/stack_config.hpp"
#include "cli/args.hpp"
#include "dds/clock.hpp"
#include "dds/domain.hpp"
#include "dds/lossy_link.hpp"
#include "dds/participant.hpp"
#include "dds/security.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"
#include "mission/phase.hpp"

using namespace std::chrono_literals;

namespace usv {
namespace {

struct Child {
  std::string name;  // service name, e.g. "controller"
  std::vector<std::string> argv;
  pid_t pid = -1;
  int restarts = 0;
  bool running = false;
};

/// Starts a service. `udp_only`: the service talks loopback UDP only (USV_DDS_TRANSPORT=udp,
/// see dds/participant.hpp: a restart after a crash must not reuse a zombie shared-memory port).
pid_t spawn(const std::vector<std::string>& argv, bool udp_only = false) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    // A service never outlives its launcher (a killed launcher takes the stack with it).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (udp_only) ::setenv("USV_DDS_TRANSPORT", "udp", 1);
    execv(args[0], args.data());
    std::fprintf(stderr, "usv-stack: cannot run %s\n", args[0]);
    _exit(127);
  }
  return pid;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

void say(const std::string& text) { std::cout << "[usv-stack] " << text << std::endl; }

/// SIGTERM, wait up to `grace`, then SIGKILL.
void stop_child(Child& c, std::chrono::milliseconds grace) {
  if (!c.running) return;
  kill(c.pid, SIGTERM);
  const auto give_up = std::chrono::steady_clock::now() + grace;
  int status = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    if (waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      return;
    }
    std::this_thread::sleep_for(10ms);
  }
  say(c.name + " did not stop within " + std::to_string(grace.count()) + " ms: killed");
  kill(c.pid, SIGKILL);
  waitpid(c.pid, &status, 0);
  c.running = false;
}

/// The recording part a restarted recorder writes: <record>.partN.mcap.
std::string record_part(const std::string& record, int part) {
  std::filesystem::path p(record);
  const std::string ext = p.extension().string();
  p.replace_extension();
  return p.string() + ".part" + std::to_string(part) + (ext.empty() ? ".mcap" : ext);
}

/// After a disturbance - a service restarted, or the gateway tripped (its health's trips
/// counter went up) - says whether the mission RESUMED (the gateway re-armed and the phase
/// went on, or held for 3 s of stack time) or ABORTED to a safe state (the next phase is
/// RETURN, SAFE_STOP, or the mission started over: a restarted guidance has lost the
/// mission's state).
class DisturbanceWatch {
 public:
  void disturbed(const std::string& what, core::TimeNs now, mission::Phase phase,
                 std::uint32_t attempt) {
    if (pending_) {
      pending_->what += ", " + what;
      return;
    }
    pending_ = Pending{what, now, phase, attempt};
    say("DISTURBANCE at t=" + seconds_text(now) + " s in " + mission::phase_name(phase) + ": " +
        what);
  }
  /// Health of the gateway (trips) and of the simulator (ticks with the jets neutral for want
  /// of a keep-alive: the gateway itself stopped).
  void health(const msg::Health& h, core::TimeNs now, mission::Phase phase, std::uint32_t attempt) {
    const std::string service = h.service().to_string();
    const bool gateway = service == "jet_gateway";
    if (!gateway && service != "simulator") return;
    std::uint64_t count = 0;
    for (const auto& c : h.counters()) {
      if (c.name() == (gateway ? "trips" : "neutral_ticks")) count = c.value();
    }
    std::uint64_t& seen = gateway ? gateway_trips_ : neutral_ticks_;
    if (count < seen) seen = 0;  // a restarted service counts afresh
    if (count > seen && phase != mission::Phase::kIdle) {
      disturbed(gateway ? "jet_gateway tripped (zero demand)" : "jets neutral (no keep-alive)", now,
                phase, attempt);
    }
    seen = count;
    // Resumed: the gateway reports itself armed 3 s of stack time after the disturbance and
    // the phase has not changed (a change is judged by phase_changed()).
    if (gateway && pending_ && h.level() == msg::HEALTH_OK &&
        h.stamp_ns() - pending_->since >= 3 * core::kNsPerSecond && phase == pending_->phase &&
        attempt == pending_->attempt) {
      say(std::string("MISSION RESUMED after ") + pending_->what + ": still " +
          mission::phase_name(phase) + " (attempt " + std::to_string(attempt) + "), gateway armed");
      pending_.reset();
    }
  }
  void phase_changed(mission::Phase from, mission::Phase to, std::uint32_t attempt,
                     const std::string& reason) {
    if (!pending_) return;
    using mission::Phase;
    const bool started_over = to == Phase::kIdle || to == Phase::kTransit;
    if (to == Phase::kReturn || to == Phase::kSafeStop || started_over) {
      say(std::string("MISSION ABORTED to a safe state after ") + pending_->what + ": " +
          mission::phase_name(from) + " -> " + mission::phase_name(to) + " (attempt " +
          std::to_string(attempt) + "): " + reason +
          (started_over ? " (the mission starts over)" : ""));
    } else {
      say(std::string("MISSION RESUMED after ") + pending_->what + ": " +
          mission::phase_name(from) + " -> " + mission::phase_name(to) + " (attempt " +
          std::to_string(attempt) + ")");
    }
    pending_.reset();
  }

 private:
  struct Pending {
    std::string what;
    core::TimeNs since;
    mission::Phase phase;
    std::uint32_t attempt;
  };
  static std::string seconds_text(core::TimeNs t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f", core::to_seconds(t));
    return text;
  }
  std::optional<Pending> pending_;
  std::uint64_t gateway_trips_ = 0;
  std::uint64_t neutral_ticks_ = 0;
};

}  // namespace

int stack_main(int argc, char** argv) {
  std::string scenario, record, preset, stack_config = adapter::default_stack_config_file(),
                                        qos = dds::default_qos_file(),
                                        security = dds::default_security_dir();
  double time_warp = 1.0, max_wall_s = 0.0, duration_s = 0.0, startup_timeout_s = 0.0;
  int seed = 1, domain = dds::domain_id_from_env(0), rt_priority = 0;
  bool sync = false, restart = false, fault_injection = false;
  std::string without, lossy_link;
  cli::ArgParser args("usv-stack",
                      "Runs a simulated recovery through the process stack: the eight services "
                      "on loopback DDS, the simulator as the clock.");
  args.option("--scenario", scenario, "scenario file (config/scenarios/<name>.yaml)", "FILE",
              /*required=*/true);
  args.option("--time-warp", time_warp, "simulated seconds per wall second", "F");
  args.flag("--sync", sync, "synchronous: the simulator steps as soon as the chain answered");
  args.option("--seed", seed, "run seed (the lockstep runner's seed gives the same mission)", "S");
  args.option("--record", record,
              "MCAP recording (default usv-stack-<scenario>-seed<S>.mcap in the working folder)",
              "FILE");
  args.option("--preset", preset, "gain preset overriding the scenario's", "NAME");
  args.option("--config", stack_config, "service parameters (config/services/stack.yaml)", "FILE");
  args.option("--domain", domain, "DDS domain id (default $USV_DDS_DOMAIN or 0)", "ID");
  args.option("--qos", qos, "Fast DDS XML QoS profiles", "FILE");
  args.option("--security", security,
              "DDS Security folder (deploy/security/make-test-pki.sh layout): every service "
              "authenticates as itself, the launcher as usv_stack (default $USV_SECURITY_DIR; "
              "empty: off)",
              "DIR");
  args.option("--rt-priority", rt_priority,
              "run the services under SCHED_FIFO at this priority (as on the vessel); 0: normal",
              "N");
  args.flag("--restart", restart, "restart a service that dies (up to 3 times each)");
  args.option("--without", without,
              "start the stack without this service (e.g. controller): a missing upstream", "NAME");
  args.option("--startup-timeout", startup_timeout_s,
              "the services report an input that sent nothing for this long [s]; 0: their "
              "default",
              "SECONDS");
  args.flag("--fault-injection", fault_injection,
            "tests only: start the services with --fault-injection (SIGUSR1 holds a service's "
            "compute loop until SIGUSR2)");
  args.option("--lossy-link", lossy_link,
              "emulate a lossy link between all participants: LOSS,DELAY_MS,JITTER_MS of "
              "stack time (e.g. 0.1,20,20); UDP only, no shared memory (USV_LOSSY_LINK)",
              "SPEC");
  args.option("--duration", duration_s,
              "stop after this much simulated time [s] (exit 0 unless the mission failed); 0: "
              "run to the outcome",
              "SECONDS");
  args.option("--max-wall", max_wall_s, "give up after this much wall time [s]; 0: no limit",
              "SECONDS");
  args.epilog(
      "Prints each phase change and the outcome. Exit codes: 0 recovered, 1 mission failed\n"
      "(SAFE_STOP or time limit), 2 bad arguments, 3 a process died unexpectedly or could not\n"
      "start, 130 stopped by SIGINT/SIGTERM.\n"
      "Example: usv-stack --scenario config/scenarios/normal.yaml --sync --seed 1");
  args.parse_or_exit(argc, argv);
  if (time_warp <= 0.0) {
    std::cerr << "usv-stack: --time-warp must be positive\n";
    return 2;
  }

  adapter::StackConfig config;
  try {
    config = adapter::load_stack_config(scenario, preset, stack_config);
  } catch (const std::exception& e) {
    std::cerr << "usv-stack: " << e.what() << "\n";
    return 2;
  }
  const std::string scenario_name = config.setup.scenario.name;
  if (record.empty()) {
    record = "usv-stack-" + scenario_name + "-seed" + std::to_string(seed) + ".mcap";
  }
  const double time_limit_s = config.setup.scenario.params.mission.mission_timeout_s + 5.0;
  const std::filesystem::path bin = std::filesystem::canonical("/proc/self/exe").parent_path();

  std::vector<std::string> common{"--scenario", scenario, "--domain", std::to_string(domain),
                                  "--qos",      qos,      "--clock",  "sim"};
  if (!preset.empty()) common.insert(common.end(), {"--preset", preset});
  if (!stack_config.empty()) common.insert(common.end(), {"--config", stack_config});
  if (sync) common.push_back("--sync");
  if (!security.empty()) common.insert(common.end(), {"--security", security});
  if (fault_injection) common.push_back("--fault-injection");
  if (startup_timeout_s > 0.0) {
    common.insert(common.end(), {"--startup-timeout", std::to_string(startup_timeout_s)});
  }
  if (rt_priority > 0) common.insert(common.end(), {"--rt-priority", std::to_string(rt_priority)});
  auto command = [&](const std::string& exe, std::vector<std::string> extra) {
    std::vector<std::string> a{(bin / exe).string()};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  std::vector<Child> children{
      {"recorder", command("usv-recorder", {"--output", record})},
      {"nav_ingest", command("usv-nav-ingest", {})},
      {"auv_tracker", command("usv-auv-tracker", {})},
      {"planner", command("usv-planner", {})},
      {"guidance", command("usv-guidance", {})},
      {"controller", command("usv-controller", {})},
      {"jet_gateway", command("usv-jet-gateway", {})},
      {"simulator",
       command("usv-simulator", {"--seed", std::to_string(seed), "--time-warp",
                                 std::to_string(time_warp), "--wait-for-services", "7"})},
  };
  if (!without.empty()) {
    const auto omitted = std::find_if(children.begin(), children.end(),
                                      [&](const Child& c) { return c.name == without; });
    if (omitted == children.end() || without == "simulator") {
      std::cerr << "usv-stack: --without takes one of recorder, nav_ingest, auv_tracker, "
                   "planner, guidance, controller, jet_gateway; not '"
                << without << "'\n";
      return 2;
    }
    children.erase(omitted);
    children.back().argv.back() = std::to_string(children.size() - 1);  // --wait-for-services
  }
  if (!lossy_link.empty()) {
    // Every participant of the stack (the services inherit the environment, and this
    // launcher's own participant) reads it; delays are of stack time, so they shrink with the
    // time warp (in sync mode they are applied as given, in wall time).
    const double scale = sync ? 1.0 : 1.0 / time_warp;
    const std::string spec = lossy_link + "," + std::to_string(scale);
    try {
      (void)dds::LossyLinkSpec::parse(spec);
    } catch (const std::exception& e) {
      std::cerr << "usv-stack: --lossy-link: " << e.what() << "\n";
      return 2;
    }
    ::setenv(dds::LossyLinkSpec::kEnvironmentVariable, spec.c_str(), 1);
  }

  auto& stop = dds::StopSignal::install();
  int exit_code = 0;
  try {
    dds::Participant participant(
        {domain, qos, "usv_participant", "usv_stack", dds::SecurityOptions{security, ""}});
    dds::SimulatedClock clock(participant);
    dds::Subscriber<msg::MissionState> mission(participant, dds::topics::kMissionState);
    std::map<std::string, msg::Health> health;
    dds::Subscriber<msg::Health> health_reader(participant, dds::topics::kHealth);

    const auto wall_start = std::chrono::steady_clock::now();
    say("scenario " + scenario_name + ", seed " + std::to_string(seed) + ", " +
        (sync ? std::string("synchronous") : "time warp " + std::to_string(time_warp)) +
        ", domain " + std::to_string(domain) +
        (security.empty() ? std::string() : ", DDS Security from " + security) + ", recording " +
        record);
    if (const auto link = dds::LossyLinkSpec::from_environment()) {
      say("lossy link (UDP only, no shared memory): " + link->describe());
    }
    for (Child& c : children) {
      c.pid = spawn(c.argv);
      c.running = c.pid > 0;
      say("started " + c.name + " (pid " + std::to_string(c.pid) + ")");
    }

    mission::Phase phase = mission::Phase::kIdle;
    std::uint32_t attempt = 0;
    DisturbanceWatch watch;
    bool terminal = false, died = false;
    core::TimeNs terminal_at = 0;
    std::chrono::steady_clock::time_point terminal_wall, died_wall;
    std::string outcome = "not finished";
    while (true) {
      if (stop.requested()) {
        say("stop requested (signal " + std::to_string(stop.signal_number()) + ")");
        exit_code = 130;
        outcome = "stopped by signal";
        break;
      }
      participant.wait_for_data(50ms, &stop);
      for (const msg::Health& h : health_reader.take_all()) {
        health[h.service().to_string()] = h;
        if (!terminal) watch.health(h, clock.now_ns(), phase, attempt);
      }
      for (const msg::MissionState& m : mission.take_all()) {
        const mission::Phase p = adapter::from_msg(m.phase());
        if (p != phase || m.attempt() != attempt) {
          char line[256];
          std::snprintf(line, sizeof(line), "t=%7.1f s  %s -> %s (attempt %u): %s",
                        core::to_seconds(m.phase_since_ns()), mission::phase_name(phase),
                        mission::phase_name(p), m.attempt(), m.reason().c_str());
          say(line);
          watch.phase_changed(phase, p, m.attempt(), m.reason().to_string());
          phase = p;
          attempt = m.attempt();
        }
        if (mission::is_terminal(p) && !terminal) {
          terminal = true;
          terminal_at = m.phase_since_ns();
          terminal_wall = std::chrono::steady_clock::now();
        }
      }
      // Unexpected deaths.
      for (Child& c : children) {
        if (!c.running) continue;
        int status = 0;
        if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
        c.running = false;
        say(c.name + " died unexpectedly (" + describe_status(status) + ")");
        if (restart && c.name != "simulator" && c.restarts < 3) {
          ++c.restarts;
          if (c.name == "recorder") {
            // Never overwrite what the dead recorder wrote: the next part goes to a new file.
            c.argv.back() = record_part(record, c.restarts);
            say("recording continues in " + c.argv.back());
          }
          c.pid = spawn(c.argv, /*udp_only=*/true);
          c.running = c.pid > 0;
          say("restarted " + c.name + " (pid " + std::to_string(c.pid) + ", restart " +
              std::to_string(c.restarts) + ")");
          if (!terminal) watch.disturbed(c.name + " restarted", clock.now_ns(), phase, attempt);
        } else if (!died) {
          died = true;
          died_wall = std::chrono::steady_clock::now();
          outcome = c.name + " died";
        }
      }
      const auto now_wall = std::chrono::steady_clock::now();
      // After a death, let the stack show its reaction (gateway at zero) for a moment.
      if (died && now_wall - died_wall > 1500ms) {
        exit_code = 3;
        break;
      }
      if (terminal && !died &&
          (clock.now_ns() - terminal_at > 2 * core::kNsPerSecond ||
           now_wall - terminal_wall > 10s)) {
        outcome = mission::phase_name(phase);
        exit_code = phase == mission::Phase::kRecovered ? 0 : 1;
        break;
      }
      if (!terminal && !died && core::to_seconds(clock.now_ns()) > time_limit_s) {
        outcome = "time limit reached in " + std::string(mission::phase_name(phase));
        exit_code = 1;
        break;
      }
      if (duration_s > 0.0 && !terminal && !died &&
          core::to_seconds(clock.now_ns()) >= duration_s) {
        outcome = "--duration reached in " + std::string(mission::phase_name(phase));
        exit_code = 0;
        break;
      }
      if (max_wall_s > 0.0 && now_wall - wall_start > adapter::seconds(max_wall_s)) {
        outcome = "wall time limit reached in " + std::string(mission::phase_name(phase));
        exit_code = 1;
        break;
      }
    }
    const double sim_s = core::to_seconds(clock.now_ns());
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    for (const msg::Health& h : health_reader.take_all()) health[h.service().to_string()] = h;
    // Each service reports every health_period_s of wall time, so the newest report may be
    // that old (at time warp F, F times as much stack time): wait for one sent after the
    // outcome from every service before counting, so that no miss of the mission's last
    // period is left out. The world still runs meanwhile; nothing has been stopped.
    if (exit_code != 130 && !died) {
      const auto outcome_wall = std::chrono::steady_clock::now();
      const auto give_up =
          outcome_wall + 2 * adapter::seconds(config.stack.health_period_s) + 500ms;
      std::set<std::string> reported;
      while (reported.size() < health.size() && !stop.requested() &&
             std::chrono::steady_clock::now() < give_up) {
        participant.wait_for_data(50ms, &stop);
        for (const msg::Health& h : health_reader.take_all()) {
          health[h.service().to_string()] = h;
          reported.insert(h.service().to_string());
        }
      }
      if (reported.size() < health.size()) {
        say("no health report after the outcome from " +
            std::to_string(health.size() - reported.size()) +
            " service(s): their last counts stand");
      }
    }
    // Health as it stood at the outcome, before the stop perturbs anything.
    std::string misses = "deadline misses:";
    std::uint64_t total_misses = 0;
    for (const auto& [name, h] : health) {
      misses += " " + name + "=" + std::to_string(h.deadline_misses());
      total_misses += h.deadline_misses();
      if (name == "jet_gateway") {
        for (const auto& c : h.counters()) {
          if (c.name() == "trips") misses += " (gateway trips " + std::to_string(c.value()) + ")";
        }
      }
    }
    say(misses + " (total " + std::to_string(total_misses) + ")");

    // Stop: the simulator first (no more ticks), then the chain, the recorder last.
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      if (it->name == "recorder") continue;
      stop_child(*it, 3000ms);
    }
    stop_child(children.front(), 5000ms);
    char line[512];
    std::snprintf(line, sizeof(line),
                  "OUTCOME: %s, %u attempt(s), %.1f s simulated in %.1f s wall; recording %s",
                  outcome.c_str(), attempt, sim_s, wall_s,
                  std::filesystem::absolute(record).string().c_str());
    say(line);
  } catch (const std::exception& e) {
    std::cerr << "usv-stack: " << e.what() << "\n";
    for (Child& c : children) stop_child(c, 2000ms);
    return 3;
  }
  return exit_code;
}

}  // namespace usv

int main(int argc, char** argv) { return usv::stack_main(argc, argv); }
