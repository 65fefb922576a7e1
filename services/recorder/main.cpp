// usv-recorder: records every topic of the stack into an MCAP file (common/mcap): one channel
// per topic, its schema the topic's IDL text (encoding "omgidl"), each message the CDR bytes as
// they came off the wire (message encoding "cdr"), log time the receipt time (wall clock,
// ns since the epoch), publish time the message's own stamp_ns (the stack clock). Its readers
// are reliable and deep but separate from the control chain's, and keep-last writers never
// block on them, so the recorder cannot stall a controller. The file is flushed five times
// a second (a kill loses at most the last second) and closed with a summary on a clean stop.
#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "adapter/service.hpp"
#include "dds/raw_type.hpp"
#include "dds/topics.hpp"
#include "mcap/mcap.hpp"

namespace usv {
namespace fdds = eprosima::fastdds::dds;
namespace {

struct Recording {
  mcap::Writer writer;
  std::mutex mutex;
  std::map<std::string, std::uint64_t> counts;
  std::uint64_t messages = 0;
};

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

/// The leading int64 stamp_ns of every message type, read from the CDR bytes (4-byte
/// encapsulation header, then the first member at offset 0 of the body).
std::uint64_t stamp_of(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < 12) return 0;
  std::int64_t stamp = 0;
  std::memcpy(&stamp, bytes.data() + 4, sizeof(stamp));
  const bool little_endian = bytes[1] == 1 || bytes[1] == 3;
  if (!little_endian)
    stamp = static_cast<std::int64_t>(__builtin_bswap64(static_cast<std::uint64_t>(stamp)));
  return stamp < 0 ? 0 : static_cast<std::uint64_t>(stamp);
}

/// A reliable reader of raw CDR samples on one topic, written to the recording as they come.
class RawTopicRecorder : public fdds::DataReaderListener {
 public:
  RawTopicRecorder(dds::Participant& participant, const dds::TopicInfo& topic, Recording& recording,
                   std::uint16_t channel)
      : participant_(participant), topic_(topic.name), recording_(recording), channel_(channel) {
    const bool keyed = topic.qos == dds::QosClass::kHealth;
    participant_.register_type_support(
        topic.type_name, fdds::TypeSupport(new dds::RawPayloadType(topic.type_name, 65536, keyed)));
    auto* t = participant_.topic(topic.name, topic.type_name);
    const std::string profile = dds::recorder_reader_profile(topic.qos);
    participant_.require_reader_profile(profile);
    reader_ = participant_.subscriber()->create_datareader_with_profile(t, profile, this);
    if (reader_ == nullptr) {
      throw dds::DdsError("cannot create the recorder's reader on '" + topic.name + "'");
    }
  }
  ~RawTopicRecorder() override {
    // As dds::Subscriber's destructor: delete_datareader waits for a running callback, so it
    // is not called with callback_mutex_ held.
    closing_ = true;
    reader_->set_listener(nullptr);
    { std::lock_guard<std::mutex> wait_for_a_running_callback(callback_mutex_); }
    participant_.subscriber()->delete_datareader(reader_);
  }

  // A sample this reader will never get: the writer no longer held it when the reader asked
  // for a repair (Fast DDS also counts, for a volatile reader, what a writer wrote before the
  // match). Counted, reported and left out; the recording says nothing false.
  void on_sample_lost(fdds::DataReader* /*reader*/, const fdds::SampleLostStatus& status) override {
    if (status.total_count_change > 0) {
      lost_.fetch_add(static_cast<std::uint64_t>(status.total_count_change));
    }
  }
  const std::string& topic() const { return topic_; }
  std::uint64_t lost() const { return lost_.load(); }

  void on_data_available(fdds::DataReader* reader) override {
    std::lock_guard<std::mutex> lock(callback_mutex_);
    if (closing_) return;
    dds::RawSample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      mcap::Message m;
      m.channel_id = channel_;
      m.log_time_ns = wall_ns();
      m.publish_time_ns = stamp_of(sample.bytes);
      m.data.assign(sample.bytes.begin(), sample.bytes.end());
      std::lock_guard<std::mutex> rec(recording_.mutex);
      m.sequence = static_cast<std::uint32_t>(++recording_.counts[topic_]);
      recording_.writer.write(m);
      ++recording_.messages;
    }
  }

 private:
  dds::Participant& participant_;
  std::string topic_;
  Recording& recording_;
  std::uint16_t channel_;
  fdds::DataReader* reader_ = nullptr;
  std::mutex callback_mutex_;
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<bool> closing_{false};
};

int run(const adapter::ServiceOptions& options, const std::string& output) {
  if (output.empty()) throw config::ConfigError("--output is required");
  adapter::ServiceOptions own = options;
  own.clock = "wall";  // no typed sim/clock reader here: sim/clock is recorded raw
  adapter::Service service("recorder", own);
  Recording recording;
  recording.writer.open(output, mcap::WriterOptions{"usv-recovery", "usv-recorder", 256 * 1024});
  std::vector<std::unique_ptr<RawTopicRecorder>> readers;
  std::unique_ptr<dds::Subscriber<msg::Health>> health_reader;
  for (const dds::TopicInfo& topic : dds::all_topics()) {
    std::uint16_t channel = 0;
    {
      std::lock_guard<std::mutex> lock(recording.mutex);
      const std::uint16_t schema = recording.writer.add_schema(
          topic.type_name, "omgidl", idl::idl_text_for_type(topic.type_name));
      channel = recording.writer.add_channel(schema, topic.name, "cdr",
                                             {{"qos_class", dds::reader_profile(topic.qos)}});
    }
    if (topic.qos == dds::QosClass::kHealth) {
      // The service's own health writer registered the typed Health support under this type
      // name, so health is read typed and serialised back to the same CDR bytes.
      dds::Subscriber<msg::Health>::Options o;
      o.profile = dds::recorder_reader_profile(topic.qos);
      o.on_event = service.event_logger();  // rejected reports counted in its own health
      o.on_sample = [&recording, channel, name = topic.name](const msg::Health& h) {
        idl::TypeSupport<msg::Health>::PubSubType type;
        msg::Health copy = h;
        eprosima::fastrtps::rtps::SerializedPayload_t payload(
            type.getSerializedSizeProvider(&copy)());
        if (!type.serialize(&copy, &payload)) return;
        mcap::Message m;
        m.channel_id = channel;
        m.log_time_ns = wall_ns();
        m.publish_time_ns = h.stamp_ns() < 0 ? 0 : static_cast<std::uint64_t>(h.stamp_ns());
        m.data.assign(reinterpret_cast<const char*>(payload.data), payload.length);
        std::lock_guard<std::mutex> rec(recording.mutex);
        m.sequence = static_cast<std::uint32_t>(++recording.counts[name]);
        recording.writer.write(m);
        ++recording.messages;
      };
      health_reader = std::make_unique<dds::Subscriber<msg::Health>>(service.participant(),
                                                                     topic.name, o.profile, o);
      continue;
    }
    readers.push_back(
        std::make_unique<RawTopicRecorder>(service.participant(), topic, recording, channel));
  }
  service.log("recording " + std::to_string(readers.size()) + " topics to " + output);
  service.publish_health();
  auto next_flush = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> lost_reported(readers.size(), 0);
  // Losses are logged within a loop period of their notice, per topic with the running total.
  auto report_losses = [&] {
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < readers.size(); ++i) {
      const std::uint64_t lost = readers[i]->lost();
      total += lost;
      if (lost == lost_reported[i]) continue;
      lost_reported[i] = lost;
      service.log("samples lost on '" + readers[i]->topic() + "': " + std::to_string(lost) +
                  " in total (never received: gone from the writer before a repair, or "
                  "written before this recorder matched the writer)");
    }
    service.set_counter("samples_lost", total);
  };
  while (!service.stop().requested()) {
    service.hold_if_trapped();  // the flush loop; the DDS threads go on writing
    service.stop().wait_for(std::chrono::milliseconds(100));
    report_losses();
    if (std::chrono::steady_clock::now() >= next_flush) {
      // Every 0.2 s, so that a message is on disk within 1 s of its publication even when
      // this process's receipt lags the stack by most of a second under load. A flush closes
      // a chunk; at the stack's 104 messages/s that costs 6 % more file than flushing every
      // 0.5 s (19.3 against 18.2 kB/s, measured with the writer alone).
      next_flush = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
      std::lock_guard<std::mutex> lock(recording.mutex);
      recording.writer.flush();
      service.set_counter("messages", recording.messages);
    }
    service.set_health(msg::HEALTH_OK, "recording to " + output);
    service.tick();
  }
  // Let in-flight reliable samples (the last health reports) arrive, then close.
  service.stop().wait_for(std::chrono::milliseconds(0));
  report_losses();
  readers.clear();
  health_reader.reset();
  std::lock_guard<std::mutex> lock(recording.mutex);
  recording.writer.close();
  std::string summary =
      "closed " + output + ": " + std::to_string(recording.messages) + " messages;";
  for (const auto& [topic, count] : recording.counts) {
    summary += " " + topic + "=" + std::to_string(count);
  }
  service.log(summary);
  return 0;
}

}  // namespace
}  // namespace usv

int main(int argc, char** argv) {
  usv::adapter::ServiceOptions options;
  std::string output;
  usv::cli::ArgParser args("usv-recorder",
                           "Records every topic of the stack into an MCAP file (CDR messages, IDL "
                           "schemas), flushed every 0.2 s.");
  usv::adapter::add_options(args, options);
  args.option("--output", output, "MCAP file to write", "FILE", /*required=*/true);
  args.epilog(
      "Exit codes: 0 stopped by SIGINT/SIGTERM (file closed), 1 cannot start, 2 bad "
      "arguments.");
  args.parse_or_exit(argc, argv);
  return usv::adapter::run_service("usv-recorder", [&] { return usv::run(options, output); });
}
