// The process stack in real time (time warp 1) for more than 60 s at 10 Hz: no deadline
// miss on any reader of the stack (control topics at 150 ms, health at 3 s), the chain at
// 10 Hz, and no demand outside the phase bounds. The services run under SCHED_FIFO
// (--rt-priority), as they would on the vessel, so that other work on the machine cannot
// starve the 10 Hz loop.
#include <gtest/gtest.h>

#include <regex>

#include "core/time.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

TEST(StackRealTime, SixtySecondsAtTenHertzWithoutDeadlineMisses) {
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/realtime-" +
                             std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  Process stack(stack_command("calm", {"--time-warp", "1", "--seed", "1", "--duration", "62",
                                       "--rt-priority", "20", "--record", record}));
  const int code = stack.wait(100s);
  const std::string out = stack.output();
  ASSERT_EQ(code, 0) << out;
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(out, match, std::regex("deadline misses:([^\\n]*)\\(total (\\d+)\\)")))
      << out;
  std::printf("deadline misses:%s(total %s)\n", match[1].str().c_str(), match[2].str().c_str());
  EXPECT_EQ(std::stoul(match[2]), 0u) << match[0];
  // All eight services reported.
  for (const char* service : {"nav_ingest", "auv_tracker", "planner", "guidance", "controller",
                              "jet_gateway", "simulator", "recorder"}) {
    EXPECT_NE(match[1].str().find(std::string(service) + "="), std::string::npos) << service;
  }

  const Recording recording = read_recording(record);
  const auto nav = recording.all<msg::NavState>("nav/state");
  const auto demands = recording.all<msg::ThrustDemand>("control/thrust_demand");
  ASSERT_GT(nav.size(), 600u);
  const double span_s = core::to_seconds(nav.back().stamp_ns() - nav.front().stamp_ns());
  EXPECT_GE(span_s, 60.0);
  // 10 Hz: one nav/state and one demand per 0.1 s tick, none lost.
  EXPECT_EQ(nav.size(), static_cast<std::size_t>(std::lround(span_s * 10.0)) + 1);
  EXPECT_GE(demands.size() + 2, nav.size());
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
}

}  // namespace
}  // namespace usv::test
