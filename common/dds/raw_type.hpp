#pragma once
// Raw samples: a type support that carries the serialised CDR payload (encapsulation
// header included) as bytes, under any type name. The recorder can read any topic with it
// and store the bytes as MCAP messages; tests use it to put arbitrary bytes on a topic of a
// real type (a malformed sample as a buggy or hostile writer would send it).
#include <cstdint>
#include <string>
#include <vector>

#include <mutex>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "dds/participant.hpp"

namespace usv::dds {

struct RawSample {
  std::vector<std::uint8_t> bytes;   ///< the whole serialised payload, CDR header included
  std::int64_t source_stamp_ns = 0;  ///< writer's source timestamp (reader side only)
};

class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  /// `type_name`: the DDS type name to appear as; `max_bytes`: largest payload.
  RawPayloadType(const std::string& type_name, std::uint32_t max_bytes, bool keyed = false);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override;
};

/// A writer that puts raw bytes on a topic, appearing as type `type_name`.
class RawWriter {
 public:
  RawWriter(Participant& participant, const std::string& topic_name, const std::string& type_name,
            const std::string& profile, bool keyed = false);
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  bool write(const std::vector<std::uint8_t>& bytes);
  int matched_readers() const;
  eprosima::fastdds::dds::DataWriter* native() { return writer_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// A reader that takes the serialised samples of a topic as bytes, e.g. the recorder with
/// recorder_reader_profile(). Its participant must not also hold the typed support of
/// `type_name` (one type support per name and participant).
class RawReader {
 public:
  RawReader(Participant& participant, const std::string& topic_name, const std::string& type_name,
            const std::string& profile, bool keyed = false);
  ~RawReader();
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  /// Up to `max_samples` samples, oldest first.
  std::vector<RawSample> take(std::size_t max_samples = 1000);
  int matched_writers() const;

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Participant& participant) : participant_(participant) {}
    void on_data_available(eprosima::fastdds::dds::DataReader*) override {
      participant_.notify_data();
    }

   private:
    Participant& participant_;
  };
  Participant& participant_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace usv::dds
