// The whole process stack under DDS Security (usv-stack --security: every service
// authenticates as itself, with its own permissions, everything encrypted) still recovers
// the AUV in synchronous mode, and the secured recorder still records it.
#include <gtest/gtest.h>

#include "security_support.hpp"

namespace usv::test {
namespace {

TEST(SecuredStack, CalmScenarioRecoversWithEveryServiceAuthenticated) {
  const std::string pki = make_test_pki("stack");
  const std::string record = std::string(USV_BINARY_DIR) + "/tests/secured-calm-" +
                             std::to_string(dds::domain_id_for_this_process()) + ".mcap";
  Process stack(stack_command("calm", {"--sync", "--seed", "1", "--security", pki, "--record",
                                       record, "--max-wall", "150"}));
  const int code = stack.wait(170s);
  const std::string out = stack.output();
  const std::string tail = out.substr(out.size() > 6000 ? out.size() - 6000 : 0);
  EXPECT_EQ(code, 0) << tail;
  EXPECT_NE(out.find("DDS Security from " + pki), std::string::npos) << tail;
  EXPECT_NE(out.find("OUTCOME: RECOVERED"), std::string::npos) << tail;
  EXPECT_EQ(out.find("does not exist"), std::string::npos) << tail;

  const Recording recording = read_recording(record);
  EXPECT_TRUE(recording.summary.complete);
  std::size_t checked = 0;
  EXPECT_EQ(demands_outside_bounds(recording, checked), "");
  EXPECT_GT(checked, 1000u) << "the secured recorder recorded the gateway's output";
  EXPECT_GT(recording.all<msg::ThrustDemand>("control/thrust_demand").size(), 1000u);
  std::filesystem::remove(record);
}

}  // namespace
}  // namespace usv::test
