// The process stack in real time (time warp 1) for more than 60 s at 10 Hz: no deadline
// miss on any reader of the stack (control topics at 150 ms, health at 3 s), the chain at
// 10 Hz, and no demand outside the phase bounds. The services run under SCHED_FIFO
// (--rt-priority), as they would on the vessel, so that other work on the machine cannot
// starve the 10 Hz loop.
//
// This machine is a virtual one that the host stops now and then for 0.1 s or more (seen as
// deadline misses on every reader at once, the simulator's too). A probe above the stack's
// priority watches for that: a miss is excused only when its service reported it right after
// a stall the probe saw as well, at most three per service for each 150 ms of the stall, and the
// test prints them. A miss without such a stall fails the test.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>

#include "core/time.hpp"
#include "stack_support.hpp"
#include "support/stall_probe.hpp"

namespace usv::test {
namespace {

TEST(StackRealTime, SixtySecondsAtTenHertzWithoutDeadlineMisses) {
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/realtime-" +
                             std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  // 50 ms late: a sample of the 10 Hz chain then arrives over 150 ms after the one before.
  StallProbe probe(/*rt_priority=*/30, 50ms);
  Process stack(stack_command("calm", {"--time-warp", "1", "--seed", "1", "--duration", "62",
                                       "--rt-priority", "20", "--record", record}));
  const int code = stack.wait(100s);
  const std::vector<StallProbe::Stall> stalls = probe.stop();
  const std::string out = stack.output();
  ASSERT_EQ(code, 0) << out;
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(out, match, std::regex("deadline misses:([^\\n]*)\\(total (\\d+)\\)")))
      << out;
  std::printf("deadline misses:%s(total %s)\n", match[1].str().c_str(), match[2].str().c_str());
  const std::size_t misses = std::stoul(match[2]);
  // All eight services reported.
  for (const char* service : {"nav_ingest", "auv_tracker", "planner", "guidance", "controller",
                              "jet_gateway", "simulator", "recorder"}) {
    EXPECT_NE(match[1].str().find(std::string(service) + "="), std::string::npos) << service;
  }

  const Recording recording = read_recording(record);
  for (const StallProbe::Stall& stall : stalls) {
    std::printf("machine stall seen by the probe (SCHED_FIFO %s): %.0f ms late\n",
                probe.realtime() ? "30" : "refused, normal priority", stall.late_s * 1e3);
  }
  // Each rise of a service's deadline_misses between two of its health reports (1 Hz), and
  // whether a stall the probe saw woke up in that window (or up to 1 s before it: a miss is
  // counted when its 150 ms have run out, and reported at the next report).
  // Only the misses the launcher counted (health as it stood at the outcome): the stop that
  // follows makes readers miss as their upstreams exit, and the recorder sees that too.
  std::map<std::string, std::uint64_t> counted;
  const std::string per_service = match[1].str();
  const std::regex entry("(\\w+)=(\\d+)");
  for (auto it = std::sregex_iterator(per_service.begin(), per_service.end(), entry);
       it != std::sregex_iterator(); ++it) {
    counted[(*it)[1].str()] = std::stoull((*it)[2].str());
  }
  std::size_t excused = 0;
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> last;  // log time, misses
  const auto health = recording.messages.find("health");
  ASSERT_NE(health, recording.messages.end());
  for (const mcap::Message& message : health->second) {
    msg::Health h;
    if (!decode(message.data, h)) continue;
    const std::string service = h.service().to_string();
    const auto before = last.find(service);
    const std::uint64_t after_ns = before == last.end() ? 0 : before->second.first;
    const std::uint64_t misses_before = before == last.end() ? 0 : before->second.second;
    last[service] = {message.log_time_ns, std::min(h.deadline_misses(), counted[service])};
    const std::uint64_t misses_now = std::min(h.deadline_misses(), counted[service]);
    if (misses_now <= misses_before) continue;
    const std::uint64_t rise = misses_now - misses_before;
    // Each reader can miss once per 150 ms that the stall lasted; a service has up to three.
    std::uint64_t allowed = 0;
    for (const StallProbe::Stall& stall : stalls) {
      if (stall.woke_wall_ns + 1'000'000'000ull >= after_ns &&
          stall.woke_wall_ns <= message.log_time_ns) {
        allowed += 3 * static_cast<std::uint64_t>(std::ceil(stall.late_s / 0.15));
      }
    }
    const bool excuse = probe.realtime() && rise <= allowed;
    if (excuse) excused += rise;
    std::printf("%s: %llu deadline miss(es) reported %s\n", service.c_str(),
                static_cast<unsigned long long>(rise),
                excuse ? "right after a machine stall: excused" : "without a machine stall");
  }
  EXPECT_LE(misses, excused) << match[0] << ": " << misses - std::min(misses, excused)
                             << " not explained by a machine stall";

  const auto nav = recording.all<msg::NavState>("nav/state");
  const auto demands = recording.all<msg::ThrustDemand>("control/thrust_demand");
  ASSERT_GT(nav.size(), 600u);
  const double span_s = core::to_seconds(nav.back().stamp_ns() - nav.front().stamp_ns());
  EXPECT_GE(span_s, 60.0);
  // 10 Hz: one nav/state and one demand per 0.1 s tick, none lost but the ticks a machine
  // stall merged (the control readers keep the newest sample only).
  std::size_t stall_ticks = 0;
  for (const StallProbe::Stall& stall : stalls) {
    stall_ticks += static_cast<std::size_t>(stall.late_s / 0.1) + 1;
  }
  const std::size_t ticks = static_cast<std::size_t>(std::lround(span_s * 10.0)) + 1;
  EXPECT_LE(nav.size(), ticks);
  EXPECT_GE(nav.size() + (probe.realtime() ? stall_ticks : 0), ticks);
  EXPECT_GE(demands.size() + 2, nav.size());
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
}

}  // namespace
}  // namespace usv::test
