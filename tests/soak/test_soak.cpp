// Soak of the process stack: usv-stack --sync on the soak scenario (a mission that keeps
// retrying) for USV_SOAK_SIM_S simulated seconds (default 420; the `soak` target runs 7300).
// Every process of the stack (the launcher and its eight services) is sampled once a wall
// second: resident memory (VmRSS of /proc/PID/status), open file descriptors (/proc/PID/fd)
// and the shared-memory files it maps or holds open under /dev/shm (Fast DDS's fastrtps_*
// segments and port files). After warm-up (half the run, at most 600 s simulated) no process
// may grow its memory by 5 % or more, nor hold more file descriptors at the end than after
// warm-up; once the stack has stopped, none of the shared-memory files it used may remain.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "core/time.hpp"
#include "dds/clock.hpp"
#include "dds/participant.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

struct Usage {
  long rss_kb = -1;
  int fds = -1;
};

/// VmRSS and the number of open file descriptors of `pid`; rss_kb -1 if it is gone.
Usage usage_of(pid_t pid) {
  Usage u;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) u.rss_kb = std::stol(line.substr(6));
  }
  std::error_code ec;
  int fds = 0;
  for (std::filesystem::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec), end;
       !ec && it != end; it.increment(ec)) {
    ++fds;
  }
  if (!ec) u.fds = fds;
  return u;
}

/// The /dev/shm files `pid` maps or holds open.
std::set<std::string> shm_files_of(pid_t pid) {
  std::set<std::string> files;
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    const auto deleted = path.find(" (deleted)");
    if (deleted != std::string::npos) path.erase(deleted);
    files.insert(path);
  }
  std::error_code ec;
  for (std::filesystem::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec), end;
       !ec && it != end; it.increment(ec)) {
    std::error_code link_ec;
    const std::string target = std::filesystem::read_symlink(it->path(), link_ec).string();
    if (!link_ec && target.rfind("/dev/shm/", 0) == 0) files.insert(target);
  }
  return files;
}

pid_t parent_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');  // the command name may contain spaces
  if (close == std::string::npos) return -1;
  std::istringstream rest(text.substr(close + 2));
  char state = 0;
  pid_t ppid = -1;
  rest >> state >> ppid;
  return ppid;
}

double soak_sim_seconds() {
  const char* text = std::getenv("USV_SOAK_SIM_S");
  return text != nullptr && *text != '\0' ? std::atof(text) : 420.0;
}

TEST(Soak, StackKeepsMemoryFlatAndLeaksNoFileDescriptorsOrSharedMemory) {
  const double duration_s = soak_sim_seconds();
  ASSERT_GE(duration_s, 200.0) << "USV_SOAK_SIM_S: at least one attempt cycle";
  const double warmup_s = std::min(600.0, duration_s / 2.0);
  const int domain = dds::domain_id_for_this_process();
  const std::string record =
      std::string(USV_BINARY_DIR) + "/tests/soak-" + std::to_string(domain) + ".mcap";
  const auto wall_start = std::chrono::steady_clock::now();

  // Shared-memory files already there (a process killed earlier, in a test or by hand, leaves
  // its Fast DDS files behind; a participant of this stack may map one again): not this
  // stack's leak.
  std::set<std::string> shm_before;
  {
    std::error_code ec;
    for (std::filesystem::directory_iterator it("/dev/shm", ec), end; !ec && it != end;
         it.increment(ec)) {
      shm_before.insert(it->path().string());
    }
  }
  // The test's own participant reads the stack clock (sim/clock) to place the samples.
  dds::Participant participant({domain, kConfig + "qos/usv_qos.xml", "usv_participant", "soak"});
  dds::SimulatedClock clock(participant);

  // Synchronous mode runs well above real time; at real time something is wrong.
  Process stack(
      stack_command("soak", {"--sync", "--seed", "1", "--duration", std::to_string(duration_s),
                             "--max-wall", std::to_string(duration_s), "--record", record}));
  std::map<std::string, pid_t> pids;
  const std::regex started("started (\\w+) \\(pid (\\d+)\\)");
  ASSERT_TRUE(stack.wait_for_output("started simulator", 30s)) << stack.output();
  const std::string head = stack.output();
  for (std::sregex_iterator it(head.begin(), head.end(), started), end; it != end; ++it) {
    pids[(*it)[1]] = static_cast<pid_t>(std::stol((*it)[2]));
  }
  ASSERT_EQ(pids.size(), 8u) << head;
  pids["usv_stack"] = parent_of(pids.begin()->second);

  std::map<std::string, Usage> warm, last, peak;
  std::set<std::string> shm_used;
  double warm_at_s = -1.0, last_at_s = -1.0;
  const double stop_sampling_s = duration_s - 1.0;  // the launcher stops the stack at duration_s
  double progress_s = 0.0;
  auto progress_wall = std::chrono::steady_clock::now();
  while (stack.output().find("OUTCOME:") == std::string::npos) {
    std::this_thread::sleep_for(1s);
    const double t = core::to_seconds(clock.now_ns());
    // A stack whose clock stands still for a minute is hung (a deadlock, a lost tick).
    if (t > progress_s) {
      progress_s = t;
      progress_wall = std::chrono::steady_clock::now();
    }
    ASSERT_LT(std::chrono::steady_clock::now() - progress_wall, 60s)
        << "the simulated clock stopped at t=" << progress_s << " s\n"
        << stack.output().substr(stack.output().size() > 4000 ? stack.output().size() - 4000 : 0);
    if (t <= 0.0 || t >= stop_sampling_s) continue;
    std::map<std::string, Usage> now;
    bool all_alive = true;
    for (const auto& [name, pid] : pids) {
      now[name] = usage_of(pid);
      all_alive = all_alive && now[name].rss_kb > 0 && now[name].fds > 0;
      const auto files = shm_files_of(pid);
      shm_used.insert(files.begin(), files.end());
    }
    ASSERT_TRUE(all_alive) << "a process of the stack is gone at t=" << t << "\n" << stack.output();
    for (const auto& [name, u] : now) {
      peak[name].rss_kb = std::max(peak[name].rss_kb, u.rss_kb);
      peak[name].fds = std::max(peak[name].fds, u.fds);
    }
    if (warm_at_s < 0.0 && t >= warmup_s) {
      warm = now;
      warm_at_s = t;
    }
    last = now;
    last_at_s = t;
  }
  const int code = stack.wait(60s);
  const std::string out = stack.output();
  ASSERT_EQ(code, 0) << out.substr(out.size() > 4000 ? out.size() - 4000 : 0);
  ASSERT_NE(out.find("OUTCOME: --duration reached"), std::string::npos)
      << "the mission must still be running at the end of the soak\n"
      << out.substr(out.size() > 4000 ? out.size() - 4000 : 0);
  ASSERT_GT(warm_at_s, 0.0);
  ASSERT_GT(last_at_s, warm_at_s);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  std::printf("soak: %.0f s simulated in %.0f s wall (warm-up sample t=%.0f s, last t=%.0f s)\n",
              duration_s, wall_s, warm_at_s, last_at_s);
  std::printf("%-12s %10s %10s %8s %10s %5s %5s %5s\n", "process", "RSS warm", "RSS end", "growth",
              "RSS peak", "fds w", "fds e", "fds p");
  for (const auto& [name, w] : warm) {
    const Usage& e = last[name];
    const double growth = 100.0 * static_cast<double>(e.rss_kb - w.rss_kb) / w.rss_kb;
    std::printf("%-12s %7ld kB %7ld kB %+7.2f%% %7ld kB %5d %5d %5d\n", name.c_str(), w.rss_kb,
                e.rss_kb, growth, peak[name].rss_kb, w.fds, e.fds, peak[name].fds);
    EXPECT_LT(growth, 5.0) << name << ": resident memory grew from " << w.rss_kb << " kB to "
                           << e.rss_kb << " kB after warm-up";
    EXPECT_LE(e.fds, w.fds) << name << ": open file descriptors grew after warm-up";
  }

  // Everything the stack mapped from /dev/shm is gone once it has stopped. A file some live
  // process still holds is not the stack's leak: this test's own participant, or a test that
  // runs beside this one (ctest -j) and whose participants share a port file. Fast DDS unlinks
  // a port when its last user closes it, so give the stack's exit a moment to finish.
  auto held_by_a_live_process = [] {
    std::set<std::string> held;
    std::error_code ec;
    for (std::filesystem::directory_iterator it("/proc", ec), end; !ec && it != end;
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
      const auto files = shm_files_of(static_cast<pid_t>(std::stol(name)));
      held.insert(files.begin(), files.end());
    }
    return held;
  };
  std::vector<std::string> left;
  for (const auto give_up = std::chrono::steady_clock::now() + 3s;;) {
    const std::set<std::string> held = held_by_a_live_process();
    left.clear();
    for (const auto& path : shm_used) {
      if (held.count(path) == 0 && shm_before.count(path) == 0 && std::filesystem::exists(path)) {
        left.push_back(path);
      }
    }
    if (left.empty() || std::chrono::steady_clock::now() > give_up) break;
    std::this_thread::sleep_for(100ms);
  }
  std::size_t reused = 0;
  for (const auto& path : shm_used) reused += shm_before.count(path);
  std::printf(
      "shared-memory files used by the stack: %zu (%zu there before it started), left after "
      "it stopped: %zu\n",
      shm_used.size(), reused, left.size());
  EXPECT_GT(shm_used.size(), 0u) << "the stack uses Fast DDS's shared-memory transport";
  for (const auto& path : left) ADD_FAILURE() << "shared-memory file left behind: " << path;

  // The recording closed cleanly and the mission really cycled.
  std::uint64_t recorded = 0;
  const mcap::ReadSummary summary = mcap::read(record, [&](const mcap::Message&) { ++recorded; });
  EXPECT_TRUE(summary.complete);
  std::printf("recording: %llu messages\n", static_cast<unsigned long long>(recorded));
  const std::regex attempt("\\[usv-stack\\] t= *[0-9.]+ s  RECOVERY_RUN -> RETURN");
  int attempts = 0;
  for (std::sregex_iterator it(out.begin(), out.end(), attempt), end; it != end; ++it) ++attempts;
  std::printf("recovery runs aborted and retried: %d\n", attempts);
  EXPECT_GE(attempts, static_cast<int>(duration_s / 200.0));
  std::filesystem::remove(record);
}

}  // namespace
}  // namespace usv::test
