// The process stack under a fault: kill -9 of the controller in the recovery run. The recording
// must show the gateway at zero demand within 300 ms (stack clock) of the last fresh demand, and no
// demand outside the phase bounds reaching the simulator.
#include <gtest/gtest.h>

#include <regex>

#include "core/time.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

TEST(StackFaults, KilledControllerLeavesTheGatewayAtZeroWithin300ms) {
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/kill-controller-" +
                             std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  Process stack(stack_command(
      "calm", {"--time-warp", "10", "--seed", "2", "--rt-priority", "20", "--record", record}));
  // Kill the controller in the recovery run itself: the USV reversing at the AUV with the
  // Stinger down, where thrust that no controller asked for does the most harm.
  ASSERT_TRUE(stack.wait_for_output("-> RECOVERY_RUN", 90s)) << stack.output();
  std::smatch match;
  const std::string started = stack.output();
  ASSERT_TRUE(std::regex_search(started, match, std::regex("started controller \\(pid (\\d+)\\)")));
  const pid_t controller = static_cast<pid_t>(std::stol(match[1]));
  std::this_thread::sleep_for(1500ms);  // about 15 s into the run at time warp 10
  ASSERT_EQ(::kill(controller, SIGKILL), 0);
  const int code = stack.wait(30s);
  const std::string out = stack.output();
  EXPECT_EQ(code, 3) << "a process died: the stack must say so and exit 3\n" << out;
  EXPECT_NE(out.find("controller died unexpectedly"), std::string::npos);
  EXPECT_NE(out.find("TRIPPED: demand stale"), std::string::npos) << out;

  const Recording recording = read_recording(record);
  const auto control = recording.all<msg::ThrustDemand>("control/thrust_demand");
  const auto jets = recording.all<msg::ThrustDemand>("jet/thrust_demand");
  ASSERT_GT(control.size(), 50u);
  const core::TimeNs last_fresh = control.back().stamp_ns();
  std::optional<core::TimeNs> first_zero;
  bool moving_before = false;
  for (const auto& j : jets) {
    const bool zero = j.surge_pct() == 0.0 && j.sway_pct() == 0.0 && j.yaw_pct() == 0.0;
    if (j.stamp_ns() <= last_fresh) {
      moving_before = moving_before || !zero;
      continue;
    }
    if (!first_zero && zero) first_zero = j.stamp_ns();
    if (first_zero) {
      EXPECT_TRUE(zero) << "demand after the trip at " << j.stamp_ns();
    }
  }
  EXPECT_TRUE(moving_before) << "the jets were working before the kill";
  ASSERT_TRUE(first_zero.has_value()) << "no zero demand after the controller died";
  const double trip_s = core::to_seconds(*first_zero - last_fresh);
  std::printf("gateway at zero %.3f s (stack clock) after the last fresh demand\n", trip_s);
  EXPECT_LE(trip_s, 0.3 + 1e-9);
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
  EXPECT_GT(checked, 50u);
}

}  // namespace
}  // namespace usv::test
