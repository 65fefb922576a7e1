#pragma once
// Raw samples: a type support that carries the serialised CDR payload (encapsulation
// header included) as bytes, under any type name. The recorder can read any topic with it
// and store the bytes as MCAP messages; tests use it to put arbitrary bytes on a topic of a
// real type (a malformed sample as a buggy or hostile writer would send it).
#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "dds/participant.hpp"

namespace usv::dds {

struct RawSample {
  std::vector<std::uint8_t> bytes;  ///< the whole serialised payload, CDR header included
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
            const std::string& profile);
  ~RawWriter();
  RawWriter(const RawWriter&) = delete;
  RawWriter& operator=(const RawWriter&) = delete;

  bool write(const std::vector<std::uint8_t>& bytes);
  int matched_readers() const;

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace usv::dds
