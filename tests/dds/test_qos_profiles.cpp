// The QoS actually in effect on created entities (read back with get_qos(), never from
// default-QoS getters, which Fast DDS lets overwrite) equals what config/qos/usv_qos.xml
// says. The XML is parsed here independently of Fast DDS's own parser.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <map>
#include <optional>
#include <string>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "dds/publisher.hpp"
#include "dds/subscriber.hpp"
#include "dds_test_util.hpp"

namespace usv::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

/// What one data_writer/data_reader profile of the XML file asks for.
struct ExpectedQos {
  std::string reliability;  // "RELIABLE" / "BEST_EFFORT"
  std::string durability;   // "VOLATILE" / "TRANSIENT_LOCAL"
  std::string history;      // "KEEP_LAST" / "KEEP_ALL"
  int depth = 1;
  std::optional<Duration_t> deadline;  // absent: infinite
  std::string liveliness = "AUTOMATIC";
  std::optional<Duration_t> lease;  // absent: infinite
};

const tinyxml2::XMLElement* path(const tinyxml2::XMLElement* element,
                                 std::initializer_list<const char*> names) {
  for (const char* name : names) {
    if (element == nullptr) return nullptr;
    element = element->FirstChildElement(name);
  }
  return element;
}

std::string text(const tinyxml2::XMLElement* element) {
  return element != nullptr && element->GetText() != nullptr ? element->GetText() : "";
}

std::optional<Duration_t> duration(const tinyxml2::XMLElement* element) {
  if (element == nullptr) return std::nullopt;
  const std::string sec = text(element->FirstChildElement("sec"));
  const std::string nanosec = text(element->FirstChildElement("nanosec"));
  return Duration_t(sec.empty() ? 0 : std::stoi(sec),
                    nanosec.empty() ? 0u : static_cast<std::uint32_t>(std::stoul(nanosec)));
}

struct XmlProfiles {
  std::map<std::string, ExpectedQos> writers;
  std::map<std::string, ExpectedQos> readers;
};

XmlProfiles parse_profiles(const std::string& file) {
  tinyxml2::XMLDocument document;
  EXPECT_EQ(document.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS) << file;
  XmlProfiles profiles;
  const auto* root = path(document.RootElement(), {"profiles"});
  for (const auto* element = root != nullptr ? root->FirstChildElement() : nullptr;
       element != nullptr; element = element->NextSiblingElement()) {
    const std::string tag = element->Name();
    if (tag != "data_writer" && tag != "data_reader") continue;
    ExpectedQos expected;
    const std::string name = element->Attribute("profile_name");
    expected.reliability = text(path(element, {"qos", "reliability", "kind"}));
    expected.durability = text(path(element, {"qos", "durability", "kind"}));
    expected.history = text(path(element, {"topic", "historyQos", "kind"}));
    const std::string depth = text(path(element, {"topic", "historyQos", "depth"}));
    EXPECT_FALSE(expected.reliability.empty()) << name << ": reliability must be explicit";
    EXPECT_FALSE(expected.durability.empty()) << name << ": durability must be explicit";
    EXPECT_FALSE(expected.history.empty()) << name << ": history must be explicit";
    if (!depth.empty()) expected.depth = std::stoi(depth);
    expected.deadline = duration(path(element, {"qos", "deadline", "period"}));
    const auto* liveliness = path(element, {"qos", "liveliness"});
    if (liveliness != nullptr) {
      if (!text(liveliness->FirstChildElement("kind")).empty()) {
        expected.liveliness = text(liveliness->FirstChildElement("kind"));
      }
      expected.lease = duration(liveliness->FirstChildElement("lease_duration"));
    }
    (tag == "data_writer" ? profiles.writers : profiles.readers)[name] = expected;
  }
  return profiles;
}

std::string to_text(fdds::ReliabilityQosPolicyKind kind) {
  return kind == fdds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
}
std::string to_text(fdds::DurabilityQosPolicyKind kind) {
  switch (kind) {
    case fdds::VOLATILE_DURABILITY_QOS:
      return "VOLATILE";
    case fdds::TRANSIENT_LOCAL_DURABILITY_QOS:
      return "TRANSIENT_LOCAL";
    case fdds::TRANSIENT_DURABILITY_QOS:
      return "TRANSIENT";
    case fdds::PERSISTENT_DURABILITY_QOS:
      return "PERSISTENT";
  }
  return "?";
}
std::string to_text(fdds::HistoryQosPolicyKind kind) {
  return kind == fdds::KEEP_LAST_HISTORY_QOS ? "KEEP_LAST" : "KEEP_ALL";
}
std::string to_text(fdds::LivelinessQosPolicyKind kind) {
  switch (kind) {
    case fdds::AUTOMATIC_LIVELINESS_QOS:
      return "AUTOMATIC";
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS:
      return "MANUAL_BY_PARTICIPANT";
    case fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS:
      return "MANUAL_BY_TOPIC";
  }
  return "?";
}

template <class Qos>
void expect_in_effect(const std::string& profile, const ExpectedQos& expected, const Qos& qos) {
  SCOPED_TRACE(profile);
  EXPECT_EQ(to_text(qos.reliability().kind), expected.reliability);
  EXPECT_EQ(to_text(qos.durability().kind), expected.durability);
  EXPECT_EQ(to_text(qos.history().kind), expected.history);
  EXPECT_EQ(qos.history().depth, expected.depth);
  EXPECT_EQ(qos.deadline().period, expected.deadline.value_or(eprosima::fastrtps::c_TimeInfinite));
  EXPECT_EQ(to_text(qos.liveliness().kind), expected.liveliness);
  EXPECT_EQ(qos.liveliness().lease_duration,
            expected.lease.value_or(eprosima::fastrtps::c_TimeInfinite));
}

TEST(QosProfiles, EveryWriterProfileIsInEffectOnTheCreatedWriter) {
  const XmlProfiles profiles = parse_profiles(testing::qos_file());
  ASSERT_GE(profiles.writers.size(), 4u);
  Participant participant(testing::options("qos-writers"));
  for (const auto& [name, expected] : profiles.writers) {
    Publisher<msg::NavState> writer(participant, "test/qos/" + name, name);
    expect_in_effect(name, expected, writer.qos());
  }
}

TEST(QosProfiles, EveryReaderProfileIsInEffectOnTheCreatedReader) {
  const XmlProfiles profiles = parse_profiles(testing::qos_file());
  ASSERT_GE(profiles.readers.size(), 6u);
  Participant participant(testing::options("qos-readers"));
  for (const auto& [name, expected] : profiles.readers) {
    Subscriber<msg::NavState> reader(participant, "test/qos/" + name, name, {});
    expect_in_effect(name, expected, reader.qos());
  }
}

TEST(QosProfiles, ControlTopicsHaveA150msDeadlineAndKeepLastOneReaders) {
  const XmlProfiles profiles = parse_profiles(testing::qos_file());
  Participant participant(testing::options("qos-control"));
  Publisher<msg::NavState> writer(participant, topics::kNavState);
  Subscriber<msg::NavState> reader(participant, topics::kNavState);
  EXPECT_EQ(writer.qos().deadline().period, Duration_t(0, 150'000'000));
  EXPECT_EQ(reader.qos().deadline().period, Duration_t(0, 150'000'000));
  EXPECT_EQ(reader.qos().history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(reader.qos().history().depth, 1);
  Publisher<msg::PlannedPath> path_writer(participant, topics::kPlanPath);
  EXPECT_EQ(path_writer.qos().reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(path_writer.qos().durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

// A reliable reader (the recorder, a synchronous-mode reader) that misses a control or clock
// sample under load gets it repaired only while the writer still holds it and says so: the
// writers keep a history far longer than a heartbeat period at the fastest warp, and announce
// it at least every 100 ms (the Fast DDS default is 3 s).
TEST(QosProfiles, ControlAndClockWritersKeepEnoughHistoryToRepairAReliableReader) {
  Participant participant(testing::options("qos-repair"));
  Publisher<msg::NavState> control(participant, topics::kNavState);
  Publisher<msg::SimClock> clock(participant, topics::kSimClock);
  for (const fdds::DataWriterQos& qos : {control.qos(), clock.qos()}) {
    EXPECT_EQ(qos.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(qos.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_GE(qos.history().depth, 100);
    EXPECT_LE(qos.reliable_writer_qos().times.heartbeatPeriod, Duration_t(0, 100'000'000));
  }
}

/// DDS request/offer rules: a reader's demands must not exceed what the writer offers.
void expect_compatible(const std::string& topic, const std::string& writer_name,
                       const ExpectedQos& writer, const std::string& reader_name,
                       const ExpectedQos& reader) {
  SCOPED_TRACE(topic + ": " + writer_name + " -> " + reader_name);
  if (reader.reliability == "RELIABLE") {
    EXPECT_EQ(writer.reliability, "RELIABLE");
  }
  if (reader.durability == "TRANSIENT_LOCAL") {
    EXPECT_EQ(writer.durability, "TRANSIENT_LOCAL");
  }
  const Duration_t infinite = eprosima::fastrtps::c_TimeInfinite;
  EXPECT_LE(writer.deadline.value_or(infinite), reader.deadline.value_or(infinite));
  EXPECT_LE(writer.lease.value_or(infinite), reader.lease.value_or(infinite));
}

TEST(QosProfiles, EveryTopicsWriterMatchesItsServiceReaderAndTheRecorder) {
  const XmlProfiles profiles = parse_profiles(testing::qos_file());
  ASSERT_EQ(all_topics().size(), 16u);
  for (const auto& topic : all_topics()) {
    const std::string writer = writer_profile(topic.qos);
    const std::string reader = reader_profile(topic.qos);
    const std::string recorder = recorder_reader_profile(topic.qos);
    ASSERT_EQ(profiles.writers.count(writer), 1u) << writer;
    ASSERT_EQ(profiles.readers.count(reader), 1u) << reader;
    ASSERT_EQ(profiles.readers.count(recorder), 1u) << recorder;
    expect_compatible(topic.name, writer, profiles.writers.at(writer), reader,
                      profiles.readers.at(reader));
    expect_compatible(topic.name, writer, profiles.writers.at(writer), recorder,
                      profiles.readers.at(recorder));
    EXPECT_EQ(profiles.readers.at(recorder).reliability, "RELIABLE") << topic.name;
    EXPECT_GE(profiles.readers.at(recorder).depth, 100) << topic.name;
    // A keep-last writer never blocks on a slow reader: the recorder cannot stall anyone.
    EXPECT_EQ(profiles.writers.at(writer).history, "KEEP_LAST") << topic.name;
  }
}

TEST(QosProfiles, ParticipantsUseLoopbackOnly) {
  Participant participant(testing::options("qos-participant"));
  const fdds::DomainParticipantQos qos = participant.native()->get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_FALSE(qos.transport().user_transports.empty());
  for (const auto& descriptor : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
            descriptor)) {
      ASSERT_EQ(udp->interfaceWhiteList.size(), 1u);
      EXPECT_EQ(udp->interfaceWhiteList.front(), "127.0.0.1");
    } else {
      EXPECT_NE(std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(
                    descriptor),
                nullptr)
          << "only shared memory and loopback UDP transports are allowed";
    }
  }
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
  ASSERT_FALSE(builtin.initialPeersList.empty());
  for (const auto& locator : builtin.initialPeersList) {
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "127.0.0.1");
  }
  for (const auto& locator : builtin.metatrafficUnicastLocatorList) {
    EXPECT_EQ(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator), "127.0.0.1");
  }
}

TEST(QosProfiles, AMissingProfileOrFileIsReportedByName) {
  Participant participant(testing::options("qos-missing"));
  try {
    Publisher<msg::NavState> writer(participant, "test/qos/missing", "no_such_profile");
    FAIL() << "expected DdsError";
  } catch (const DdsError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_profile"), std::string::npos);
  }
  ParticipantOptions bad = testing::options("qos-missing-file");
  bad.qos_file = testing::qos_file() + ".absent";
  try {
    Participant never(bad);
    FAIL() << "expected DdsError";
  } catch (const DdsError& error) {
    EXPECT_NE(std::string(error.what()).find(".absent"), std::string::npos);
  }
}

// USV_DDS_TRANSPORT / --transport: a documented setting with two values, and a clear error
// naming the setting, the value and the choices for anything else.
TEST(Transport, SettingAcceptsProfileAndUdpAndNamesABadValue) {
  EXPECT_EQ(parse_transport("", "USV_DDS_TRANSPORT"), Transport::kProfile);
  EXPECT_EQ(parse_transport("profile", "USV_DDS_TRANSPORT"), Transport::kProfile);
  EXPECT_EQ(parse_transport("udp", "USV_DDS_TRANSPORT"), Transport::kUdp);
  for (const std::string bad : {"UDP", "shm", "udp ", "tcp"}) {
    try {
      parse_transport(bad, "USV_DDS_TRANSPORT");
      FAIL() << "accepted '" << bad << "'";
    } catch (const DdsError& error) {
      const std::string text = error.what();
      EXPECT_NE(text.find("USV_DDS_TRANSPORT = '" + bad + "'"), std::string::npos) << text;
      EXPECT_NE(text.find("'profile'"), std::string::npos) << text;
      EXPECT_NE(text.find("'udp'"), std::string::npos) << text;
    }
  }
}

TEST(Transport, ABadEnvironmentValueStopsParticipantCreation) {
  ::setenv("USV_DDS_TRANSPORT", "shared", 1);
  EXPECT_THROW(Participant never(testing::options("transport-bad")), DdsError);
  // An explicit choice does not read the environment.
  ParticipantOptions explicit_udp = testing::options("transport-explicit");
  explicit_udp.transport = Transport::kUdp;
  EXPECT_NO_THROW(Participant fine(explicit_udp));
  ::unsetenv("USV_DDS_TRANSPORT");
}

// What a restarted service (and every systemd unit) runs: UDP on loopback only, no shared
// memory, and it still talks to participants on the profile's transports.
TEST(Transport, UdpHasNoSharedMemoryAndTalksToProfileParticipants) {
  ParticipantOptions udp_options = testing::options("transport-udp");
  udp_options.transport = Transport::kUdp;
  Participant udp_participant(udp_options);
  const fdds::DomainParticipantQos qos = udp_participant.native()->get_qos();
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      qos.transport().user_transports.front());
  ASSERT_NE(udp, nullptr);
  EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});

  Participant profile_participant(testing::options("transport-profile"));
  Subscriber<msg::NavState> reader(profile_participant, topics::kNavState);
  Publisher<msg::NavState> writer(udp_participant, topics::kNavState);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  std::size_t received = 0;
  EXPECT_TRUE(testing::eventually([&] { return received > 0; },
                                  [&] {
                                    msg::NavState sample;
                                    sample.stamp_ns(1);
                                    writer.publish(sample);
                                    received += reader.take_all().size();
                                  }));
}

}  // namespace
}  // namespace usv::dds
