// Startup with an upstream missing (issue 9). Each service started alone names, in its log,
// the topics it waits for (the startup timeout of its control readers; the simulator names
// the reader and the health reports it waits for), and stops cleanly. The stack started without
// one service of the control chain keeps the gateway at zero demand for the whole run, and the
// services downstream of the missing one name the topic they wait for.
#include <gtest/gtest.h>

#include <map>

#include "stack_support.hpp"

namespace usv::test {
namespace {

std::vector<std::string> service_command(const std::string& exe,
                                         const std::vector<std::string>& extra) {
  std::vector<std::string> args{kBin + exe,
                                "--scenario",
                                kConfig + "scenarios/calm.yaml",
                                "--config",
                                kConfig + "services/stack.yaml",
                                "--qos",
                                kConfig + "qos/usv_qos.xml",
                                "--domain",
                                std::to_string(dds::domain_id_for_this_process()),
                                "--startup-timeout",
                                "0.5"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(StartupMissing, EachServiceAloneNamesTheTopicsItWaitsFor) {
  // What each service needs from upstream (its control readers), as its log must say.
  const std::map<std::string, std::vector<std::string>> waits{
      {"usv-nav-ingest", {"startup timeout on sim/nav_raw"}},
      {"usv-auv-tracker", {"startup timeout on nav/state"}},
      {"usv-planner", {"startup timeout on nav/state", "startup timeout on auv/state"}},
      {"usv-guidance", {"startup timeout on nav/state", "startup timeout on auv/state"}},
      {"usv-controller", {"startup timeout on guidance/reference", "startup timeout on nav/state"}},
      {"usv-jet-gateway",
       {"startup timeout on control/thrust_demand", "TRIPPED: no demand since startup"}},
      {"usv-simulator", {"waiting for the health reports of 7 services on health"}},
  };
  for (const auto& [exe, expected] : waits) {
    SCOPED_TRACE(exe);
    std::vector<std::string> extra;
    if (exe == "usv-simulator") extra = {"--wait-for-services", "7", "--time-warp", "10"};
    Process service(service_command(exe, extra));
    for (const std::string& line : expected) {
      EXPECT_TRUE(service.wait_for_output(line, 8s)) << service.output();
    }
    service.signal(SIGTERM);
    EXPECT_EQ(service.wait(10s), 0) << service.output();
  }
}

struct Missing {
  std::string service;
  std::string waited_for;  // a log line of a downstream service
  // The chain to the gateway is broken (no demand at all); without the tracker it is whole,
  // but the mission waits in IDLE (no AUV) and the controller's idle law demands zero.
  bool chain_broken = true;
};

TEST(StartupMissing, StackWithoutAChainServiceKeepsTheGatewayAtZero) {
  const std::vector<Missing> cases{
      {"nav_ingest", "startup timeout on nav/state"},
      {"auv_tracker", "startup timeout on auv/state", false},
      {"guidance", "startup timeout on guidance/reference"},
      {"controller", "startup timeout on control/thrust_demand"},
  };
  for (const Missing& m : cases) {
    SCOPED_TRACE("without " + m.service);
    const std::string record = std::string(USV_BINARY_DIR) + "/tests/without-" + m.service + "-" +
                               std::to_string(dds::domain_id_for_this_process()) + ".mcap";
    Process stack(stack_command("calm", {"--without", m.service, "--time-warp", "10", "--duration",
                                         "40", "--startup-timeout", "1", "--record", record}));
    const int code = stack.wait(90s);
    const std::string out = stack.output();
    EXPECT_EQ(code, 0) << out;
    EXPECT_EQ(out.find("started " + m.service + " "), std::string::npos);
    EXPECT_NE(out.find(m.waited_for), std::string::npos) << out;
    EXPECT_NE(out.find("[jet_gateway t="), std::string::npos);
    if (m.chain_broken) {
      EXPECT_EQ(out.find("RE-ARMED"), std::string::npos) << "the gateway armed without a chain";
    } else {
      EXPECT_EQ(out.find("-> TRANSIT"), std::string::npos) << "a mission without an AUV track";
    }
    const Recording recording = read_recording(record);
    const auto jets = recording.all<msg::ThrustDemand>("jet/thrust_demand");
    EXPECT_GT(jets.size(), 30u) << "the gateway keeps publishing (zero) with its keep-alive";
    for (const auto& j : jets) {
      ASSERT_TRUE(j.surge_pct() == 0.0 && j.sway_pct() == 0.0 && j.yaw_pct() == 0.0)
          << "non-zero jet demand at t=" << j.stamp_ns();
      if (m.chain_broken) {
        ASSERT_EQ(j.source_seq(), 0u) << "a demand came through";
      }
    }
    const auto truth = recording.all<msg::SimTruth>("sim/truth");
    ASSERT_FALSE(truth.empty());
    EXPECT_LT(std::abs(truth.back().usv_u_mps()), 1e-6) << "the USV moved";
  }
}

}  // namespace
}  // namespace usv::test
