// The stack's clocks, the signal-safe stop and the health report.
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <thread>

#include "dds/clock.hpp"
#include "dds/health.hpp"
#include "dds/publisher.hpp"
#include "dds/stop_signal.hpp"
#include "dds/subscriber.hpp"
#include "dds_test_util.hpp"

namespace usv::dds {
namespace {

using namespace std::chrono_literals;

TEST(WallClock, ReadsUnixEpochNanosecondsAndSleepsUntilATime) {
  WallClock clock;
  const core::TimeNs before = clock.now_ns();
  EXPECT_GT(before, core::from_seconds(1.6e9));  // after 2020: epoch based, in ns
  EXPECT_TRUE(clock.sleep_until(before + 30'000'000, 1s));
  EXPECT_GE(clock.now_ns(), before + 30'000'000);
  EXPECT_FALSE(clock.sleep_until(clock.now_ns() + core::from_seconds(10.0), 20ms));
}

TEST(SimulatedClock, FollowsSimClockSamplesAndNeverGoesBackwards) {
  Participant simulator(testing::options("simulator"));
  Participant service(testing::options("service"));
  SimulatedClock clock(service);
  Publisher<msg::SimClock> ticks(simulator, topics::kSimClock);
  EXPECT_FALSE(clock.started());
  EXPECT_EQ(clock.now_ns(), 0);
  ASSERT_TRUE(ticks.wait_for_readers(1, 10s));

  msg::SimClock tick;
  tick.time_warp(5.0);
  // Best-effort keep-last-1 reader: publish until the clock has seen the stamp.
  const auto publish_until_seen = [&](core::TimeNs stamp) {
    tick.stamp_ns(stamp);
    return testing::eventually([&] { return clock.now_ns() == stamp; },
                               [&] { ticks.publish(tick); }, 5s);
  };
  ASSERT_TRUE(publish_until_seen(1'000'000'000));
  EXPECT_TRUE(clock.started());
  EXPECT_DOUBLE_EQ(clock.time_warp(), 5.0);
  ASSERT_TRUE(publish_until_seen(2'500'000'000));

  tick.stamp_ns(2'000'000'000);  // older than what the clock has: ignored and counted
  ASSERT_TRUE(testing::eventually([&] { return clock.backward_steps() > 0; },
                                  [&] { ticks.publish(tick); }, 5s));
  EXPECT_EQ(clock.now_ns(), 2'500'000'000);

  // sleep_until returns when simulated time passes the target.
  std::thread simulator_steps([&] {
    std::this_thread::sleep_for(50ms);
    publish_until_seen(3'000'000'000);
  });
  EXPECT_TRUE(clock.sleep_until(2'900'000'000, 5s));
  EXPECT_GE(clock.now_ns(), 2'900'000'000);
  simulator_steps.join();
  EXPECT_FALSE(clock.sleep_until(10'000'000'000, 50ms));
}

// A clock starts on two agreeing samples, so that one absurd first stamp cannot set it for
// good (it never goes back, and every reader checks stamps against it).
TEST(SimulatedTime, StartsOnlyWhenTheNextSampleConfirmsTheFirst) {
  SimulatedTime time(core::from_seconds(5.0));
  EXPECT_EQ(time.advance(0, 1.0), SimulatedTime::Step::kCandidate);
  EXPECT_FALSE(time.started());
  EXPECT_EQ(time.now_ns(), 0);
  EXPECT_EQ(time.advance(100'000'000, 1.0), SimulatedTime::Step::kStarted);
  EXPECT_TRUE(time.started());
  EXPECT_EQ(time.now_ns(), 100'000'000);
  EXPECT_EQ(time.advance(200'000'000, 1.0), SimulatedTime::Step::kAdvanced);
  EXPECT_EQ(time.advance(150'000'000, 1.0), SimulatedTime::Step::kBackward);
  EXPECT_EQ(time.now_ns(), 200'000'000);
  EXPECT_EQ(time.disagreements(), 0u);
}

TEST(SimulatedTime, AnAbsurdFirstStampIsReplacedNotAdopted) {
  constexpr core::TimeNs kFarFuture = 9'000'000'000'000'000'000;
  constexpr core::TimeNs kFarPast = -9'000'000'000'000'000'000;
  for (const core::TimeNs absurd : {kFarFuture, kFarPast, core::from_seconds(3600.0)}) {
    SimulatedTime time(core::from_seconds(5.0));
    EXPECT_EQ(time.advance(absurd, 1.0), SimulatedTime::Step::kCandidate);
    // The real ticks: the first disagrees with the absurd candidate, the second confirms it.
    EXPECT_EQ(time.advance(10 * core::kNsPerSecond, 1.0), SimulatedTime::Step::kCandidate);
    EXPECT_EQ(time.advance(10 * core::kNsPerSecond + 100'000'000, 1.0),
              SimulatedTime::Step::kStarted);
    EXPECT_EQ(time.now_ns(), 10 * core::kNsPerSecond + 100'000'000) << absurd;
    EXPECT_EQ(time.disagreements(), 1u);
    // Once started, the clock follows the real ticks.
    EXPECT_EQ(time.advance(10 * core::kNsPerSecond + 200'000'000, 1.0),
              SimulatedTime::Step::kAdvanced);
  }
  // An absurd sample between two real ones does not start the clock either.
  SimulatedTime time(core::from_seconds(5.0));
  time.advance(0, 1.0);
  EXPECT_EQ(time.advance(kFarFuture, 1.0), SimulatedTime::Step::kCandidate);
  EXPECT_EQ(time.advance(100'000'000, 1.0), SimulatedTime::Step::kCandidate);
  EXPECT_EQ(time.advance(200'000'000, 1.0), SimulatedTime::Step::kStarted);
}

TEST(SimulatedTime, TheStartWindowStretchesWithTheTimeWarp) {
  SimulatedTime time(core::from_seconds(5.0));
  time.advance(0, 10.0);
  // 40 s of simulated time between two samples is 4 s of wall time at warp 10: agrees.
  EXPECT_EQ(time.advance(core::from_seconds(40.0), 10.0), SimulatedTime::Step::kStarted);
  SimulatedTime slow(core::from_seconds(5.0));
  slow.advance(0, 1.0);
  EXPECT_EQ(slow.advance(core::from_seconds(40.0), 1.0), SimulatedTime::Step::kCandidate);
}

// Over DDS: a forged far-future first sim/clock sample, then the simulator's ticks. Before,
// the clock adopted the forged stamp and never moved again.
TEST(SimulatedClock, AForgedFirstSampleDoesNotStopTheClock) {
  Participant simulator(testing::options("simulator-forged"));
  Participant service(testing::options("service-forged"));
  SimulatedClock clock(service);
  Publisher<msg::SimClock> ticks(simulator, topics::kSimClock);
  ASSERT_TRUE(ticks.wait_for_readers(1, 10s));
  // The writer has matched the clock's reader; give the reader's side of the match time to
  // complete too, or the one forged (volatile) sample can be dropped before it is seen.
  std::this_thread::sleep_for(500ms);
  msg::SimClock tick;
  tick.time_warp(1.0);
  tick.stamp_ns(9'000'000'000'000'000'000);
  ticks.publish(tick);
  std::this_thread::sleep_for(100ms);
  core::TimeNs stamp = 0;
  ASSERT_TRUE(testing::eventually([&] { return clock.started() && clock.now_ns() > 0; },
                                  [&] {
                                    stamp += 100'000'000;
                                    tick.stamp_ns(stamp);
                                    ticks.publish(tick);
                                    std::this_thread::sleep_for(10ms);
                                  },
                                  5s));
  EXPECT_LE(clock.now_ns(), stamp);
  EXPECT_GE(clock.start_disagreements(), 1u) << "the forged sample was not seen";
  const core::TimeNs later = stamp + 1'000'000'000;
  tick.stamp_ns(later);
  EXPECT_TRUE(testing::eventually([&] { return clock.now_ns() == later; },
                                  [&] { ticks.publish(tick); }, 5s));
}

TEST(StopSignal, SigtermRequestsAStopAndWakesWaiters) {
  StopSignal& stop = StopSignal::install();
  EXPECT_FALSE(stop.requested());
  EXPECT_FALSE(stop.wait_for(10ms));
  std::thread raiser([] {
    std::this_thread::sleep_for(50ms);
    std::raise(SIGTERM);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(stop.wait_for(5s));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  raiser.join();
  EXPECT_TRUE(stop.requested());
  EXPECT_EQ(stop.signal_number(), SIGTERM);
  EXPECT_TRUE(stop.wait_for(1s));  // stays requested

  Participant participant(testing::options("stopping"));
  EXPECT_FALSE(participant.wait_for_data(5s, &stop));  // returns at once on a stop
}

}  // namespace
}  // namespace usv::dds

namespace usv::dds {
namespace {

TEST(HealthPublisher, ReportsPerServiceKeyedAndSumsReaderCounters) {
  Participant services(testing::options("services"));
  Participant monitor(testing::options("monitor"));
  Subscriber<msg::Health> reader(monitor, topics::kHealth);
  HealthPublisher gateway(services, "jet_gateway");
  HealthPublisher ingest(services, "nav_ingest");
  EXPECT_TRUE(gateway.due(0));
  ReaderCounters demands;
  demands.deadline_missed = 3;
  demands.rejected_invalid = 2;
  ReaderCounters keep_alive;
  keep_alive.startup_timeouts = 1;
  keep_alive.rejected_undecodable = 1;
  ASSERT_TRUE(gateway.publish(5, msg::HEALTH_DEGRADED, "stale demands", {demands, keep_alive},
                              {{"trips", 1}}));
  ASSERT_TRUE(ingest.publish(5, msg::HEALTH_OK, "ok", {}));
  EXPECT_FALSE(gateway.due(5 + core::kNsPerSecond / 2));
  EXPECT_TRUE(gateway.due(5 + core::kNsPerSecond));

  std::map<std::string, msg::Health> latest;
  // Reliable, transient-local: the reports arrive even though the reader came first.
  ASSERT_TRUE(testing::eventually([&] { return latest.size() == 2; },
                                  [&] {
                                    for (auto& report : reader.take_all())
                                      latest[report.service().to_string()] = report;
                                  }));
  const msg::Health& report = latest.at("jet_gateway");
  EXPECT_EQ(report.level(), msg::HEALTH_DEGRADED);
  EXPECT_EQ(report.deadline_misses(), 4u);
  EXPECT_EQ(report.rejected_samples(), 3u);
  ASSERT_EQ(report.counters().size(), 1u);
  EXPECT_EQ(report.counters()[0].name().to_string(), "trips");
  EXPECT_EQ(latest.at("nav_ingest").level(), msg::HEALTH_OK);
}

}  // namespace
}  // namespace usv::dds
