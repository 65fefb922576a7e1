// The recorder's account of the samples it never got (its "samples lost" log lines and
// samples_lost counter) rests on Fast DDS telling a reliable reader about every sample that
// its writer no longer held when a repair was asked for (SampleLostStatus). This pins that
// behaviour of the Fast DDS in use: over a link that drops datagrams, a keep-last-1 writer
// that publishes faster than a repair round trip loses samples for its reliable reader, and
// every sample written is then either delivered or reported lost, none silently gone.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/lossy_link.hpp"
#include "dds_test_util.hpp"

namespace usv::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

class CountingListener : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    msg::NavState sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) ++received;
    }
  }
  void on_sample_lost(fdds::DataReader* /*reader*/, const fdds::SampleLostStatus& status) override {
    lost += status.total_count_change;
  }
  void on_subscription_matched(fdds::DataReader* /*reader*/,
                               const fdds::SubscriptionMatchedStatus& status) override {
    matched = status.current_count;
  }
  std::atomic<int> received{0};
  std::atomic<int> lost{0};
  std::atomic<int> matched{0};
};

TEST(SampleLoss, AReliableReaderIsToldOfEverySampleItsWriterDroppedBeforeARepair) {
  // 30 % of the datagrams dropped, 2 ms delay: participants read the link from the
  // environment when they are created (dds/lossy_link.hpp).
  ASSERT_EQ(setenv(LossyLinkSpec::kEnvironmentVariable, "0.3,2,0,1,7", 1), 0);
  Participant writer_side(testing::options("loss-writer"));
  Participant reader_side(testing::options("loss-reader"));
  ASSERT_EQ(unsetenv(LossyLinkSpec::kEnvironmentVariable), 0);
  // Both participants are in this process: without this (set after loading the profiles,
  // which reset it), Fast DDS hands samples over in
  // memory and no link is involved.
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  const eprosima::fastrtps::LibrarySettingsAttributes saved = XMLProfileManager::library_settings();
  eprosima::fastrtps::LibrarySettingsAttributes no_intraprocess = saved;
  no_intraprocess.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  XMLProfileManager::library_settings(no_intraprocess);
  struct Restore {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    ~Restore() { XMLProfileManager::library_settings(settings); }
  } restore{saved};

  const std::string type = writer_side.register_type<msg::NavState>();
  reader_side.register_type<msg::NavState>();
  fdds::DataWriterQos writer_qos = writer_side.publisher()->get_default_datawriter_qos();
  writer_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  writer_qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  writer_qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  writer_qos.history().depth = 1;
  writer_qos.data_sharing().off();  // as in the profiles: samples go over the link
  writer_qos.reliable_writer_qos().times.heartbeatPeriod = {0, 20'000'000};
  fdds::DataWriter* writer = writer_side.publisher()->create_datawriter(
      writer_side.topic("test/sample_loss", type), writer_qos);
  ASSERT_NE(writer, nullptr);

  fdds::DataReaderQos reader_qos = reader_side.subscriber()->get_default_datareader_qos();
  reader_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  reader_qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  reader_qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  reader_qos.history().depth = 1000;
  reader_qos.data_sharing().off();
  CountingListener listener;
  fdds::DataReader* reader = reader_side.subscriber()->create_datareader(
      reader_side.topic("test/sample_loss", type), reader_qos, &listener);
  ASSERT_NE(reader, nullptr);

  ASSERT_TRUE(testing::eventually(
      [&] {
        fdds::PublicationMatchedStatus status;
        writer->get_publication_matched_status(status);
        return status.current_count >= 1 && listener.matched >= 1;
      },
      [] {}, std::chrono::seconds(20)));

  constexpr int kWritten = 300;
  for (int i = 0; i < kWritten; ++i) {
    msg::NavState state;
    state.stamp_ns(i + 1);
    state.seq(static_cast<std::uint64_t>(i + 1));
    ASSERT_TRUE(writer->write(&state));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // The last sample stays in the writer's history and is repaired; the rest either came or
  // were given up.
  const bool accounted =
      testing::eventually([&] { return listener.received + listener.lost >= kWritten; }, [] {},
                          std::chrono::seconds(20));
  EXPECT_TRUE(accounted) << "received " << listener.received << ", reported lost " << listener.lost
                         << " of " << kWritten;
  EXPECT_EQ(listener.received + listener.lost, kWritten);
  EXPECT_GT(listener.lost, 0) << "the link lost nothing: the test tested nothing";
  EXPECT_GT(listener.received, 0);
  std::printf("received %d, reported lost %d of %d written\n", listener.received.load(),
              listener.lost.load(), kWritten);

  reader->set_listener(nullptr);
  reader_side.subscriber()->delete_datareader(reader);
  writer_side.publisher()->delete_datawriter(writer);
}

}  // namespace
}  // namespace usv::dds
