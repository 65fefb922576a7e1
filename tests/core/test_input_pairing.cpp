// Input pairing of the services (core/input_pairing.hpp): a trigger waits for the partner
// of its stamp, for a bounded time, and a held-up service drops its oldest triggers, counted.
#include <gtest/gtest.h>

#include <chrono>

#include "core/input_pairing.hpp"

namespace usv::core {
namespace {

struct Stamped {
  TimeNs stamp;
  TimeNs stamp_ns() const { return stamp; }
};

using Clock = std::chrono::steady_clock;

TEST(InputPairing, HistoryFindsTheExactStampOrTheNewestBefore) {
  StampedHistory<Stamped> history(3);
  history.add({100});
  history.add({200});
  history.add({300});
  ASSERT_TRUE(history.at(200).has_value());
  EXPECT_EQ(history.at(200)->stamp, 200);
  EXPECT_FALSE(history.at(250).has_value());
  EXPECT_EQ(history.latest_until(250)->stamp, 200);
  EXPECT_FALSE(history.latest_until(50).has_value());
  history.add({400});  // capacity 3: 100 goes
  EXPECT_FALSE(history.at(100).has_value());
  EXPECT_EQ(history.latest()->stamp, 400);
}

TEST(InputPairing, TriggersComeOutOldestFirstWithHowLongTheOldestWaited) {
  TriggerQueue<Stamped> queue;
  const Clock::time_point t0{};
  EXPECT_EQ(queue.front(), nullptr);
  EXPECT_EQ(queue.waited(t0), Clock::duration::zero());
  queue.push({1}, t0);
  queue.push({2}, t0 + std::chrono::milliseconds(10));
  ASSERT_NE(queue.front(), nullptr);
  EXPECT_EQ(queue.front()->stamp, 1);
  EXPECT_EQ(queue.waited(t0 + std::chrono::milliseconds(30)), std::chrono::milliseconds(30));
  queue.pop();
  EXPECT_EQ(queue.front()->stamp, 2);
  EXPECT_EQ(queue.waited(t0 + std::chrono::milliseconds(30)), std::chrono::milliseconds(20));
  queue.pop();
  EXPECT_TRUE(queue.empty());
}

TEST(InputPairing, AFullQueueDropsItsOldestTriggersAndCountsThem) {
  TriggerQueue<Stamped> queue(2);
  const Clock::time_point t0{};
  for (core::TimeNs stamp = 1; stamp <= 5; ++stamp) queue.push({stamp}, t0);
  EXPECT_EQ(queue.size(), 2u);
  EXPECT_EQ(queue.dropped(), 3u);
  EXPECT_EQ(queue.front()->stamp, 4);
  queue.clear();
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.dropped(), 3u);  // clearing on purpose is not a drop
}

}  // namespace
}  // namespace usv::core
