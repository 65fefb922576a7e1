// Raw samples: what the recorder gets from RawReader are the writer's CDR bytes, which
// decode into the message that was published; keyed topics work too.
#include <gtest/gtest.h>

#include "dds/publisher.hpp"
#include "dds/raw_type.hpp"
#include "dds_test_util.hpp"

namespace usv::dds {
namespace {

template <class T>
T decode(const RawSample& raw) {
  typename idl::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      static_cast<std::uint32_t>(raw.bytes.size()));
  std::copy(raw.bytes.begin(), raw.bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(raw.bytes.size());
  T sample;
  EXPECT_TRUE(type.deserialize(&payload, &sample));
  return sample;
}

TEST(RawReader, RecordsTheCdrBytesOfEachPublishedSample) {
  Participant service(testing::options("service"));
  Participant recorder(testing::options("recorder"));
  RawReader raw(recorder, topics::kNavState.name, idl::TypeSupport<msg::NavState>::kTypeName,
                recorder_reader_profile(topics::kNavState.qos));
  Publisher<msg::NavState> writer(service, topics::kNavState);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  ASSERT_TRUE(testing::eventually([&] { return raw.matched_writers() >= 1; }));
  for (int i = 0; i < 5; ++i) {
    msg::NavState state;
    state.stamp_ns(1000 + i);
    state.x_m(0.5 * i);
    ASSERT_TRUE(writer.publish(state));
  }
  std::vector<RawSample> recorded;
  ASSERT_TRUE(testing::eventually([&] { return recorded.size() >= 5; },
                                  [&] {
                                    for (auto& sample : raw.take())
                                      recorded.push_back(std::move(sample));
                                  }));
  ASSERT_EQ(recorded.size(), 5u);  // reliable and deep: nothing lost
  for (int i = 0; i < 5; ++i) {
    const auto state = decode<msg::NavState>(recorded[i]);
    EXPECT_EQ(state.stamp_ns(), 1000 + i);
    EXPECT_EQ(state.seq(), static_cast<std::uint64_t>(i + 1));
    EXPECT_GT(recorded[i].source_stamp_ns, 0);
  }
}

TEST(RawReader, ReadsTheKeyedHealthTopic) {
  Participant service(testing::options("service"));
  Participant recorder(testing::options("recorder"));
  const TopicInfo* health = nullptr;
  for (const auto& topic : all_topics()) {
    if (topic.name == topics::kHealth.name) health = &topic;
  }
  ASSERT_NE(health, nullptr);
  EXPECT_TRUE(health->keyed);
  RawReader raw(recorder, health->name, health->type_name, recorder_reader_profile(health->qos),
                health->keyed);
  Publisher<msg::Health> writer(service, topics::kHealth);
  msg::Health report;
  report.service("planner");
  report.level(msg::HEALTH_OK);
  ASSERT_TRUE(writer.publish(report));  // transient-local: reaches the recorder once matched
  std::vector<RawSample> recorded;
  ASSERT_TRUE(testing::eventually([&] { return !recorded.empty(); },
                                  [&] {
                                    for (auto& sample : raw.take())
                                      recorded.push_back(std::move(sample));
                                  }));
  EXPECT_EQ(decode<msg::Health>(recorded.front()).service().to_string(), "planner");
}

}  // namespace
}  // namespace usv::dds
