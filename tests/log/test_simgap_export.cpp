// The recording -> sim-gap log conversion on a recording built here, tick by tick, so that
// which demand acts in which row is known: the gateway's fresh answer to the previous tick
// (not a watchdog repeat with the same stamp), the newest output when the chain gave none,
// the chain latency, the Stinger command column, and the errors.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "adapter/simgap_export.hpp"
#include "geodesy/geodesy.hpp"

namespace usv::adapter {
namespace {

constexpr std::int64_t kTick = 100'000'000;

template <class T>
mcap::Message message(T sample) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  type.serialize(&sample, &payload);
  mcap::Message m;
  m.data.assign(reinterpret_cast<const char*>(payload.data), payload.length);
  return m;
}

msg::ThrustDemand demand(std::int64_t stamp, std::uint64_t source_seq, double surge) {
  msg::ThrustDemand d;
  d.stamp_ns(stamp);
  d.source_seq(source_seq);
  d.surge_pct(surge);
  d.yaw_pct(-surge / 2);
  return d;
}

/// Six ticks at 10 Hz; the vessel moves 1 m north per tick. The gateway answers tick k with
/// surge 10 (k + 1), except tick 3, which the chain never answers (only a zero watchdog
/// output). After its answer to tick 2 comes a watchdog repeat with zero, same stamp.
Recording six_ticks() {
  Recording r;
  geodesy::GeodeticOrigin origin;
  const geodesy::LocalNed frame(origin);
  for (int k = 0; k < 6; ++k) {
    const std::int64_t t = 5 * kTick + k * kTick;
    const auto g = frame.to_geodetic(1.0 * k, -2.0);
    msg::NavRaw n;
    n.stamp_ns(t);
    n.seq(static_cast<std::uint64_t>(k + 1));
    n.latitude_deg(g.latitude_deg);
    n.longitude_deg(g.longitude_deg);
    n.heading_rad(0.5);
    n.u_mps(10.0);
    n.r_radps(0.01 * k);
    r.messages["sim/nav_raw"].push_back(message(n));
    msg::NavState s;
    s.stamp_ns(t);
    s.origin_latitude_deg(origin.latitude_deg);
    s.origin_longitude_deg(origin.longitude_deg);
    r.messages["nav/state"].push_back(message(s));
    auto& demands = r.messages["jet/thrust_demand"];
    if (k == 3) {
      demands.push_back(message(demand(t, 0, 0.0)));
    } else {
      demands.push_back(message(demand(t, static_cast<std::uint64_t>(k + 1), 10.0 * (k + 1))));
    }
    if (k == 2) demands.push_back(message(demand(t, 0, 0.0)));
    if (k == 1) {
      msg::StingerCommand c;
      c.stamp_ns(t);
      c.request(msg::STINGER_LOWER);
      r.messages["stinger/command"].push_back(message(c));
    }
  }
  return r;
}

TEST(SimgapExport, EachRowCarriesTheGatewaysAnswerToThePreviousTick) {
  const simgap::Log log = to_simgap_log(six_ticks());
  ASSERT_EQ(log.size(), 6u);
  EXPECT_DOUBLE_EQ(log.t_s[0], 0.0);
  EXPECT_NEAR(log.t_s[5], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(log.demand[0].x(), 0.0);   // nothing before the first tick
  EXPECT_DOUBLE_EQ(log.demand[1].x(), 10.0);  // answer to tick 0
  EXPECT_DOUBLE_EQ(log.demand[2].x(), 20.0);
  EXPECT_DOUBLE_EQ(log.demand[3].x(), 30.0);  // not the watchdog repeat after it
  EXPECT_DOUBLE_EQ(log.demand[3].z(), -15.0);
  EXPECT_DOUBLE_EQ(log.demand[4].x(), 0.0);  // tick 3 unanswered: the watchdog's zero acts
  EXPECT_DOUBLE_EQ(log.demand[5].x(), 50.0);
  // The command stamped at tick 1 acts from tick 2.
  EXPECT_EQ(log.stinger, (std::vector<int>{0, 0, 1, 1, 1, 1}));
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(log.eta[k].x(), 1.0 * static_cast<double>(k), 1e-6);
    EXPECT_NEAR(log.eta[k].y(), -2.0, 1e-6);
    EXPECT_DOUBLE_EQ(log.eta[k].z(), 0.5);
    EXPECT_DOUBLE_EQ(log.nu[k].x(), 10.0);
    EXPECT_DOUBLE_EQ(log.nu[k].z(), 0.01 * static_cast<double>(k));
  }
}

TEST(SimgapExport, WithoutChainLatencyEachRowCarriesTheAnswerToItsOwnTick) {
  SimgapExportOptions options;
  options.chain_latency_ticks = 0;
  const simgap::Log log = to_simgap_log(six_ticks(), options);
  EXPECT_DOUBLE_EQ(log.demand[0].x(), 10.0);
  EXPECT_DOUBLE_EQ(log.demand[2].x(), 30.0);
  EXPECT_DOUBLE_EQ(log.demand[3].x(), 0.0);
  EXPECT_EQ(log.stinger, (std::vector<int>{0, 1, 1, 1, 1, 1}));
}

TEST(SimgapExport, MissingTopicsAndHolesInTheLoopAreNamed) {
  Recording no_state = six_ticks();
  no_state.messages.erase("nav/state");
  try {
    to_simgap_log(no_state);
    FAIL();
  } catch (const simgap::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("nav/state"), std::string::npos) << e.what();
  }
  Recording hole = six_ticks();
  auto& nav = hole.messages["sim/nav_raw"];
  nav.erase(nav.begin() + 3);
  try {
    to_simgap_log(hole);
    FAIL();
  } catch (const simgap::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 0.4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(to_simgap_log(Recording{}), simgap::LogError);
}

}  // namespace
}  // namespace usv::adapter
