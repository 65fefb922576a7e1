// Loopback smoke over two real processes (usv-dds-smoke --role pub|sub): nav/state at 10 Hz;
// when the publisher pauses for 0.5 s the receiver reports and counts the deadline miss, and
// it recovers when samples come back. Each test uses its own DDS domain.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/domain.hpp"
#include "support/child_process.hpp"

namespace {

using namespace std::chrono_literals;
using usv::test::Process;

const std::string kSmoke = std::string(USV_BINARY_DIR) + "/bin/usv-dds-smoke";
const std::string kQos = std::string(USV_SOURCE_DIR) + "/config/qos/usv_qos.xml";

std::vector<std::string> smoke_args(const std::string& role, int domain,
                                    std::vector<std::string> extra) {
  std::vector<std::string> args = {kSmoke,  "--role", role, "--domain", std::to_string(domain),
                                   "--qos", kQos};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// key=value pairs of the SUMMARY line.
std::map<std::string, long> summary(const std::string& output) {
  std::map<std::string, long> values;
  const auto at = output.rfind("SUMMARY ");
  if (at == std::string::npos) return values;
  std::istringstream line(output.substr(at + 8, output.find('\n', at) - at - 8));
  std::string pair;
  while (line >> pair) {
    const auto equals = pair.find('=');
    if (equals != std::string::npos)
      values[pair.substr(0, equals)] = std::stol(pair.substr(equals + 1));
  }
  return values;
}

std::vector<std::string> lines_starting(const std::string& output, const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream stream(output);
  std::string line;
  while (std::getline(stream, line)) {
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  }
  return lines;
}

long accepted_of(const std::string& event_line) {
  const auto at = event_line.find("accepted=");
  return at == std::string::npos ? -1 : std::stol(event_line.substr(at + 9));
}

TEST(LoopbackSmoke, ReceiverCountsTheDeadlineMissOfAHalfSecondPauseAndRecovers) {
  const int domain = usv::dds::domain_id_for_this_process();
  Process subscriber(
      smoke_args("sub", domain,
                 {"--duration", "30", "--exit-after-recovery", "5", "--startup-timeout", "20"}));
  Process publisher(smoke_args("pub", domain,
                               {"--duration", "3", "--rate", "10", "--pause-at", "1.0", "--pause",
                                "0.5", "--startup-timeout", "20"}));
  const int publisher_exit = publisher.wait(40s);
  const int subscriber_exit = subscriber.wait(40s);
  const std::string sub_output = subscriber.output();
  const std::string pub_output = publisher.output();
  ASSERT_EQ(publisher_exit, 0) << pub_output;
  ASSERT_EQ(subscriber_exit, 0) << sub_output;
  EXPECT_NE(pub_output.find("PAUSE"), std::string::npos) << pub_output;

  const auto values = summary(sub_output);
  ASSERT_FALSE(values.empty()) << sub_output;
  // 0.5 s without samples against a 150 ms deadline: three or four misses, a few more
  // tolerated for scheduling jitter on a loaded machine.
  EXPECT_GE(values.at("deadline_missed"), 2) << sub_output;
  EXPECT_LE(values.at("deadline_missed"), 10) << sub_output;
  EXPECT_GE(values.at("recovered"), 1) << sub_output;
  EXPECT_EQ(values.at("stale"), 0) << sub_output;
  EXPECT_EQ(values.at("rejected"), 0) << sub_output;
  EXPECT_GE(values.at("accepted"), 10 + 5) << sub_output;

  // The miss came during the pause (after about 10 samples), then samples came back.
  const auto misses = lines_starting(sub_output, "EVENT deadline missed");
  const auto recoveries = lines_starting(sub_output, "EVENT recovered");
  ASSERT_FALSE(misses.empty()) << sub_output;
  ASSERT_FALSE(recoveries.empty()) << sub_output;
  EXPECT_GE(accepted_of(misses.front()), 5) << misses.front();
  EXPECT_GT(accepted_of(recoveries.back()), accepted_of(misses.front())) << sub_output;
  EXPECT_LT(sub_output.find("EVENT deadline missed"), sub_output.find("EVENT recovered"));
}

TEST(LoopbackSmoke, SigintStopsTheReceiverCleanly) {
  const int domain = usv::dds::domain_id_for_this_process();
  Process subscriber(smoke_args("sub", domain, {"--duration", "60", "--startup-timeout", "60"}));
  std::this_thread::sleep_for(1s);
  const auto sent = std::chrono::steady_clock::now();
  subscriber.signal(SIGINT);
  const int exit_code = subscriber.wait(10s);
  EXPECT_LT(std::chrono::steady_clock::now() - sent, 3s);
  const std::string output = subscriber.output();
  EXPECT_EQ(exit_code, 0) << output;
  EXPECT_NE(output.find("SUMMARY accepted=0"), std::string::npos) << output;
}

TEST(LoopbackSmoke, AReceiverThatNeverGetsASampleTimesOutAtStartup) {
  const int domain = usv::dds::domain_id_for_this_process();
  Process subscriber(smoke_args("sub", domain, {"--duration", "20", "--startup-timeout", "0.5"}));
  const auto start = std::chrono::steady_clock::now();
  const int exit_code = subscriber.wait(15s);
  const std::string output = subscriber.output();
  EXPECT_EQ(exit_code, 3) << output;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  EXPECT_NE(output.find("EVENT startup timeout"), std::string::npos) << output;
}

TEST(LoopbackSmoke, SmokeToolAnswersHelp) {
  Process help({kSmoke, "--help"});
  EXPECT_EQ(help.wait(10s), 0);
  EXPECT_NE(help.output().find("Usage: usv-dds-smoke"), std::string::npos);
}

}  // namespace
