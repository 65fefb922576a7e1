// usv-jet-gateway on its own, on the wall clock (as on the vessel), driven by this test over
// loopback DDS: zero demand before any demand arrives, saturation to the phase's bounds,
// zero within 300 ms when demands stop (the DDS deadline of control/thrust_demand), zero when
// demands keep coming but are stale by their own stamps, and re-arming on fresh demands.
#include <gtest/gtest.h>

#include <mutex>

#include "adapter/convert.hpp"
#include "dds/clock.hpp"
#include "dds/participant.hpp"
#include "dds/publisher.hpp"
#include "dds/subscriber.hpp"
#include "stack_support.hpp"

namespace usv::test {
namespace {

struct Output {
  std::chrono::steady_clock::time_point received;
  msg::ThrustDemand demand;
  bool zero() const {
    return demand.surge_pct() == 0.0 && demand.sway_pct() == 0.0 && demand.yaw_pct() == 0.0;
  }
};

class GatewayTest : public ::testing::Test {
 protected:
  GatewayTest()
      : domain_(dds::domain_id_for_this_process()),
        gateway_({kBin + "usv-jet-gateway", "--scenario", kConfig + "scenarios/calm.yaml",
                  "--config", kConfig + "services/stack.yaml", "--qos", kConfig + "qos/usv_qos.xml",
                  "--domain", std::to_string(domain_), "--clock", "wall"}),
        participant_({domain_, kConfig + "qos/usv_qos.xml", "usv_participant", "gateway_test"}),
        references_(participant_, dds::topics::kGuidanceReference),
        demands_(participant_, dds::topics::kControlThrustDemand) {
    dds::Subscriber<msg::ThrustDemand>::Options o;
    o.on_sample = [this](const msg::ThrustDemand& d) {
      std::lock_guard<std::mutex> lock(mutex_);
      outputs_.push_back({std::chrono::steady_clock::now(), d});
    };
    jets_ = std::make_unique<dds::Subscriber<msg::ThrustDemand>>(participant_,
                                                                 dds::topics::kJetThrustDemand, o);
    EXPECT_TRUE(gateway_.wait_for_output("TRIPPED: no demand since startup", 20s));
    EXPECT_TRUE(demands_.wait_for_readers(1, 10s));
  }

  /// One tick of the chain: a reference with the near-AUV bounds and a demand made from it.
  void send(double surge, double sway, double yaw, core::TimeNs stamp_offset_ns = 0) {
    const core::TimeNs now = clock_.now_ns() + stamp_offset_ns;
    control::Reference reference;
    reference.stamp_ns = now;
    reference.limits = control::DemandLimits{60.0, 30.0, 60.0};
    msg::GuidanceReference r =
        adapter::to_msg(reference, mission::Phase::kApproach, mission::MissionDiagnostics{}, 0);
    references_.publish(r);
    msg::ThrustDemand d = adapter::to_msg(control::Vector3(surge, sway, yaw), now, r.seq());
    demands_.publish(d);
  }
  void send_for(std::chrono::milliseconds duration, double surge, double sway, double yaw,
                core::TimeNs stamp_offset_ns = 0) {
    const auto end = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < end) {
      send(surge, sway, yaw, stamp_offset_ns);
      std::this_thread::sleep_for(100ms);
    }
  }
  std::vector<Output> outputs_since(std::chrono::steady_clock::time_point since) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Output> out;
    for (const auto& o : outputs_) {
      if (o.received >= since) out.push_back(o);
    }
    return out;
  }

  int domain_;
  Process gateway_;
  dds::WallClock clock_;
  dds::Participant participant_;
  dds::Publisher<msg::GuidanceReference> references_;
  dds::Publisher<msg::ThrustDemand> demands_;
  std::unique_ptr<dds::Subscriber<msg::ThrustDemand>> jets_;
  std::mutex mutex_;
  std::vector<Output> outputs_;
};

TEST_F(GatewayTest, ZeroDemandAtTenHertzBeforeAnyDemand) {
  const auto since = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(1500ms);
  const auto out = outputs_since(since);
  EXPECT_GE(out.size(), 12u) << "keep-alive rate without demands";
  for (const auto& o : out) {
    EXPECT_TRUE(o.zero());
    EXPECT_EQ(o.demand.source_seq(), 0u);
  }
}

TEST_F(GatewayTest, SaturatesToThePhaseBoundsAndTripsWithin300msWhenDemandsStop) {
  const auto start = std::chrono::steady_clock::now();
  send_for(1500ms, 95.0, -50.0, 10.0);
  const auto last_sent = std::chrono::steady_clock::now() - 100ms;  // the loop sleeps after it
  std::this_thread::sleep_for(1000ms);
  const auto out = outputs_since(start);
  bool saw_fresh = false;
  std::optional<std::chrono::steady_clock::time_point> tripped_at;
  for (const auto& o : out) {
    if (o.demand.source_seq() != 0) {
      saw_fresh = true;
      EXPECT_DOUBLE_EQ(o.demand.surge_pct(), 60.0);
      EXPECT_DOUBLE_EQ(o.demand.sway_pct(), -30.0);
      EXPECT_DOUBLE_EQ(o.demand.yaw_pct(), 10.0);
    }
    if (saw_fresh && !tripped_at && o.received > last_sent && o.zero()) tripped_at = o.received;
  }
  ASSERT_TRUE(saw_fresh);
  ASSERT_TRUE(tripped_at.has_value()) << gateway_.output();
  const double trip_s = std::chrono::duration<double>(*tripped_at - last_sent).count();
  std::printf("gateway at zero %.0f ms (wall) after the last demand\n", trip_s * 1000.0);
  EXPECT_LE(trip_s, 0.300);
  EXPECT_TRUE(
      gateway_.wait_for_output("TRIPPED: control/thrust_demand missed its DDS deadline", 2s));
  // Fresh demands again: re-armed, and said so.
  send_for(500ms, 20.0, 0.0, 0.0);
  EXPECT_TRUE(gateway_.wait_for_output("RE-ARMED", 2s));
}

TEST_F(GatewayTest, DemandsStaleByTheirOwnStampsGiveZero) {
  // Arriving at 10 Hz (no deadline miss), but stamped 1 s in the past.
  const auto start = std::chrono::steady_clock::now();
  send_for(1000ms, 40.0, 0.0, 0.0, -core::kNsPerSecond);
  for (const auto& o : outputs_since(start)) EXPECT_TRUE(o.zero());
  EXPECT_TRUE(gateway_.wait_for_output("TRIPPED: no demand since startup", 1s));
  EXPECT_EQ(gateway_.output().find("RE-ARMED"), std::string::npos);
}

}  // namespace
}  // namespace usv::test
