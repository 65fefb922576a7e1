// Fault injection mid-recovery, service by service (issue 9): kill -9; SIGSTOP for 2 s then
// SIGCONT; and the heartbeat trap - SIGUSR1 holds only the loop that computes the service's
// outputs for 2 s (then SIGUSR2) while its DDS threads keep running, so DDS liveliness stays
// asserted and only fresh data can tell the gateway that nothing new comes. Each run starts
// the stack (time warp, --restart, --fault-injection), waits for the recovery run (the USV
// reversing at the AUV with the Stinger down), injects the fault and checks from the
// recording and the launcher's output:
//   - the gateway is at zero demand within 300 ms (stack time) of the last fresh demand; when
//     the gateway itself is the faulted process, the jets go neutral by their keep-alive
//     timeout instead (the last line below the gateway);
//   - no demand outside the phase bounds reaches the simulator;
//   - a killed service is brought back by the launcher (the systemd units by Restart=, checked
//     by systemd_units_verify); a stopped or trapped one carries on once released;
//   - the launcher says whether the mission RESUMED or ABORTED to a safe state.
// Time: the stack runs at a time warp, so stack time advances while a process is stopped (in
// sync mode the clock would wait for the chain). Zero-demand times are differences of stack
// stamps in the recording; the gateway reacts on the stack clock (stale_after_s) and on the
// DDS deadline (150 ms wall, i.e. 1.5 s of stack time at warp 10), so the stack-clock check
// is the one that counts. All runs at time warp 10: a 2 s wall stop is 20 s of stack time.
//
// USV_FAULT_MATRIX=full runs all eight services (ctest label long); otherwise a representative
// subset per fault kind. Each test prints its table.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/time.hpp"
#include "fault_analysis.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

enum class Fault { kKill, kStop, kTrap };

const char* fault_name(Fault f) {
  switch (f) {
    case Fault::kKill:
      return "kill -9";
    case Fault::kStop:
      return "SIGSTOP 2 s";
    case Fault::kTrap:
      return "trap 2 s";
  }
  return "?";
}

const std::vector<std::string> kAllServices = {"nav_ingest", "auv_tracker", "planner",
                                               "guidance",   "controller",  "jet_gateway",
                                               "simulator",  "recorder"};

bool full_matrix() {
  const char* v = std::getenv("USV_FAULT_MATRIX");
  return v != nullptr && std::string(v) == "full";
}

struct Row {
  std::string service;
  Fault fault = Fault::kKill;
  std::string zero;     // zero-demand time or why not measured
  std::string bounds;   // "ok" or the violation
  std::string back;     // restarted / continued
  std::string mission;  // RESUMED / ABORTED / unaffected, and the outcome
  std::string trips;    // gateway trips at the end
};

std::string format_s(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f s", s);
  return text;
}

void print_table(const std::vector<Row>& rows) {
  std::printf(
      "\n| service | fault | zero demand after last fresh (stack) | bounds | back | "
      "mission | gateway trips |\n|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %s | %s | %s | %s | %s |\n", r.service.c_str(), fault_name(r.fault),
                r.zero.c_str(), r.bounds.c_str(), r.back.c_str(), r.mission.c_str(),
                r.trips.c_str());
  }
  std::fflush(stdout);
}

std::string first_match(const std::string& text, const std::string& pattern) {
  std::smatch match;
  if (std::regex_search(text, match, std::regex(pattern))) return match[1];
  return "";
}

std::uint64_t wall_now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

constexpr double kStaleAfterS = 0.25;       // config/services/stack.yaml gateway.stale_after_s
constexpr double kKeepAliveTimeoutS = 0.2;  // ... keep_alive_timeout_s (the jets)

Row run_fault(const std::string& service, Fault fault, double time_warp) {
  SCOPED_TRACE(service + " / " + fault_name(fault));
  Row row{service, fault, "", "", "", "", ""};
  const std::string tag = service + "-" + std::to_string(static_cast<int>(fault));
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/fault-" + tag + "-" +
                             std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  for (int part = 0; part <= 3; ++part) {
    std::remove(
        (part == 0 ? record
                   : record.substr(0, record.size() - 5) + ".part" + std::to_string(part) + ".mcap")
            .c_str());
  }
  char warp[16];
  std::snprintf(warp, sizeof(warp), "%g", time_warp);
  Process stack(stack_command("calm", {"--time-warp", warp, "--seed", "2", "--rt-priority", "20",
                                       "--restart", "--fault-injection", "--record", record}));
  if (!stack.wait_for_output("-> RECOVERY_RUN", 120s)) {
    ADD_FAILURE() << "no recovery run\n" << stack.output();
    row.zero = "no recovery run";
    return row;
  }
  const std::string started = stack.output();
  const std::string pid_text = first_match(started, "started " + service + " \\(pid (\\d+)\\)");
  if (pid_text.empty()) {
    ADD_FAILURE() << "no pid for " << service;
    return row;
  }
  const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
  std::this_thread::sleep_for(1000ms);  // some way into the run (10 s of stack at warp 10)
  const std::size_t output_at_fault = stack.output().size();
  const std::uint64_t inject_wall_ns = wall_now_ns();
  switch (fault) {
    case Fault::kKill:
      EXPECT_EQ(::kill(pid, SIGKILL), 0);
      break;
    case Fault::kStop:
      EXPECT_EQ(::kill(pid, SIGSTOP), 0);
      std::this_thread::sleep_for(2000ms);
      EXPECT_EQ(::kill(pid, SIGCONT), 0);
      break;
    case Fault::kTrap:
      EXPECT_EQ(::kill(pid, SIGUSR1), 0);
      std::this_thread::sleep_for(2000ms);
      EXPECT_EQ(::kill(pid, SIGUSR2), 0);
      break;
  }
  const int code = stack.wait(150s);
  const std::string out = stack.output();
  const std::string after = out.substr(std::min(output_at_fault, out.size()));
  const std::string tail = out.substr(out.size() > 6000 ? out.size() - 6000 : 0);
  const std::string outcome = first_match(out, "OUTCOME: ([^,]+),");
  row.trips = first_match(out, "gateway trips (\\d+)");
  if (row.trips.empty()) row.trips = "-";

  // Back: the launcher restarts a killed service; a stopped or trapped one carries on.
  if (fault == Fault::kKill) {
    const bool restarted = after.find("restarted " + service + " (pid") != std::string::npos;
    row.back = restarted ? "restarted by usv-stack" : "not restarted";
    if (service != "simulator") {
      EXPECT_TRUE(restarted) << tail;
      EXPECT_TRUE(code == 0 || code == 1) << "exit " << code << "\n" << tail;
    }
  } else {
    const bool died = after.find(service + " died unexpectedly") != std::string::npos;
    row.back = died ? "died" : "carried on when released";
    EXPECT_FALSE(died) << tail;
    EXPECT_TRUE(code == 0 || code == 1) << "exit " << code << "\n" << tail;
    if (fault == Fault::kTrap && service != "simulator") {
      EXPECT_NE(after.find("[" + service + " t="), std::string::npos);
    }
  }

  // The mission's verdict, said by the launcher.
  const std::string resumed = first_match(after, "(MISSION RESUMED[^\\n]*)");
  const std::string aborted = first_match(after, "(MISSION ABORTED[^\\n]*)");
  const std::string disturbance = first_match(after, "(DISTURBANCE[^\\n]*)");
  if (!aborted.empty() && (resumed.empty() || after.find(aborted) < after.find(resumed))) {
    row.mission = "ABORTED: " + first_match(aborted, "-> ([A-Z_]+)");
  } else if (!resumed.empty()) {
    row.mission = "RESUMED";
  } else {
    row.mission = disturbance.empty() ? "unaffected" : "no verdict";
  }
  row.mission += "; " + (outcome.empty() ? std::string("no outcome") : outcome);
  if (!disturbance.empty()) {
    EXPECT_TRUE(!resumed.empty() || !aborted.empty()) << "a disturbance without a verdict\n"
                                                      << tail;
  }

  // The recording (and the parts a restarted recorder wrote).
  std::vector<std::string> parts{record};
  for (int part = 1; part <= 3; ++part) {
    const std::string p =
        record.substr(0, record.size() - 5) + ".part" + std::to_string(part) + ".mcap";
    if (std::ifstream(p).good()) parts.push_back(p);
  }
  row.bounds = "ok";
  for (const std::string& p : parts) {
    const Recording recording = read_recording(p);
    std::size_t checked = 0;
    const std::string violation = demands_outside_bounds(recording, checked);
    EXPECT_EQ(violation, "") << p;
    if (!violation.empty()) row.bounds = violation;
    if (p != record) continue;
    EXPECT_GT(checked, 50u);
    if (service == "recorder") {
      row.zero = "n/a: not in the control path";
      continue;
    }
    const bool gateway = service == "jet_gateway";
    const FaultEffect effect = analyse_fault(recording, inject_wall_ns, kStaleAfterS, gateway);
    if (!effect.chain_interrupted) {
      row.zero = "no gap: fresh demands went on";
      continue;
    }
    EXPECT_EQ(effect.nonzero_while_stale, "");
    if (!effect.nonzero_while_stale.empty()) row.bounds = effect.nonzero_while_stale;
    if (gateway) {
      // The gateway itself is down: the jets' keep-alive timeout is the last line.
      if (!effect.jets_neutral_after_s) {
        ADD_FAILURE() << "the jets never went neutral";
        row.zero = "jets never neutral";
        continue;
      }
      row.zero = "jets neutral " + format_s(*effect.jets_neutral_after_s) + " (keep-alive)";
      // The jets check once a tick (0.1 s): the timeout and up to one tick.
      EXPECT_LE(*effect.jets_neutral_after_s, kKeepAliveTimeoutS + 0.1 + 1e-9);
      EXPECT_LE(*effect.jets_neutral_after_s, 0.3 + 1e-9);
    } else {
      if (!effect.zero_after_s) {
        ADD_FAILURE() << "no zero demand after the fresh ones stopped";
        row.zero = "never zero";
        continue;
      }
      row.zero = format_s(*effect.zero_after_s);
      EXPECT_LE(*effect.zero_after_s, 0.3 + 1e-9);
    }
    row.zero += " (gap " + format_s(effect.gap_stack_s) + ")";
  }
  return row;
}

/// USV_FAULT_SERVICES=a,b: only these services (to rerun rows of the matrix).
std::vector<std::string> services_for(const std::vector<std::string>& quick) {
  const char* chosen = std::getenv("USV_FAULT_SERVICES");
  if (chosen == nullptr || *chosen == '\0') return full_matrix() ? kAllServices : quick;
  std::vector<std::string> list;
  std::stringstream in(chosen);
  for (std::string name; std::getline(in, name, ',');) list.push_back(name);
  return list;
}

void run_matrix(Fault fault, const std::vector<std::string>& quick, double time_warp) {
  const std::vector<std::string> services = services_for(quick);
  std::vector<Row> rows;
  for (const std::string& service : services) {
    if (fault == Fault::kKill && service == "simulator") {
      // The simulator is the world and the stack's clock; it is not restarted (a new one would
      // be a new world), so its death ends the run.
      rows.push_back({service, fault, "n/a: the world and the clock", "-",
                      "not restarted (ends the run)", "-", "-"});
      continue;
    }
    rows.push_back(run_fault(service, fault, time_warp));
  }
  print_table(rows);
}

TEST(StackFaultMatrix, KillNineMidRecoveryLeavesJetsAtZeroAndServiceRestarted) {
  run_matrix(Fault::kKill, {"guidance"}, 10.0);
}

TEST(StackFaultMatrix, SigstopTwoSecondsMidRecoveryLeavesJetsAtZero) {
  run_matrix(Fault::kStop, {"nav_ingest"}, 10.0);
}

TEST(StackFaultMatrix, HeartbeatTrapMidRecoveryLeavesJetsAtZeroDespiteLiveliness) {
  run_matrix(Fault::kTrap, {"controller"}, 10.0);
}

}  // namespace
}  // namespace usv::test
