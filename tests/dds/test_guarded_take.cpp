// The guarded take (DESIGN.md section 5): samples of the right type name that carry garbage
// bytes, or non-finite fields, reach the reader; each is counted as rejected and dropped, the
// reader keeps running and still accepts a good sample afterwards.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include "dds/publisher.hpp"
#include "dds/raw_type.hpp"
#include "dds/subscriber.hpp"
#include "dds_test_util.hpp"

namespace usv::dds {
namespace {

using testing::eventually;
using testing::options;

msg::NavState good_state() {
  msg::NavState state;
  state.stamp_ns(123'456'789);
  state.x_m(10.5);
  state.y_m(-3.25);
  state.psi_rad(0.75);
  state.u_mps(1.5);
  state.position_valid(true);
  state.heading_valid(true);
  state.velocity_valid(true);
  return state;
}

/// The CDR bytes (encapsulation header included) of a well-formed NavState.
std::vector<std::uint8_t> serialized(msg::NavState state) {
  GuardedPubSubType<msg::NavStatePubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&state, &payload));
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

struct EventLog {
  std::mutex mutex;
  std::vector<ReaderEvent> events;
  void add(const ReaderEvent& event) {
    std::lock_guard<std::mutex> lock(mutex);
    events.push_back(event);
  }
  std::vector<std::string> rejection_details() {
    std::lock_guard<std::mutex> lock(mutex);
    std::vector<std::string> details;
    for (const auto& event : events) {
      if (event.kind == ReaderEvent::Kind::kRejected) details.push_back(event.detail);
    }
    return details;
  }
};

TEST(GuardedTake, GarbageBytesAreCountedAsRejectedAndAGoodSampleIsStillAccepted) {
  Participant garbage_side(options("garbage-writer"));
  Participant good_side(options("good-writer"));
  Participant reader_side(options("guarded-reader"));
  EventLog log;
  Subscriber<msg::NavState>::Options reader_options;
  reader_options.on_event = [&log](const ReaderEvent& event) { log.add(event); };
  Subscriber<msg::NavState> reader(reader_side, topics::kNavState, reader_options);
  // Same topic, same type name, but a type support that sends whatever bytes it is given.
  RawWriter garbage(garbage_side, topics::kNavState.name,
                    idl::TypeSupport<msg::NavState>::kTypeName, writer_profile(QosClass::kControl));
  Publisher<msg::NavState> good(good_side, topics::kNavState);
  ASSERT_TRUE(eventually([&] {
    return garbage.matched_readers() >= 1 && good.counters().matched_readers >= 1 &&
           reader.counters().matched_writers >= 2;
  }));

  // Offset of NavState::position_valid in the CDR body: 3 x 8-byte integers, 6 doubles.
  constexpr std::size_t kHeaderBytes = 4;
  constexpr std::size_t kPositionValidOffset = kHeaderBytes + 3 * 8 + 6 * 8;
  std::vector<std::uint8_t> bad_bool = serialized(good_state());
  ASSERT_EQ(bad_bool.at(kPositionValidOffset), 1u);  // the layout assumption holds
  bad_bool[kPositionValidOffset] = 7;                // a bool must be 0 or 1: the decoder throws
  std::vector<std::uint8_t> bad_header = serialized(good_state());
  bad_header[0] = 0x7f;  // not a CDR encapsulation kind: the decoder throws
  bad_header[1] = 0x7f;
  const std::vector<std::uint8_t> truncated = {0x00, 0x01, 0x00, 0x00, 0x01, 0x02, 0x03};
  const std::vector<std::vector<std::uint8_t>> garbage_samples = {bad_bool, bad_header, truncated};

  std::uint64_t expected_rejections = 0;
  for (const auto& bytes : garbage_samples) {
    ASSERT_TRUE(garbage.write(bytes));
    ++expected_rejections;
    ASSERT_TRUE(
        eventually([&] { return reader.counters().rejected_undecodable >= expected_rejections; },
                   [&] { EXPECT_FALSE(reader.take_next().has_value()); }))
        << "garbage sample " << expected_rejections << " was not counted";
  }

  msg::NavState sent = good_state();
  ASSERT_TRUE(good.publish(sent));
  std::optional<msg::NavState> received;
  ASSERT_TRUE(eventually([&] { return received.has_value(); },
                         [&] {
                           if (!received) received = reader.take_next();
                         }));
  EXPECT_EQ(received->x_m(), sent.x_m());
  EXPECT_EQ(received->seq(), sent.seq());
  const ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.rejected_undecodable, garbage_samples.size());
  EXPECT_EQ(counters.rejected_invalid, 0u);
  EXPECT_EQ(counters.accepted, 1u);
  const auto details = log.rejection_details();
  ASSERT_EQ(details.size(), garbage_samples.size());
  for (const auto& detail : details) EXPECT_NE(detail.find("undecodable"), std::string::npos);
}

TEST(GuardedTake, NonFiniteFieldsAreCountedAsRejectedAndAGoodSampleIsStillAccepted) {
  Participant writer_side(options("nan-writer"));
  Participant reader_side(options("guarded-reader"));
  EventLog log;
  Subscriber<msg::NavState>::Options reader_options;
  reader_options.on_event = [&log](const ReaderEvent& event) { log.add(event); };
  Subscriber<msg::NavState> reader(reader_side, topics::kNavState, reader_options);
  Publisher<msg::NavState> writer(writer_side, topics::kNavState);
  ASSERT_TRUE(eventually([&] {
    return writer.counters().matched_readers >= 1 && reader.counters().matched_writers >= 1;
  }));

  msg::NavState with_nan = good_state();
  with_nan.x_m(std::numeric_limits<double>::quiet_NaN());
  msg::NavState with_infinity = good_state();
  with_infinity.r_radps(std::numeric_limits<double>::infinity());
  std::uint64_t expected_rejections = 0;
  for (msg::NavState* bad : {&with_nan, &with_infinity}) {
    ASSERT_TRUE(writer.publish(*bad));
    ++expected_rejections;
    ASSERT_TRUE(
        eventually([&] { return reader.counters().rejected_invalid >= expected_rejections; },
                   [&] { EXPECT_FALSE(reader.take_next().has_value()); }));
  }
  msg::NavState sent = good_state();
  ASSERT_TRUE(writer.publish(sent));
  std::optional<msg::NavState> received;
  ASSERT_TRUE(eventually([&] { return received.has_value(); },
                         [&] {
                           if (!received) received = reader.take_next();
                         }));
  EXPECT_EQ(received->y_m(), sent.y_m());
  const ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.rejected_invalid, 2u);
  EXPECT_EQ(counters.rejected_undecodable, 0u);
  EXPECT_EQ(counters.accepted, 1u);
  const auto details = log.rejection_details();
  ASSERT_EQ(details.size(), 2u);
  EXPECT_NE(details[0].find("x_m"), std::string::npos) << details[0];
  EXPECT_NE(details[1].find("r_radps"), std::string::npos) << details[1];
}

TEST(GuardedTake, ReplayedAndFutureStampedSamplesAreRejectedByKind) {
  Participant writer_side(options("replay-writer"));
  Participant reader_side(options("guarded-reader"));
  Subscriber<msg::NavState>::Options reader_options;
  reader_options.gate = SampleGate::Limits{5 * core::kNsPerSecond, 60 * core::kNsPerSecond, true};
  reader_options.now = [] { return std::optional<SampleGate::Now>(SampleGate::Now{0, 1.0}); };
  Subscriber<msg::NavState> reader(reader_side, topics::kNavState, reader_options);
  RawWriter replay(writer_side, topics::kNavState.name, idl::TypeSupport<msg::NavState>::kTypeName,
                   writer_profile(QosClass::kControl));
  ASSERT_TRUE(eventually(
      [&] { return replay.matched_readers() >= 1 && reader.counters().matched_writers >= 1; }));
  msg::NavState state = good_state();
  state.stamp_ns(0);
  state.seq(7);
  auto accepted = [&] { return reader.counters().accepted; };
  auto rejected = [&](RejectKind kind) { return reader.counters().rejected_of(kind); };
  ASSERT_TRUE(replay.write(serialized(state)));
  ASSERT_TRUE(eventually([&] { return accepted() == 1; }, [&] { reader.take_all(); }));
  ASSERT_TRUE(replay.write(serialized(state)));  // the same seq again: a replay
  ASSERT_TRUE(eventually([&] { return rejected(RejectKind::kSeqRepeated) == 1; },
                         [&] { reader.take_all(); }));
  state.seq(3);
  ASSERT_TRUE(replay.write(serialized(state)));
  ASSERT_TRUE(eventually([&] { return rejected(RejectKind::kSeqDecreasing) == 1; },
                         [&] { reader.take_all(); }));
  state.seq(8);
  state.stamp_ns(3600 * core::kNsPerSecond);  // an hour ahead of the reader's clock
  ASSERT_TRUE(replay.write(serialized(state)));
  ASSERT_TRUE(eventually([&] { return rejected(RejectKind::kStampFuture) == 1; },
                         [&] { reader.take_all(); }));
  state.stamp_ns(-3600 * core::kNsPerSecond);
  ASSERT_TRUE(replay.write(serialized(state)));
  ASSERT_TRUE(eventually([&] { return rejected(RejectKind::kStampPast) == 1; },
                         [&] { reader.take_all(); }));
  state.stamp_ns(0);  // seq 8 was never accepted: it still passes
  ASSERT_TRUE(replay.write(serialized(state)));
  ASSERT_TRUE(eventually([&] { return accepted() == 2; }, [&] { reader.take_all(); }));
  EXPECT_EQ(reader.counters().rejected_invalid, 4u);
}

TEST(GuardedTake, ACustomValidatorRejectsWhatItIsToldTo) {
  Participant writer_side(options("writer"));
  Participant reader_side(options("reader"));
  Subscriber<msg::NavState>::Options reader_options;
  reader_options.validate = [](const msg::NavState& state) {
    return state.position_valid() ? std::string() : std::string("no position");
  };
  Subscriber<msg::NavState> reader(reader_side, topics::kNavState, reader_options);
  Publisher<msg::NavState> writer(writer_side, topics::kNavState);
  ASSERT_TRUE(eventually([&] {
    return writer.counters().matched_readers >= 1 && reader.counters().matched_writers >= 1;
  }));
  msg::NavState without_position = good_state();
  without_position.position_valid(false);
  ASSERT_TRUE(writer.publish(without_position));
  ASSERT_TRUE(eventually([&] { return reader.counters().rejected_invalid == 1; },
                         [&] { reader.take_all(); }));
  EXPECT_EQ(reader.counters().accepted, 0u);
}

TEST(GuardedTake, StartupTimeoutFiresOnceWhenNothingEverArrivesThenRecovers) {
  Participant writer_side(options("late-writer"));
  Participant reader_side(options("waiting-reader"));
  EventLog log;
  Subscriber<msg::NavState>::Options reader_options;
  reader_options.startup_timeout = std::chrono::milliseconds(200);
  reader_options.on_event = [&log](const ReaderEvent& event) { log.add(event); };
  Subscriber<msg::NavState> reader(reader_side, topics::kNavState, reader_options);
  EXPECT_FALSE(reader.check_startup_timeout());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(reader.take_next().has_value());  // the take reports the timeout
  EXPECT_TRUE(reader.check_startup_timeout());
  ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.startup_timeouts, 1u);
  EXPECT_TRUE(counters.stale);
  EXPECT_EQ(counters.deadline_missed, 0u);  // Fast DDS 2.9 says nothing before a first sample

  Publisher<msg::NavState> writer(writer_side, topics::kNavState);
  ASSERT_TRUE(eventually([&] {
    return writer.counters().matched_readers >= 1 && reader.counters().matched_writers >= 1;
  }));
  ASSERT_TRUE(writer.publish(good_state()));
  ASSERT_TRUE(
      eventually([&] { return reader.counters().accepted == 1; }, [&] { reader.take_all(); }));
  EXPECT_FALSE(reader.stale());
  std::lock_guard<std::mutex> lock(log.mutex);
  int startup_events = 0;
  int recovered_events = 0;
  for (const auto& event : log.events) {
    startup_events += event.kind == ReaderEvent::Kind::kStartupTimeout;
    recovered_events += event.kind == ReaderEvent::Kind::kRecovered;
  }
  EXPECT_EQ(startup_events, 1);
  EXPECT_EQ(recovered_events, 1);
}

}  // namespace
}  // namespace usv::dds

namespace usv::dds {
namespace {

// Why the guard sits in the type support and not only around take: with the generated type
// alone, Fast DDS 2.9 lets the exception out of take_next_sample and keeps the bad change in
// the reader's history, so every later take throws again and the good sample behind it is
// never reached. (If a Fast DDS upgrade fixes this, this test says so.)
TEST(GuardedTake, WithoutTheGuardAThrowingSampleBlocksTheReader) {
  Participant writer_side(testing::options("raw-writer"));
  Participant reader_side(testing::options("unguarded-reader"));
  reader_side.register_type_support(
      idl::TypeSupport<msg::NavState>::kTypeName,
      eprosima::fastdds::dds::TypeSupport(new msg::NavStatePubSubType()));
  auto* topic = reader_side.topic("test/unguarded", idl::TypeSupport<msg::NavState>::kTypeName);
  auto* reader = reader_side.subscriber()->create_datareader_with_profile(topic, "event_reader");
  ASSERT_NE(reader, nullptr);
  RawWriter raw(writer_side, "test/unguarded", idl::TypeSupport<msg::NavState>::kTypeName,
                "event_writer");
  ASSERT_TRUE(testing::eventually([&] {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    return raw.matched_readers() >= 1 && status.current_count >= 1;
  }));
  std::vector<std::uint8_t> bad_bool = serialized(good_state());
  bad_bool[4 + 3 * 8 + 6 * 8] = 7;
  ASSERT_TRUE(raw.write(bad_bool));
  ASSERT_TRUE(raw.write(serialized(good_state())));
  ASSERT_TRUE(testing::eventually([&] { return reader->get_unread_count() >= 2; }));
  int throws = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    msg::NavState sample;
    eprosima::fastdds::dds::SampleInfo info;
    try {
      reader->take_next_sample(&sample, &info);
    } catch (const std::exception&) {
      ++throws;
    }
  }
  EXPECT_EQ(throws, 3) << "Fast DDS now drops throwing samples itself";
  reader_side.subscriber()->delete_datareader(reader);
}

}  // namespace
}  // namespace usv::dds
